// The interval certifier (certify/Certifier.hpp) behind the solver interface, `certified`: the
// reference answer of compare and bench. Seeds its searches with the query's candidates, or, when
// it has none, with the vertex enumeration's (boxes of at most kSeedingParameters parameters,
// whose 2^n vertices stay cheap) or, on larger boxes, with the vertex that the gradient at the
// nominal point points to (one continuation and one gradient per target: the extrema of most
// cases sit where the quantity is monotone). Per extremum: the run's time limit; options max_boxes
// (search boxes), tension_alpha [N], cover_boxes and cover_seconds (the cover's budget).
#pragma once

#include <memory>

#include "solvers/Solver.hpp"

namespace cdpr {

// The certifier's settings from a run's (the pose alpha is the problem's).
CertifyOptions certifyOptionsOf(const ExtremaProblem& problem, const RunSettings& run);

// For every target, the vertex where each parameter sits on the side that the quantity's
// derivative at the nominal point favours (none where the branch cannot be followed there).
std::vector<Eigen::VectorXd> gradientSeeds(const ExtremaProblem& problem,
                                           const std::vector<Target>& targets);

// The seeds the solver uses when the query has none: the vertex enumeration's point for each pose
// target (none where it fails), or on boxes of more than kSeedingParameters parameters the
// gradient's vertex of every target.
std::vector<Eigen::VectorXd> vertexSeeds(const ExtremaProblem& problem,
                                         const std::vector<Target>& targets);

std::unique_ptr<Solver> makeCertifiedSolver();

}  // namespace cdpr
