// Extrema backends by name, so that a command-line flag selects one. Each entry is stateless:
// solve() takes the whole question and returns a result that says itself whether it failed.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "problem/ExtremaProblem.hpp"
#include "solvers/ExtremaResult.hpp"

namespace cdpr {

struct Backend {
  std::string name;
  std::string description;
  std::function<ExtremaResult(const ExtremaProblem&)> solve;
};

const std::vector<Backend>& backendRegistry();
const Backend* findBackend(const std::string& name);  // nullptr when unknown

}  // namespace cdpr
