#include "solvers/vertex/VertexSolver.hpp"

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
    ExtremaAnswer answer;
    ExtremaResult vertices;
    std::string failure;
    try {
      vertices = enumerateVertices(*query.problem);
    } catch (const ModelError& e) {
      failure = e.what();
    }
    answer.seconds = vertices.seconds;
    answer.evaluations = vertices.evaluations;
    for (const Target& t : query.targets) {
      ExtremumSolution s;
      s.seconds = vertices.seconds;
      s.evaluations.branch = vertices.evaluations;
      if (!failure.empty()) {
        s.message = failure;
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
