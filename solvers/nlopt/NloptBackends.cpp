#include "solvers/nlopt/NloptBackends.hpp"

#include <cmath>
#include <cstdio>
#include <nlopt.hpp>
#include <stdexcept>

#include "model/ModelError.hpp"
#include "runtime/StopClock.hpp"
#include "solvers/formulations/BranchEvaluator.hpp"
#include "solvers/formulations/FullSpaceProblem.hpp"

namespace cdpr {

namespace {

void configure(nlopt::opt& opt, const ExtremumQuery& q) {
  opt.set_maxeval(q.limits.iterations);
  opt.set_maxtime(q.limits.seconds);
  opt.set_xtol_rel(q.options.number("xtol_rel", 1e-10));
  opt.set_ftol_rel(q.options.number("ftol_rel", 1e-14));
}

// NLopt's own way out of an objective, when the run is interrupted from outside.
void stopWhenAsked(ExtremumSolution& s) {
  if (!stopRequested()) return;
  s.message = "interrupted";
  throw nlopt::forced_stop();
}

// Runs the optimiser and turns NLopt's result (a code or an exception) into the unified status;
// x holds NLopt's last point whatever happened.
void run(nlopt::opt& opt, std::vector<double>& x, ExtremumSolution& s) {
  double f = 0;
  nlopt::result r = nlopt::FAILURE;
  try {
    r = opt.optimize(x, f);
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const nlopt::forced_stop&) {
    r = nlopt::FORCED_STOP;
  } catch (const std::exception& e) {
    s.message = e.what();
    r = opt.last_optimize_result();
  }
  s.code = std::to_string(static_cast<int>(r));
  switch (r) {
    case nlopt::SUCCESS:
    case nlopt::STOPVAL_REACHED:
    case nlopt::FTOL_REACHED:
    case nlopt::XTOL_REACHED:
    case nlopt::ROUNDOFF_LIMITED:  // stopped by rounding near its optimum: the point stands
      s.status = SolveStatus::Converged;
      break;
    case nlopt::MAXEVAL_REACHED:
      s.status = SolveStatus::IterationLimit;
      s.message = "iteration limit reached (" + std::to_string(opt.get_maxeval()) + ")";
      break;
    case nlopt::MAXTIME_REACHED: {
      s.status = SolveStatus::TimeLimit;
      char text[64];
      std::snprintf(text, sizeof text, "time limit reached (%g s)", opt.get_maxtime());
      s.message = text;
      break;
    }
    default:
      s.status = SolveStatus::Failed;
      if (s.message.empty()) s.message = "NLopt stopped with code " + s.code;
  }
}

// Reduced space: the objective sign * q(p) on the unit box.
ExtremumSolution solveReduced(nlopt::algorithm algorithm, const ExtremumQuery& q) {
  const ExtremaProblem& problem = *q.problem;
  const int np = problem.box.size();
  ExtremumSolution s;
  BranchEvaluator branch(problem, q.quantity, s.evaluations);
  const ParameterBox& box = problem.box;
  const double sign = q.maximize ? -1.0 : 1.0;  // NLopt minimises
  std::string lost;
  auto objective = [&](const std::vector<double>& x, std::vector<double>& grad) {
    stopWhenAsked(s);
    Eigen::VectorXd g;
    double value = 0;
    try {
      value = branch.value(box.fromUnit(x.data()), grad.empty() ? nullptr : &g);
    } catch (const ModelError& e) {
      lost = e.what();
      throw nlopt::forced_stop();
    }
    for (std::size_t j = 0; j < grad.size(); ++j)
      grad[j] = sign * g[j] * box[static_cast<int>(j)].width();
    return sign * value;
  };
  using Objective = decltype(objective);
  nlopt::opt opt(algorithm, static_cast<unsigned>(np));
  opt.set_lower_bounds(std::vector<double>(np, 0.0));
  opt.set_upper_bounds(std::vector<double>(np, 1.0));
  opt.set_min_objective([](const std::vector<double>& x, std::vector<double>& grad,
                           void* data) { return (*static_cast<Objective*>(data))(x, grad); },
                        &objective);
  configure(opt, q);
  std::vector<double> x = box.toUnit(q.start);
  run(opt, x, s);
  if (!lost.empty()) {
    s.status = SolveStatus::Failed;
    s.message = "the branch was lost: " + lost;
    return s;
  }
  s.iterations = static_cast<int>(s.evaluations.objective);
  s.hasPoint = s.status != SolveStatus::Failed;
  s.point = box.fromUnit(x.data());
  if (s.hasPoint) s.value = branch.value(s.point);
  return s;
}

// Full space (FullSpaceProblem): H(u; p) = 0 as one vector equality constraint.
ExtremumSolution solveFullSpace(const ExtremumQuery& q) {
  ExtremumSolution s;
  FullSpaceProblem problem(q, s);
  const int n = problem.variables(), m = problem.constraints();
  auto objective = [&](const std::vector<double>& x, std::vector<double>& grad) {
    stopWhenAsked(s);
    return problem.objective(x.data(), grad.empty() ? nullptr : grad.data());
  };
  auto constraints = [&](double* result, const double* x, double* grad) {
    problem.constraintValues(x, result);
    if (grad) problem.constraintJacobian(x, grad);
  };
  using Objective = decltype(objective);
  using Constraints = decltype(constraints);
  nlopt::opt opt(nlopt::LD_SLSQP, static_cast<unsigned>(n));
  std::vector<double> lower, upper;
  problem.bounds(lower, upper);
  for (double& l : lower) l = std::isinf(l) ? -HUGE_VAL : l;
  for (double& u : upper) u = std::isinf(u) ? HUGE_VAL : u;
  opt.set_lower_bounds(lower);
  opt.set_upper_bounds(upper);
  opt.set_min_objective([](const std::vector<double>& x, std::vector<double>& grad,
                           void* data) { return (*static_cast<Objective*>(data))(x, grad); },
                        &objective);
  opt.add_equality_mconstraint(
      [](unsigned, double* result, unsigned, const double* x, double* grad, void* data) {
        (*static_cast<Constraints*>(data))(result, x, grad);
      },
      &constraints, std::vector<double>(m, 1e-12));
  configure(opt, q);
  std::vector<double> x = problem.start();
  run(opt, x, s);
  s.iterations = static_cast<int>(s.evaluations.objective);
  s.hasPoint = s.status != SolveStatus::Failed;
  problem.finish(x.data(), s);
  return s;
}

// One NLopt algorithm behind the interface, in the reduced or the full space.
class NloptSolver : public ExtremumSolver {
 public:
  NloptSolver(std::string name, std::string description, Capabilities capabilities,
              nlopt::algorithm algorithm, bool fullSpace)
      : ExtremumSolver(std::move(name), std::move(description), capabilities,
                       {{"xtol_rel"}, {"ftol_rel"}}),
        algorithm_(algorithm),
        fullSpace_(fullSpace) {}
  ExtremumSolution solveOne(const ExtremumQuery& q) const override {
    return fullSpace_ ? solveFullSpace(q) : solveReduced(algorithm_, q);
  }

 private:
  nlopt::algorithm algorithm_;
  bool fullSpace_;
};

}  // namespace

std::vector<std::unique_ptr<Solver>> makeNloptSolvers() {
  Capabilities global = localOptimiser(false);
  global.global = true;
  std::vector<std::unique_ptr<Solver>> s;
  s.push_back(std::make_unique<NloptSolver>(
      "nlopt-slsqp", "NLopt SLSQP, full space (u and p, H = 0 as equality constraints)",
      localOptimiser(true), nlopt::LD_SLSQP, true));
  s.push_back(std::make_unique<NloptSolver>(
      "nlopt-lbfgs", "NLopt L-BFGS, reduced space (p only, gradient by implicit differentiation)",
      localOptimiser(true), nlopt::LD_LBFGS, false));
  s.push_back(std::make_unique<NloptSolver>(
      "nlopt-mma", "NLopt MMA, reduced space (p only, gradient by implicit differentiation)",
      localOptimiser(true), nlopt::LD_MMA, false));
  s.push_back(std::make_unique<NloptSolver>("nlopt-cobyla",
                                            "NLopt COBYLA, reduced space, derivative-free",
                                            localOptimiser(false), nlopt::LN_COBYLA, false));
  s.push_back(std::make_unique<NloptSolver>(
      "nlopt-direct", "NLopt DIRECT-L, reduced space, global, derivative-free", global,
      nlopt::GN_DIRECT_L, false));
  return s;
}

}  // namespace cdpr
