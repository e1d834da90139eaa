#include "solvers/Recheck.hpp"

#include <chrono>

#include "kinematics/Continuation.hpp"

namespace cdpr {

const char* statusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::IterationLimit:
      return "iteration limit";
    case SolveStatus::TimeLimit:
      return "time limit";
    case SolveStatus::Failed:
      break;
  }
  return "failed";
}

void recheck(const ExtremumQuery& query, ExtremumSolution& s) {
  s.feasible = false;
  if (!s.hasPoint) {
    s.recheck = "no point returned";
    return;
  }
  const ExtremaProblem& problem = *query.problem;
  for (int j = 0; j < problem.box.size(); ++j) {
    const UncertainParameter& b = problem.box[j];
    const double slack = kBoxTolerance * (b.upper - b.lower);
    if (!(s.point[j] >= b.lower - slack && s.point[j] <= b.upper + slack)) {
      s.recheck = "parameter " + std::to_string(j + 1) + " is outside the box";
      return;
    }
  }
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  const CableParameters p = problem.box.at(problem.nominal.parameters, s.point);
  Eigen::VectorXd branch;
  try {
    branch = continueBranch(system, system.toScaled(problem.nominal.configuration),
                            problem.nominal.parameters, p);
  } catch (const ModelError& e) {
    s.recheck = std::string("the robot's branch does not reach the point: ") + e.what();
    return;
  }
  if (s.u.size() > 0) {
    Eigen::VectorXd h;
    system.residual(s.u, p, h);
    if (!(h.lpNorm<Eigen::Infinity>() <= kResidualTolerance)) {
      s.recheck = "the returned unknowns do not solve H = 0 (residual " +
                  std::to_string(h.lpNorm<Eigen::Infinity>()) + ")";
      return;
    }
    for (int j : system.positiveVariables())
      if (!(s.u[j] > 0)) {
        s.recheck = "cable " + std::to_string((j - system.dof()) / 2 + 1) + " pushes (Fx <= 0)";
        return;
      }
    if (!((s.u - branch).lpNorm<Eigen::Infinity>() <= kBranchTolerance)) {
      s.recheck = "the returned unknowns are another solution of H = 0, not the robot's branch";
      return;
    }
  }
  s.checkedValue =
      quantityAt(system, query.quantity, branch, p, problem.nominal.configuration.pose);
  s.feasible = true;
}

ExtremumSolution solveExtremum(const ExtremumBackend& backend, const ExtremumQuery& query) {
  const auto started = std::chrono::steady_clock::now();
  ExtremumSolution s;
  try {
    s = backend.solve(query);
  } catch (const std::exception& e) {
    s = ExtremumSolution{};
    s.status = SolveStatus::Failed;
    s.message = e.what();
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  recheck(query, s);
  return s;
}

}  // namespace cdpr
