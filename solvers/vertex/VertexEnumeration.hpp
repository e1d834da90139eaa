// Vertex enumeration (model.md section 4a): every vertex of the uncertainty box visited in Gray
// code order, one parameter moved at a time by certified-step continuation from the nominal
// solution. The min and max over the vertices are candidates for the global extrema: an upper
// bound of each minimum and a lower bound of each maximum.
#pragma once

#include <functional>
#include <limits>
#include <vector>

#include "kinematics/Continuation.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/ExtremaResult.hpp"

namespace cdpr {

// One visited vertex: its signs, its point of the box and the pose error there.
struct VertexSample {
  std::vector<int> signs;
  Eigen::VectorXd point;
  Eigen::VectorXd poseError;
};

constexpr int kMaxVertexParameters = 24;

struct VertexEnumerationOptions {
  ContinuationOptions continuation;
  // Wall time [s]: the clock is read at every vertex; past it the result is not ok, says so, and
  // counts what was visited.
  double seconds = std::numeric_limits<double>::infinity();
  std::function<void(const VertexSample&)> onVertex;  // called at each vertex, if set
};

// Throws BranchLost when a move cannot be followed, ModelError for a box too large to enumerate.
// The time limit is no exception: a result that is not ok, with its message.
ExtremaResult enumerateVertices(const ExtremaProblem& problem,
                                const VertexEnumerationOptions& options = {},
                                ContinuationStats* stats = nullptr);

}  // namespace cdpr
