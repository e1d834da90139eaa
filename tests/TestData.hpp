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

// The nitrile robot with its lower cables (3 and 4) up to 50 cm longer than nominal: they hang on
// their own weight (Fx from 9.8 N down to 0.5 N), and no proof of the branch holds there.
inline ExtremaProblem nitrileWithSaggingLowerCables() {
  ExtremaProblem p = problemOf("paper-nitrile-1kg");
  std::vector<BoxCoordinate> params;
  for (int i : {2, 3}) {
    const double L0 = p.nominal.parameters.L0[i];
    params.push_back({ParameterKind::L0, i, L0, L0 + 0.5, L0});
  }
  p.box = ParameterBox(params, p.robot.cableCount(), p.robot.dof());
  return p;
}

// The certified extrema of the pose errors (and tensions), seeded as the certified backend seeds
// them.
inline Certification certify(const ExtremaProblem& p, const CertifyOptions& options,
                             bool pose = true, bool tensions = false) {
  const std::vector<Target> targets = extremaTargets(p.robot, pose, tensions);
  return certifyExtrema(p, targets, options, vertexSeeds(p, targets));
}

}  // namespace cdpr::test
