// Every backend by name, so that a flag selects one. Backends this build was made without are
// listed too (available() is false), as Drake lists its solvers that were not compiled in.
#pragma once

#include <string>
#include <vector>

#include "solvers/Solver.hpp"

namespace cdpr {

// In the order `cdprbound backends` lists them.
const std::vector<const Solver*>& allSolvers();
const Solver* findSolver(const std::string& name);  // nullptr when unknown
// The backend that proves its answers: the reference of compare and bench.
const Solver& referenceSolver();
// The backend whose answers are the candidates of the others (--start vertex) and the seeds of the
// reference: the vertex enumeration.
const Solver& candidateSolver();

}  // namespace cdpr
