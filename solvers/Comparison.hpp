// Every backend against the certified answer (interfaces.md, `compare`): per backend, coordinate
// and sense, the backend's point re-checked by the interface and classified
//   global     feasible, and within alpha of the certified extremum,
//   local      feasible, but worse than that,
//   infeasible the point fails the re-check (residual, Fx <= 0, outside the box, another branch),
//   failed     no point: an error, or the iteration or time limit,
//   unjudged   (an extension) the certified answer itself could not be completed.
#pragma once

#include <string>
#include <vector>

#include "certify/Certifier.hpp"
#include "solvers/BackendRegistry.hpp"

namespace cdpr {

struct ComparisonRow {
  std::string backend;
  Quantity quantity;
  bool maximize = false;
  ExtremumSolution solution;
  std::string status;  // global, local, infeasible, failed, unjudged
  double gap = 0;      // distance of the re-checked value to the certified bound
};

struct Comparison {
  Certification certified;
  std::vector<ComparisonRow> rows;
};

struct ComparisonRequest {
  std::vector<std::string> backends;  // registry names; the certified one is the reference
  RunSettings run;
  CertifyOptions certify;
};

// The classification of one re-checked solution against the certified extremum.
void classify(ComparisonRow& row, const CertifiedExtremum& reference, double alpha);

Comparison compareBackends(const ExtremaProblem& problem, const ComparisonRequest& request);

}  // namespace cdpr
