#include "solvers/BackendRegistry.hpp"

#include <chrono>

#include "certify/Certifier.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/ceres/CeresBackend.hpp"
#include "solvers/ipopt/IpoptBackend.hpp"
#include "solvers/nlopt/NloptBackends.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {

namespace {

ExtremaResult solveByVertices(const ExtremaProblem& problem) {
  try {
    return enumerateVertices(problem);
  } catch (const ModelError& e) {
    ExtremaResult failed;
    failed.backend = "vertex";
    failed.message = e.what();
    return failed;
  }
}

// The certified extrema as an extrema result: the best certified point of each.
ExtremaResult solveByCertification(const ExtremaProblem& problem) {
  CertifyOptions options;
  options.alpha = problem.alpha;
  const Certification c = certifyExtrema(problem, options);
  ExtremaResult r;
  r.backend = "certified";
  r.seconds = c.seconds;
  r.extrema.resize(problem.robot.dof());
  r.ok = true;
  for (const CertifiedExtremum& e : c.extrema) {
    if (!e.certified) {
      r.ok = false;
      r.message = e.quantity.name + ": " + e.reason;
      continue;
    }
    ExtremumPoint& x =
        e.maximize ? r.extrema[e.quantity.index].max : r.extrema[e.quantity.index].min;
    x.value = e.search.bestValue.mid();
    x.point = Eigen::Map<const Eigen::VectorXd>(e.search.best.data(), e.search.best.size());
    x.vertex = problem.box.signsAt(x.point);
  }
  return r;
}

const std::vector<ExtremumBackend>& optimisationBackends() {
  static const std::vector<ExtremumBackend> all = [] {
    std::vector<ExtremumBackend> b{ipoptBackend()};
    for (ExtremumBackend& n : nloptBackends()) b.push_back(std::move(n));
    b.push_back(ceresBackend());
    return b;
  }();
  return all;
}

}  // namespace

ExtremaResult solvePoseExtrema(const ExtremumBackend& backend, const ExtremaProblem& problem,
                               const RunSettings& settings) {
  const auto started = std::chrono::steady_clock::now();
  ExtremaResult r;
  r.backend = backend.name;
  r.ok = true;
  ExtremaResult vertices;
  if (settings.start.kind == StartRule::Kind::Vertex) vertices = enumerateVertices(problem);
  for (const Quantity& q : poseQuantities(problem.robot)) {
    CoordinateExtrema e;
    for (bool maximize : {false, true}) {
      ExtremumQuery query;
      query.problem = &problem;
      query.quantity = q;
      query.maximize = maximize;
      query.limits = settings.limits;
      query.options = settings.options;
      const Eigen::VectorXd candidate =
          vertices.extrema.empty()
              ? Eigen::VectorXd()
              : (maximize ? vertices.extrema[q.index].max : vertices.extrema[q.index].min).point;
      const ExtremumSolution s =
          solveFromStarts(backend, query, startingPoints(problem, settings.start, candidate));
      r.evaluations += s.evaluations.branch + s.evaluations.objective;
      if (!s.feasible || s.status != SolveStatus::Converged) {
        r.ok = false;
        r.message = q.name + (maximize ? " max: " : " min: ") +
                    (s.status != SolveStatus::Converged
                         ? statusName(s.status) + std::string(": ") + s.message
                         : s.recheck);
      }
      (maximize ? e.max : e.min) = {s.checkedValue, s.point,
                                    problem.box.signsAt(s.point, kBoxTolerance)};
    }
    r.extrema.push_back(e);
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return r;
}

const std::vector<Backend>& backendRegistry() {
  static const std::vector<Backend> registry = [] {
    std::vector<Backend> r{
        {"vertex", "every vertex of the box by certified-step continuation (candidates)",
         solveByVertices},
        {"certified", "interval-certified global extrema (the reference)", solveByCertification},
    };
    for (const ExtremumBackend& b : optimisationBackends())
      r.push_back({b.name, b.description,
                   [&b](const ExtremaProblem& p) { return solvePoseExtrema(b, p); }, &b});
    return r;
  }();
  return registry;
}

const Backend* findBackend(const std::string& name) {
  for (const auto& b : backendRegistry())
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace cdpr
