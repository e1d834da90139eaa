// Paths of the shipped data, and the problems built from them: what the tests and the benchmarks
// load their cases with.
#pragma once

#include <string>

#include "io/CaseFile.hpp"
#include "problem/BuildProblem.hpp"
#include "solvers/certified/CertifiedSolver.hpp"

namespace cdpr::test {

inline std::string dataPath(const std::string& relative) {
  return std::string(CDPR_DATA_DIR) + "/" + relative;
}

inline ExtremaProblem problemOf(const std::string& caseName) {
  return buildProblem(loadCase(dataPath("cases/" + caseName + ".json")));
}

// The certified extrema of the pose errors (and tensions), seeded as the certified backend seeds
// them.
inline Certification certify(const ExtremaProblem& p, const CertifyOptions& options,
                             bool pose = true, bool tensions = false) {
  const std::vector<Target> targets = extremaTargets(p.robot, pose, tensions);
  return certifyExtrema(p, targets, options, vertexSeeds(p, targets));
}

}  // namespace cdpr::test
