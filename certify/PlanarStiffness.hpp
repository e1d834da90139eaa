// A lower bound of a planar robot's stiffness over a set of its states (PlanarPoseState.hpp):
// of the smallest eigenvalue of -G_X's symmetric part, G the wrench about P and X the pose
// (x, z, theta) [m, m, rad], in the Euclidean norm of X.
//
// The robot is conservative, so -G_X is the Hessian of its potential energy: the sum over the
// cables of J_i^T K_i J_i (K_i the cable's stiffness at B, the inverse of its flexibility, J_i the
// rate of B_i in the pose) plus the sum of f . (R b) over the forces on the platform (its
// turning). A state set where the forces range over orders of magnitude only lowers the bound.
#pragma once

#include "certify/PlanarPoseState.hpp"

namespace cdpr {

// -infinity where a cable's flexibility cannot be bounded over the states.
double stiffnessBound(const PoseState& s);

}  // namespace cdpr
