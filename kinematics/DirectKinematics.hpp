// Direct kinematics (model.md section 3): the pose and forces for given cable parameters.
#pragma once

#include "kinematics/DampedNewton.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

// The square system at fixed parameters, as damped Newton sees it (Fx_i kept positive).
NewtonSystem newtonSystem(const SquareSystem& system, const CableParameters& p);

// Damped Newton from a given configuration (scaled u, in place). Converges to whichever solution
// attracts u; to stay on the robot's branch, use continueBranch instead.
NewtonReport solveDirectKinematics(const SquareSystem& system, const CableParameters& p,
                                   Eigen::VectorXd& u, const NewtonOptions& options = {});

}  // namespace cdpr
