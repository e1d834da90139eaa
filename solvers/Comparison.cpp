#include "solvers/Comparison.hpp"

#include "solvers/Recheck.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {

void classify(ComparisonRow& row, const CertifiedExtremum& reference, double alpha) {
  const ExtremumSolution& s = row.solution;
  if (s.status == SolveStatus::Failed || s.status == SolveStatus::IterationLimit ||
      s.status == SolveStatus::TimeLimit || !s.hasPoint) {
    row.status = "failed";
    return;
  }
  if (!s.feasible) {
    row.status = "infeasible";
    return;
  }
  if (!reference.certified) {
    row.status = "unjudged";
    return;
  }
  row.gap = row.maximize ? reference.search.upper - s.checkedValue
                         : s.checkedValue - reference.search.lower;
  row.status = row.gap <= alpha ? "global" : "local";
}

Comparison compareBackends(const ExtremaProblem& problem, const ComparisonRequest& request) {
  Comparison c;
  CertifyOptions certify = request.certify;
  certify.alpha = problem.alpha;
  c.certified = certifyExtrema(problem, certify);
  // The certifier's own candidates, or (for boxes it does not seed from) an enumeration here.
  ExtremaResult vertices = c.certified.vertices;
  if (vertices.extrema.empty()) {
    try {
      vertices = enumerateVertices(problem);
    } catch (const ModelError&) {
      vertices.extrema.clear();
    }
  }
  for (const std::string& name : request.backends) {
    const Backend* backend = findBackend(name);
    if (!backend || name == "certified") continue;
    for (const CertifiedExtremum& reference : c.certified.extrema) {
      if (reference.quantity.kind != QuantityKind::PoseError && !backend->extremum) continue;
      ComparisonRow row;
      row.backend = name;
      row.quantity = reference.quantity;
      row.maximize = reference.maximize;
      const int k = reference.quantity.index;
      const bool pose = reference.quantity.kind == QuantityKind::PoseError;
      const Eigen::VectorXd candidate =
          pose && !vertices.extrema.empty()
              ? (reference.maximize ? vertices.extrema[k].max : vertices.extrema[k].min).point
              : Eigen::VectorXd();
      ExtremumQuery query;
      query.problem = &problem;
      query.quantity = reference.quantity;
      query.maximize = reference.maximize;
      query.limits = request.run.limits;
      query.options = request.run.options;
      if (backend->extremum) {
        row.solution = solveFromStarts(*backend->extremum, query,
                                       startingPoints(problem, request.run.start, candidate));
      } else {  // vertex enumeration: its candidate, re-checked like any answer
        row.solution.status =
            vertices.extrema.empty() ? SolveStatus::Failed : SolveStatus::Converged;
        row.solution.hasPoint = !vertices.extrema.empty();
        row.solution.point = candidate;
        row.solution.seconds = vertices.seconds;
        row.solution.evaluations.branch = vertices.evaluations;
        if (row.solution.hasPoint) {
          const CoordinateExtrema& e = vertices.extrema[k];
          row.solution.value = reference.maximize ? e.max.value : e.min.value;
        } else {
          row.solution.message = "the vertex enumeration failed";
        }
        recheck(query, row.solution);
      }
      classify(row, reference, pose ? problem.alpha : certify.tensionAlpha);
      c.rows.push_back(std::move(row));
    }
  }
  return c;
}

}  // namespace cdpr
