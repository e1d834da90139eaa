// Paths of the shipped data, and the problems built from them.
#pragma once

#include <string>

#include "io/CaseFile.hpp"
#include "problem/BuildProblem.hpp"

namespace cdpr::test {

inline std::string dataPath(const std::string& relative) {
  return std::string(CDPR_DATA_DIR) + "/" + relative;
}

inline ExtremaProblem problemOf(const std::string& caseName) {
  return buildProblem(loadCase(dataPath("cases/" + caseName + ".json")));
}

}  // namespace cdpr::test
