// A tight enclosure of H_u over a box: the centered (mean-value) form
//   H_u(U, P) in H_u(u~, p~) + sum_v d(H_u)/dv (U, P) (V_v - v~_v),
// v running over the unknowns and the cable parameters. The second derivatives are evaluated in
// intervals (nested duals), where their overestimation is multiplied by the box's radius; the
// direct interval evaluation of H_u loses far more to the dependency problem of the Irvine
// functions (their differences of nearly equal terms).
#pragma once

#include "certify/IntervalSystem.hpp"

namespace cdpr {

IntervalMatrix centeredJacobianEnclosure(const SquareSystem& system, const IntervalVector& U,
                                         const ParameterBox& P);

}  // namespace cdpr
