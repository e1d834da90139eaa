// Ceres (2.1) formulation of one extremum, `ceres`. Ceres minimises sums of squares under bounds
// and has no equality constraints, so the problem is posed in the reduced space: the box
// coordinates (scaled to [0, 1], Ceres bounds) are the only parameters, u(p) follows the branch
// (BranchEvaluator), and the one residual is r(p) = s q(p) - t (s = +1 for a minimum, -1 for a
// maximum): while r > 0, min r^2 is min s q. t moves in rounds, one tangent reach below the
// current value, so that the Gauss-Newton model's aim (r = 0) is about as far as q can go; the
// Jacobian comes from the implicit function theorem.
// Limits of the formulation: a Gauss-Newton step on r = s q - t is a gradient step scaled by r,
// so convergence in the interior is linear at best, and an interior extremum is found only as a
// point where the gradient vanishes. Options: function_tolerance, gradient_tolerance (numbers).
#pragma once

#include <memory>

#include "solvers/Solver.hpp"

namespace cdpr {

std::unique_ptr<Solver> makeCeresSolver();

}  // namespace cdpr
