#include "solvers/certified/CertifiedSolver.hpp"

#include <algorithm>

#include "solvers/formulations/BranchEvaluator.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {

namespace {

// A count given as an option value (a double): cut to what a long holds before it becomes one.
long countOption(const OptionValues& options, const std::string& key, long fallback) {
  constexpr double kLargest = 1e15;
  return static_cast<long>(std::min(options.number(key, static_cast<double>(fallback)), kLargest));
}

}  // namespace

CertifyOptions certifyOptionsOf(const ExtremaProblem& problem, const RunSettings& run) {
  CertifyOptions o;
  o.alpha = problem.alpha;
  o.tensionAlpha = run.options.number("tension_alpha", o.tensionAlpha);
  o.maxBoxes = countOption(run.options, "max_boxes", o.maxBoxes);
  o.seconds = run.limits.seconds;
  // A budget given is kept as given; the default one grows with the cells proven.
  if (run.options.has("cover_boxes")) {
    o.cover.maxBoxes = countOption(run.options, "cover_boxes", o.cover.maxBoxes);
    o.cover.triesPerCell = 0;
  }
  o.cover.seconds = run.options.number("cover_seconds", o.cover.seconds);
  return o;
}

std::vector<Eigen::VectorXd> gradientSeeds(const ExtremaProblem& problem,
                                           const std::vector<Target>& targets) {
  std::vector<Eigen::VectorXd> seeds(targets.size());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    Evaluations counts;
    BranchEvaluator branch(problem, targets[t].quantity, counts);
    Eigen::VectorXd g;
    try {
      branch.value(problem.box.nominalPoint(), &g);
    } catch (const ModelError&) {
      continue;  // no seed: the search finds its own points
    }
    std::vector<int> signs(problem.box.size());
    for (int j = 0; j < problem.box.size(); ++j)
      signs[j] = (g[j] >= 0) == targets[t].maximize ? 1 : -1;
    seeds[t] = problem.box.vertex(signs);
  }
  return seeds;
}

std::vector<Eigen::VectorXd> vertexSeeds(const ExtremaProblem& problem,
                                         const std::vector<Target>& targets) {
  std::vector<Eigen::VectorXd> seeds(targets.size());
  if (problem.box.size() > kSeedingParameters) return gradientSeeds(problem, targets);
  ExtremaResult vertices;
  try {
    vertices = enumerateVertices(problem);
  } catch (const ModelError&) {
    return seeds;
  }
  for (std::size_t t = 0; t < targets.size(); ++t) {
    if (targets[t].quantity.kind != QuantityKind::PoseError) continue;
    const CoordinateExtrema& e = vertices.extrema[targets[t].quantity.index];
    seeds[t] = (targets[t].maximize ? e.max : e.min).point;
  }
  return seeds;
}

namespace {

class CertifiedSolver : public Solver {
 public:
  CertifiedSolver()
      : Solver("certified", "interval-certified global extrema (the reference)",
               [] {
                 Capabilities c;
                 c.global = true;
                 c.certified = true;
                 c.derivatives = true;
                 c.exactValues = true;
                 return c;
               }(),
               {{"max_boxes"}, {"tension_alpha"}, {"cover_boxes"}, {"cover_seconds"}}) {}

  ExtremaAnswer solve(const ExtremaQuery& query) const override {
    const ExtremaProblem& problem = *query.problem;
    const bool given = !query.candidates.empty();
    auto certification = std::make_shared<Certification>(
        certifyExtrema(problem, query.targets, certifyOptionsOf(problem, query.run),
                       given ? query.candidates : vertexSeeds(problem, query.targets)));
    ExtremaAnswer answer;
    answer.seconds = certification->seconds;
    for (const CertifiedExtremum& e : certification->extrema) {
      ExtremumSolution s;
      s.seconds = e.search.stats.seconds;
      s.iterations = static_cast<int>(e.search.stats.boxes);
      s.status = e.certified ? SolveStatus::Converged : SolveStatus::Failed;
      s.message = e.reason;
      s.hasPoint = e.search.found;
      if (s.hasPoint) {
        s.point = Eigen::Map<const Eigen::VectorXd>(e.search.best.data(),
                                                    static_cast<int>(e.search.best.size()));
        s.value = e.value;
      }
      answer.solutions.push_back(std::move(s));
    }
    answer.certification = std::move(certification);
    return answer;
  }
};

}  // namespace

std::unique_ptr<Solver> makeCertifiedSolver() { return std::make_unique<CertifiedSolver>(); }

}  // namespace cdpr
