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

// Runs a backend from the starting points in turn and keeps the best feasible answer (else the
// last); evaluations and seconds are the sums over the starts. The query's time limit holds for
// all the starts together: each gets what the earlier ones left, and those that find none left
// (or an interruption) are not run, which the answer's message says ("3 of 1000 starts run:
// time limit"). A search so cut with no feasible answer is a time limit, not a failure.
ExtremumSolution solveFromStarts(const ExtremumSolver& backend, ExtremumQuery query,
                                 const std::vector<Eigen::VectorXd>& starts);

}  // namespace cdpr
