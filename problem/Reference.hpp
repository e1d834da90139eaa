// What the error at a point of the box is measured from. Without a region it is the nominal
// solution. With a region of nominal states (an L0 box, the paper's section VI) it is the
// robot's branch at the point's reference (ParameterBox::referencePoint: the region's lengths,
// the uncertain parameters at their nominal values), reached by continuation from the nominal.
#pragma once

#include <Eigen/Core>

#include "model/SquareSystem.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/Quantity.hpp"

namespace cdpr {

struct Reference {
  Eigen::VectorXd u;  // scaled unknowns of the branch there
  CableParameters parameters;
  Eigen::VectorXd pose;  // [m], [rad]: the pose the error is measured from
};

// The model's parameters at the box's nominal point: the nominal solution's, with the box's
// parameter layout (a zero load when the box varies the load), so that proofs there and over
// its cells compare coordinate for coordinate.
CableParameters nominalOfBox(const ExtremaProblem& problem);

// Whether the quantity is measured from a reference of its own at each point: a pose error over
// a region. Every other quantity is measured from the nominal pose, or is no error at all.
inline bool measuredFromReference(const ExtremaProblem& problem, const Quantity& q) {
  return problem.box.hasLengthRegion() && q.kind == QuantityKind::PoseError;
}

// The nominal solution itself, with the box's parameter layout.
Reference nominalReference(const ExtremaProblem& problem, const SquareSystem& system);

// The reference of a box point; `near` (a reference of the same problem) warm-starts the
// continuation, the nominal being the fallback that defines the branch. Throws BranchLost
// (kinematics/Continuation.hpp) when the branch does not reach it.
Reference referenceAt(const ExtremaProblem& problem, const SquareSystem& system,
                      const Eigen::VectorXd& point, const Reference* near = nullptr);

}  // namespace cdpr
