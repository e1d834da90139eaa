// The vertex enumeration (VertexEnumeration.hpp) behind the solver interface, `vertex`: every
// pose extremum's candidate at once, its values the branch's own (continuation).
#pragma once

#include <memory>

#include "solvers/Solver.hpp"

namespace cdpr {

std::unique_ptr<Solver> makeVertexSolver();

}  // namespace cdpr
