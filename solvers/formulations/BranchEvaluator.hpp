// The reduced-space view of the problem: the quantity as a function of the box coordinates alone,
// q(p) = q(u(p), p) with u(p) the robot's branch (continuation from the last point evaluated,
// which stays in the convex box, or from the nominal solution), and its gradient by the implicit
// function theorem, dq/dp = dq/dp|_u - (dq/du) H_u^-1 H_p. Counts what it evaluates.
#pragma once

#include <Eigen/Core>

#include "model/SquareSystem.hpp"
#include "solvers/Solver.hpp"

namespace cdpr {

class BranchEvaluator {
 public:
  BranchEvaluator(const ExtremaProblem& problem, Quantity quantity, Evaluations& counts);

  // q at the box point p; the gradient with respect to the box coordinates if asked. Throws
  // BranchLost (kinematics/Continuation.hpp) when the branch cannot be followed there.
  double value(const Eigen::VectorXd& point, Eigen::VectorXd* gradient = nullptr);
  // The branch's scaled unknowns at the last point evaluated.
  const Eigen::VectorXd& unknowns() const { return u_; }
  const SquareSystem& system() const { return system_; }

 private:
  const ExtremaProblem& problem_;
  Quantity quantity_;
  Evaluations& counts_;
  SquareSystem system_;
  Eigen::VectorXd u_;
  CableParameters at_;
};

}  // namespace cdpr
