#include "arena/Comparison.hpp"

#include <algorithm>

#include "solvers/Recheck.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::Global:
      return "global";
    case Verdict::Local:
      return "local";
    case Verdict::Infeasible:
      return "infeasible";
    case Verdict::Unjudged:
      return "unjudged";
    case Verdict::Failed:
      break;
  }
  return "failed";
}

void judge(ComparisonRow& row, const CertifiedExtremum& reference, double alpha) {
  const ExtremumSolution& s = row.solution;
  if (s.status != SolveStatus::Converged || !s.hasPoint) {
    row.verdict = Verdict::Failed;
    return;
  }
  if (!s.feasible) {
    row.verdict = Verdict::Infeasible;
    return;
  }
  if (!reference.certified) {
    row.verdict = Verdict::Unjudged;
    return;
  }
  row.gap = row.target.maximize ? reference.search.upper - s.checkedValue
                                : s.checkedValue - reference.search.lower;
  row.verdict = row.gap <= alpha ? Verdict::Global : Verdict::Local;
}

namespace {

// The query of a backend: the targets it answers, the candidates that go with them.
ExtremaQuery queryFor(const Solver& backend, const ExtremaProblem& problem,
                      const std::vector<Target>& targets,
                      const std::vector<Eigen::VectorXd>& candidates, const RunSettings& run,
                      std::vector<std::size_t>& asked) {
  ExtremaQuery q;
  q.problem = &problem;
  q.run = run;
  asked.clear();
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (backend.capabilities().poseOnly && targets[t].quantity.kind != QuantityKind::PoseError)
      continue;
    asked.push_back(t);
    q.targets.push_back(targets[t]);
    q.candidates.push_back(candidates[t]);
  }
  return q;
}

}  // namespace

Candidates candidatesFor(const ExtremaProblem& problem, const std::vector<Target>& targets,
                         const RunSettings& run) {
  Candidates k;
  const Solver& candidates = candidateSolver();
  const ExtremaQuery query = queryFor(candidates, problem, targets,
                                      std::vector<Eigen::VectorXd>(targets.size()), run, k.asked);
  k.answer = solveExtrema(candidates, query);
  k.points.resize(targets.size());
  for (std::size_t i = 0; i < k.asked.size(); ++i)
    if (k.answer.solutions[i].hasPoint) k.points[k.asked[i]] = k.answer.solutions[i].point;
  return k;
}

Comparison compareBackends(const ExtremaProblem& problem, const ComparisonRequest& request) {
  const std::vector<Target> targets = extremaTargets(problem.robot, request.pose, request.tensions);
  // The candidates, once: the reference's seeds, the starts of --start vertex, and the rows of
  // the candidate backend if it is compared. On a box too large for its 2^n vertices to be a
  // cheap seed, they are made only when they are asked for; the reference then seeds itself.
  const Solver& candidates = candidateSolver();
  const bool candidatesAsked = request.run.start.kind == StartRule::Kind::Vertex ||
                               std::find(request.backends.begin(), request.backends.end(),
                                         candidates.name()) != request.backends.end();
  const bool useCandidates = candidatesAsked || problem.box.size() <= kSeedingParameters;
  const Candidates made =
      useCandidates ? candidatesFor(problem, targets, RunSettings{}) : Candidates{};
  const std::vector<Eigen::VectorXd> points =
      useCandidates ? made.points : std::vector<Eigen::VectorXd>(targets.size());
  std::vector<std::size_t> asked;

  Comparison c;
  const Solver& reference = referenceSolver();
  ExtremaQuery referenceQuery;
  referenceQuery.problem = &problem;
  referenceQuery.targets = targets;
  referenceQuery.run = request.reference;
  if (useCandidates) referenceQuery.candidates = points;
  c.reference = solveExtrema(reference, referenceQuery);
  const Certification& certified = c.certification();

  for (const std::string& name : request.backends) {
    const Solver* backend = findSolver(name);
    if (!backend || backend->capabilities().certified) continue;
    const ExtremaQuery query = queryFor(*backend, problem, targets, points, request.run, asked);
    const ExtremaAnswer answer =
        backend == &candidates ? made.answer : solveExtrema(*backend, query);
    for (std::size_t k = 0; k < asked.size(); ++k) {
      ComparisonRow row;
      row.backend = name;
      row.target = targets[asked[k]];
      row.solution = answer.solutions[k];
      const bool pose = row.target.quantity.kind == QuantityKind::PoseError;
      judge(row, certified.extrema[asked[k]], pose ? certified.alpha : certified.tensionAlpha);
      c.rows.push_back(std::move(row));
    }
  }
  return c;
}

}  // namespace cdpr
