// What the interface checks itself of every backend's answer, whatever the backend said: the
// point lies in the box, the robot's branch reaches it (continuation from the nominal solution),
// and for a formulation that returns the unknowns too, they solve H = 0 with every Fx > 0 and are
// the branch's (not another solution of H = 0). The quantity is then recomputed on the branch.
#pragma once

#include "solvers/Solver.hpp"

namespace cdpr {

constexpr double kBoxTolerance = 1e-9;       // relative to each side of the box
constexpr double kResidualTolerance = 1e-8;  // scaled residual, full-space formulations
constexpr double kBranchTolerance = 1e-6;    // scaled distance to the branch's solution

void recheck(const ExtremaProblem& problem, const Quantity& quantity, ExtremumSolution& solution);

// One extremum by an optimisation backend: timed, an exception turned into a failure, the point
// re-checked.
ExtremumSolution solveExtremum(const ExtremumSolver& backend, const ExtremumQuery& query);

// Any backend on a query, every solution re-checked: what every caller runs.
ExtremaAnswer solveExtrema(const Solver& backend, const ExtremaQuery& query);

}  // namespace cdpr
