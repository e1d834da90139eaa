// Where an optimisation starts, and multi-start.
#pragma once

#include <string>
#include <vector>

#include "solvers/ExtremumBackend.hpp"

namespace cdpr {

// Where an optimisation starts: the box's nominal point, the vertex enumeration's candidate for
// that extremum, or N seeded random points of the box (the best feasible answer is kept).
struct StartRule {
  enum class Kind { Nominal, Vertex, Random } kind = Kind::Nominal;
  int count = 1;
};
// "nominal", "vertex" or "random:N"; throws std::invalid_argument with the reason otherwise.
StartRule parseStartRule(const std::string& text);

// The starting points of a rule for one extremum (vertex: the enumeration's candidate).
std::vector<Eigen::VectorXd> startingPoints(const ExtremaProblem& problem, const StartRule& rule,
                                            const Eigen::VectorXd& vertexCandidate);

// Runs a backend from every starting point and keeps the best feasible answer (else the last).
ExtremumSolution solveFromStarts(const ExtremumBackend& backend, ExtremumQuery query,
                                 const std::vector<Eigen::VectorXd>& starts);

}  // namespace cdpr
