#include "solvers/ceres/CeresBackend.hpp"

#include <ceres/ceres.h>

#include <cmath>

#include "model/ModelError.hpp"
#include "runtime/StopClock.hpp"
#include "solvers/formulations/BranchEvaluator.hpp"

namespace cdpr {

namespace {

class ExtremumResidual : public ceres::CostFunction {
 public:
  ExtremumResidual(BranchEvaluator& branch, const ParameterBox& box, double sign, double target,
                   std::string& lost)
      : branch_(branch), box_(box), sign_(sign), target_(target), lost_(lost) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(box.size());
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    Eigen::VectorXd g;
    try {
      const double q =
          branch_.value(box_.fromUnit(parameters[0]), jacobians && jacobians[0] ? &g : nullptr);
      residuals[0] = sign_ * q - target_;
    } catch (const ModelError& e) {
      lost_ = e.what();
      return false;  // Ceres treats the step as unsuccessful
    }
    if (jacobians && jacobians[0])
      for (int j = 0; j < box_.size(); ++j) jacobians[0][j] = sign_ * g[j] * box_[j].width();
    return true;
  }

 private:
  BranchEvaluator& branch_;
  const ParameterBox& box_;
  double sign_, target_;
  std::string& lost_;
};

// Ceres's termination as the unified status.
void setStatus(const ceres::Solver::Summary& summary, ExtremumSolution& s) {
  switch (summary.termination_type) {
    case ceres::CONVERGENCE:
    case ceres::USER_SUCCESS:
      s.status = SolveStatus::Converged;
      break;
    case ceres::NO_CONVERGENCE:
      // Ceres says so for both of its limits; its message names which.
      s.status = summary.message.find("time") != std::string::npos ? SolveStatus::TimeLimit
                                                                   : SolveStatus::IterationLimit;
      s.message = (s.status == SolveStatus::TimeLimit ? "time limit reached: "
                                                      : "iteration limit reached: ") +
                  summary.message;
      break;
    default:
      s.status = SolveStatus::Failed;
      s.message = summary.message;
  }
}

// Ceres's own way out of a solve, when the run is interrupted from outside.
class StopWhenAsked : public ceres::IterationCallback {
 public:
  ceres::CallbackReturnType operator()(const ceres::IterationSummary&) override {
    return stopRequested() ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }
};

class CeresSolver : public ExtremumSolver {
 public:
  CeresSolver()
      : ExtremumSolver(
            "ceres",
            "Ceres bounded least squares, reduced space (p only; r = s q - t, t below every value)",
            localOptimiser(true), {{"function_tolerance"}, {"gradient_tolerance"}}) {}
  ExtremumSolution solveOne(const ExtremumQuery& q) const override;
};

ExtremumSolution CeresSolver::solveOne(const ExtremumQuery& q) const {
  const ExtremaProblem& problem = *q.problem;
  const ParameterBox& box = problem.box;
  const int np = box.size();
  const double sign = q.maximize ? -1.0 : 1.0;
  ExtremumSolution s;
  BranchEvaluator branch(problem, q.quantity, s.evaluations);
  std::vector<double> x = box.toUnit(q.start);
  auto pointOf = [&] { return box.fromUnit(x.data()); };
  // Rounds of a moving target: t one tangent reach below the current value, so that the
  // Gauss-Newton model (which aims at r = 0) is right about how far it can go; a round that
  // gains nothing ends the search.
  std::string lost;
  ceres::Solver::Summary summary;
  int iterations = 0;
  // One time limit for all the rounds: each gets what the earlier ones left.
  const StopClock clock(q.limits.seconds);
  bool outOfTime = false;
  constexpr int kRounds = 12;
  for (int round = 0; round < kRounds; ++round) {
    const double left = clock.remaining();
    if (clock.expired()) {
      outOfTime = true;
      break;
    }
    Eigen::VectorXd g;
    const double current = sign * branch.value(pointOf(), &g);
    double reach = 0;
    for (int j = 0; j < np; ++j) reach += std::abs(g[j]) * box[j].width();
    const double target = current - 4 * reach - 1e-12 * (1 + std::abs(current));
    ceres::Problem nlp;
    nlp.AddResidualBlock(new ExtremumResidual(branch, box, sign, target, lost), nullptr, x.data());
    for (int j = 0; j < np; ++j) {
      nlp.SetParameterLowerBound(x.data(), j, 0.0);
      nlp.SetParameterUpperBound(x.data(), j, 1.0);
    }
    ceres::Solver::Options options;
    options.max_num_iterations = std::max(1, q.limits.iterations - iterations);
    options.max_solver_time_in_seconds = left;
    options.function_tolerance = q.options.number("function_tolerance", 1e-15);
    options.gradient_tolerance = q.options.number("gradient_tolerance", 1e-14);
    options.parameter_tolerance = 1e-14;
    options.logging_type = ceres::SILENT;
    StopWhenAsked stop;
    options.callbacks.push_back(&stop);
    ceres::Solve(options, &nlp, &summary);
    if (stopRequested()) {
      outOfTime = true;
      break;
    }
    iterations += static_cast<int>(summary.iterations.size());
    if (!lost.empty() || summary.termination_type != ceres::CONVERGENCE) break;
    if (!(sign * branch.value(pointOf()) < current - 1e-15 * (1 + std::abs(current)))) break;
  }
  s.iterations = iterations;
  s.code = ceres::TerminationTypeToString(summary.termination_type);
  s.point = pointOf();
  if (!lost.empty()) {
    s.status = SolveStatus::Failed;
    s.message = "the branch was lost: " + lost;
    return s;
  }
  if (outOfTime) {
    s.status = SolveStatus::TimeLimit;
    s.message =
        stopRequested() ? "interrupted" : "time limit reached between rounds of the moving target";
  } else {
    setStatus(summary, s);
  }
  s.hasPoint = s.status != SolveStatus::Failed;
  if (s.hasPoint) s.value = branch.value(s.point);
  return s;
}

}  // namespace

std::unique_ptr<Solver> makeCeresSolver() { return std::make_unique<CeresSolver>(); }

}  // namespace cdpr
