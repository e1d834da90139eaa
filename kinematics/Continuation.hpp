// Continuation along the robot's branch of direct-kinematics solutions (model.md section 4a).
//
// The parameters move from `from` to `to` as t goes from 0 to 1: L0 linearly, E linearly in the
// compliance 1/E (the robot's response is nearly linear in it, so the predictor is better; the
// path stays inside any box that holds both ends). Each step predicts
// with the tangent du/dt = -H_u^-1 H_p dp/dt and is accepted only when the Kantorovich test at the
// prediction passes (Newton then provably converges to the solution that is unique near it);
// otherwise the step is halved. The Lipschitz constants are estimated from the second derivatives
// at the prediction, times a safety factor: an estimate, not yet a proof (certify/ makes it
// rigorous).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "kinematics/DampedNewton.hpp"
#include "model/ModelError.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

// The branch cannot be followed: a cable goes slack, the Jacobian is singular, or the steps
// became too small. The message says which, and where.
class BranchLost : public ModelError {
 public:
  using ModelError::ModelError;
};

struct ContinuationOptions {
  double initialStep = 1.0;  // in t
  double minimumStep = 1.0 / (1 << 24);
  double lipschitzSafety = 2.0;  // Lipschitz estimate = safety * second derivatives at u0
  // The Kantorovich test is made in each of these norms (Continuation.cpp, normFrame: the
  // smallest weight relative to the largest) and the best is kept: soft cables prefer a high
  // floor, stiff ones a low one.
  std::vector<double> frameFloors{1e-1, 1e-3};
  // Whether each prediction must pass the Kantorovich test. Without it the corrector's
  // convergence alone accepts a step: for callers that prove the branch themselves and tie
  // each proof to the nominal branch, for whom the test is a cost only.
  bool kantorovichSteps = true;
  NewtonOptions newton;
};

struct ContinuationStats {
  long acceptedSteps = 0;
  long rejectedSteps = 0;
  long newtonIterations = 0;
  double largestH = 0;  // largest accepted Kantorovich h
  double lastStep = 1;  // the step length the last continuation planned next
  void add(const ContinuationStats& o);
};

// Follows the branch through u (scaled solution at `from`) to `to`; returns the scaled solution
// at `to`. Throws BranchLost.
Eigen::VectorXd continueBranch(const SquareSystem& system, const Eigen::VectorXd& u,
                               const CableParameters& from, const CableParameters& to,
                               const ContinuationOptions& options = {},
                               ContinuationStats* stats = nullptr);

// The point at t of the path from `from` to `to` (see above).
CableParameters interpolate(const CableParameters& from, const CableParameters& to, double t);

}  // namespace cdpr
