#include "solvers/BackendRegistry.hpp"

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

}  // namespace

const std::vector<Backend>& backendRegistry() {
  static const std::vector<Backend> registry{
      {"vertex", "every vertex of the box by certified-step continuation (candidates)",
       solveByVertices},
  };
  return registry;
}

const Backend* findBackend(const std::string& name) {
  for (const auto& b : backendRegistry())
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace cdpr
