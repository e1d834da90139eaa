#include "solvers/vertex/VertexSolver.hpp"

#include <chrono>

#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {

namespace {

class VertexSolver : public Solver {
 public:
  VertexSolver()
      : Solver("vertex", "every vertex of the box by certified-step continuation (candidates)", [] {
          Capabilities c;
          c.derivatives = true;
          c.poseOnly = true;
          c.exactValues = true;
          return c;
        }()) {}

  ExtremaAnswer solve(const ExtremaQuery& query) const override {
    const auto started = std::chrono::steady_clock::now();
    ExtremaAnswer answer;
    ExtremaResult vertices;
    VertexEnumerationOptions options;
    options.seconds = query.run.limits.seconds;
    try {
      vertices = enumerateVertices(*query.problem, options);
    } catch (const ModelError& e) {
      vertices.message = e.what();
    }
    answer.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    answer.evaluations = vertices.evaluations;
    for (const Target& t : query.targets) {
      ExtremumSolution s;
      s.seconds = answer.seconds;
      s.evaluations.branch = vertices.evaluations;
      if (!vertices.ok) {
        s.message = vertices.message;
        if (vertices.limitReached) s.status = SolveStatus::TimeLimit;
      } else if (t.quantity.kind != QuantityKind::PoseError) {
        s.message = "the vertex enumeration answers pose errors only";
      } else {
        const CoordinateExtrema& e = vertices.extrema[t.quantity.index];
        const ExtremumPoint& p = t.maximize ? e.max : e.min;
        s.status = SolveStatus::Converged;
        s.hasPoint = true;
        s.point = p.point;
        s.value = p.value;
      }
      answer.solutions.push_back(std::move(s));
    }
    return answer;
  }
};

}  // namespace

std::unique_ptr<Solver> makeVertexSolver() { return std::make_unique<VertexSolver>(); }

}  // namespace cdpr
