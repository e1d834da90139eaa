// Continuation that cannot jump branches: every step's parameter segment gets
// a box U_k that the parametric Krawczyk test proves to hold exactly one solution for every
// parameter of the segment; consecutive boxes are linked by the proven enclosure of the solution
// at their common parameter lying inside the next box, so (by uniqueness) the chain follows one
// continuous branch from the start.
#pragma once

#include <Eigen/Core>

#include "certify/IntervalSystem.hpp"
#include "model/SquareSystem.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

struct CertifiedPath {
  IntervalVector end;        // encloses the branch's solution at `to` (scaled unknowns)
  Eigen::VectorXd endPoint;  // the floating-point solution there, inside `end`
  int steps = 0;             // proven boxes along the path
  int rejected = 0;          // steps halved because the proof failed
};

// From `start`, a solution at `from` (scaled), to `to` along the path of Continuation.hpp.
// Throws BranchLost when a step cannot be proven even at minimumStep (in t), when the start
// cannot be proven to be a solution, or when `clock` (if given) expires on the way.
CertifiedPath certifiedContinuation(const SquareSystem& system, const Eigen::VectorXd& start,
                                    const CableParameters& from, const CableParameters& to,
                                    double minimumStep = 1.0 / 1024,
                                    const StopClock* clock = nullptr);

}  // namespace cdpr
