// The quantities of problem/Quantity.hpp in intervals: enclosures of their values and of their
// derivatives with respect to the parameters over boxes of the branch.
#pragma once

#include <vector>

#include "certify/IntervalSystem.hpp"
#include "problem/Quantity.hpp"

namespace cdpr {

// Encloses the quantity for unknowns U (scaled, SquareSystem's order) and parameters P; the pose
// error is taken from nominalPose (physical units).
Interval quantityValue(const SquareSystem& system, const Quantity& q, const IntervalVector& U,
                       const IntervalParameters& P, const Eigen::VectorXd& nominalPose);

// Encloses dq/dp (parameter-vector order: L0_1..L0_n, E_1..E_n) from Y = du/dp over the same box.
std::vector<Interval> quantityGradient(const SquareSystem& system, const Quantity& q,
                                       const IntervalVector& U, const IntervalParameters& P,
                                       const IntervalMatrix& Y);

}  // namespace cdpr
