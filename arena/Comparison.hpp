// Every backend against the certified answer (interfaces.md, `compare`): per backend and target,
// the backend's point re-checked by the interface and judged
//   global     feasible, and within alpha of the certified extremum,
//   local      feasible, but worse than that,
//   infeasible the point fails the re-check (residual, Fx <= 0, outside the box, another branch),
//   failed     no point: an error, or the iteration or time limit,
//   unjudged   (an extension) the certified answer itself could not be completed.
#pragma once

#include <string>
#include <vector>

#include "solvers/Solver.hpp"

namespace cdpr {

enum class Verdict { Global, Local, Infeasible, Failed, Unjudged };
const char* verdictName(Verdict v);

struct ComparisonRow {
  std::string backend;
  Target target;
  ExtremumSolution solution;
  Verdict verdict = Verdict::Failed;
  double gap = 0;  // distance of the re-checked value to the certified bound
};

struct Comparison {
  ExtremaAnswer reference;  // the certified backend's, its certification included
  std::vector<ComparisonRow> rows;
  const Certification& certification() const { return *reference.certification; }
};

struct ComparisonRequest {
  std::vector<std::string> backends;  // registry names; backends that prove are the reference
  bool pose = true, tensions = false;
  RunSettings run;        // of the compared backends
  RunSettings reference;  // of the certified one
  ComparisonRequest() { reference.limits.seconds = 120; }
};

// The candidate backend's (the vertex enumeration's) answer to the targets it takes, and its point
// for each target (empty where it has none): the reference's seeds, the starts of --start vertex.
struct Candidates {
  ExtremaAnswer answer;            // to the targets it was asked, in order
  std::vector<std::size_t> asked;  // the index of each of those among all targets
  std::vector<Eigen::VectorXd> points;
};
Candidates candidatesFor(const ExtremaProblem& problem, const std::vector<Target>& targets,
                         const RunSettings& run);

// The verdict on one re-checked solution against the certified extremum.
void judge(ComparisonRow& row, const CertifiedExtremum& reference, double alpha);

Comparison compareBackends(const ExtremaProblem& problem, const ComparisonRequest& request);

}  // namespace cdpr
