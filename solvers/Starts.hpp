// Where an optimisation starts, and multi-start.
#pragma once

#include <string>
#include <vector>

#include "solvers/Solver.hpp"

namespace cdpr {

// "nominal", "vertex" or "random:N"; throws std::invalid_argument with the reason otherwise.
StartRule parseStartRule(const std::string& text);

// The starting points of a rule for one extremum (vertex: the candidate, else the nominal).
std::vector<Eigen::VectorXd> startingPoints(const ExtremaProblem& problem, const StartRule& rule,
                                            const Eigen::VectorXd& vertexCandidate);

// Runs a backend from every starting point and keeps the best feasible answer (else the last);
// evaluations and seconds are the sums over the starts.
ExtremumSolution solveFromStarts(const ExtremumSolver& backend, ExtremumQuery query,
                                 const std::vector<Eigen::VectorXd>& starts);

}  // namespace cdpr
