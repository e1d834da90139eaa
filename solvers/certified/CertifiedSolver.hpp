// The interval certifier (certify/Certifier.hpp) behind the solver interface, `certified`: the
// reference answer of compare and bench. Seeds its searches with the query's candidates, or, when
// it has none, with the vertex enumeration's (boxes of at most kSeedingParameters parameters,
// whose 2^n vertices stay cheap). Per extremum: the run's time limit; options max_boxes (search
// boxes), tension_alpha [N], cover_boxes and cover_seconds (the cover's budget).
#pragma once

#include <memory>

#include "solvers/Solver.hpp"

namespace cdpr {

constexpr int kSeedingParameters = 12;

// The certifier's settings from a run's (the pose alpha is the problem's).
CertifyOptions certifyOptionsOf(const ExtremaProblem& problem, const RunSettings& run);

// The vertex enumeration's point for each pose target (the seeds the solver uses when the query
// has none); none where the box is too large or the enumeration fails.
std::vector<Eigen::VectorXd> vertexSeeds(const ExtremaProblem& problem,
                                         const std::vector<Target>& targets);

std::unique_ptr<Solver> makeCertifiedSolver();

}  // namespace cdpr
