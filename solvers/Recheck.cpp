#include "solvers/Recheck.hpp"

#include <chrono>

#include "kinematics/Continuation.hpp"
#include "problem/Reference.hpp"

namespace cdpr {

void recheck(const ExtremaProblem& problem, const Quantity& quantity, ExtremumSolution& s) {
  s.checked = true;
  s.feasible = false;
  if (!s.hasPoint) {
    s.recheck = "no point returned";
    return;
  }
  for (int j = 0; j < problem.box.size(); ++j) {
    const BoxCoordinate& b = problem.box[j];
    const double slack = kBoxTolerance * (b.upper - b.lower);
    if (!(s.point[j] >= b.lower - slack && s.point[j] <= b.upper + slack)) {
      s.recheck = "parameter " + std::to_string(j + 1) + " is outside the box";
      return;
    }
  }
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  const CableParameters p = problem.box.at(problem.nominal.parameters, s.point);
  Eigen::VectorXd branch, reference;
  try {
    branch = continueBranch(system, system.toScaled(problem.nominal.configuration),
                            problem.nominal.parameters, p);
    reference = measuredFromReference(problem, quantity)
                    ? referenceAt(problem, system, s.point).pose
                    : problem.nominal.configuration.pose;
  } catch (const ModelError& e) {
    s.recheck = std::string("the robot's branch does not reach the point: ") + e.what();
    return;
  }
  if (s.u.size() > 0) {
    Eigen::VectorXd h;
    system.residual(s.u, p, h);
    if (!(h.lpNorm<Eigen::Infinity>() <= kResidualTolerance)) {
      s.recheck = "the returned unknowns do not solve H = 0 (residual " +
                  messageNumber(h.lpNorm<Eigen::Infinity>()) + ")";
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
  s.checkedValue = quantityAt(system, quantity, branch, p, reference);
  s.feasible = true;
}

ExtremumSolution solveExtremum(const ExtremumSolver& backend, const ExtremumQuery& query) {
  const auto started = std::chrono::steady_clock::now();
  ExtremumSolution s;
  try {
    s = backend.solveOne(query);
  } catch (const std::exception& e) {
    s = ExtremumSolution{};
    s.status = SolveStatus::Failed;
    s.message = e.what();
  }
  s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  recheck(*query.problem, query.quantity, s);
  return s;
}

ExtremaAnswer solveExtrema(const Solver& backend, const ExtremaQuery& query) {
  ExtremaAnswer answer = backend.solve(query);
  for (std::size_t t = 0; t < answer.solutions.size(); ++t)
    if (!answer.solutions[t].checked)
      recheck(*query.problem, query.targets[t].quantity, answer.solutions[t]);
  return answer;
}

}  // namespace cdpr
