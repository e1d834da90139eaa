// Extrema backends by name, so that a command-line flag selects one. Each entry is stateless:
// solve() takes the whole question and returns a result that says itself whether it failed.
// Optimisation backends also answer one extremum at a time (extremum, solveExtremum in
// Recheck.hpp): `compare` and `bench` ask them so.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "problem/ExtremaProblem.hpp"
#include "problem/ExtremaResult.hpp"
#include "solvers/ExtremumBackend.hpp"
#include "solvers/Starts.hpp"

namespace cdpr {

struct Backend {
  std::string name;
  std::string description;
  std::function<ExtremaResult(const ExtremaProblem&)> solve;
  const ExtremumBackend* extremum = nullptr;  // set for the optimisation backends
};

const std::vector<Backend>& backendRegistry();
const Backend* findBackend(const std::string& name);  // nullptr when unknown

// How an optimisation backend is run for `extrema` and `compare`.
struct RunSettings {
  StartRule start;
  std::map<std::string, std::string> options;
  SolveLimits limits;
};

// Every pose extremum by one optimisation backend, each answer re-checked: a point that fails
// the re-check makes the result failed (with the reason).
ExtremaResult solvePoseExtrema(const ExtremumBackend& backend, const ExtremaProblem& problem,
                               const RunSettings& settings = {});

}  // namespace cdpr
