// Damped Newton for a square system in scaled variables, keeping chosen variables positive.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

namespace cdpr {

struct NewtonOptions {
  int maxIterations = 60;
  double residualTolerance = 1e-13;  // infinity norm of the scaled residual
  double stepTolerance = 1e-13;      // infinity norm of the scaled Newton step
  // A positive variable may lose at most this fraction of its value in one step
  // (fraction-to-the-boundary rule): it can approach zero but never cross it.
  double boundaryFraction = 0.9;
  double minimumDamping = 1e-8;  // give up when the line search needs a smaller step
  double singularRcond = 1e-15;  // reciprocal condition number below which H_u is singular
};

struct NewtonReport {
  bool converged = false;
  int iterations = 0;
  double residual = 0;  // infinity norm of the scaled residual at the returned point
  std::string message;  // why it stopped when not converged
};

// The system as Newton sees it: H(u) and its Jacobian.
struct NewtonSystem {
  std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&)> residual;
  std::function<void(const Eigen::VectorXd&, Eigen::VectorXd&, Eigen::MatrixXd&)> linearize;
  std::vector<int> positive;  // indices that must stay > 0
};

// Iterates from u, in place. A start that violates the positivity is refused (not converged).
NewtonReport dampedNewton(const NewtonSystem& system, Eigen::VectorXd& u,
                          const NewtonOptions& options = {});

}  // namespace cdpr
