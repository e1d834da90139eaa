// What `extrema` reports of a backend's re-checked answer to every pose target (min, then max,
// of each coordinate): per coordinate the values and points, ok only if every answer converged
// and passed the re-check. A backend with exact values keeps its own; the others' are the
// re-check's.
#pragma once

#include "problem/ExtremaResult.hpp"
#include "solvers/Solver.hpp"

namespace cdpr {

ExtremaResult poseExtremaOf(const Solver& backend, const ExtremaProblem& problem,
                            const ExtremaQuery& query, const ExtremaAnswer& answer);

}  // namespace cdpr
