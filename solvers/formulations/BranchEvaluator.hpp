// The reduced-space view of the problem: the quantity as a function of the box coordinates alone,
// q(p) = q(u(p), p) with u(p) the robot's branch (continuation from the last point evaluated,
// which stays in the convex box, or from the nominal solution), and its gradient by the implicit
// function theorem, dq/dp = dq/dp|_u - (dq/du) H_u^-1 H_p. A pose error over a region of nominal
// states is measured from the branch at the point's reference (problem/Reference.hpp), followed
// alongside, and its gradient along the region's coordinates loses the reference's own.
// Counts what it evaluates.
#pragma once

#include <Eigen/Core>

#include "model/SquareSystem.hpp"
#include "problem/Reference.hpp"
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
  // dq/dp over the model's parameters (H_p's columns) at u and p, q's own derivatives given.
  Eigen::VectorXd implicitGradient(const Eigen::VectorXd& u, const CableParameters& p,
                                   const Eigen::VectorXd& du, const Eigen::VectorXd& dp) const;

  const ExtremaProblem& problem_;
  Quantity quantity_;
  Evaluations& counts_;
  SquareSystem system_;
  Eigen::VectorXd u_;
  CableParameters at_;
  Reference reference_;
};

}  // namespace cdpr
