#include "solvers/vertex/VertexEnumeration.hpp"

#include <map>

#include "model/SquareSystem.hpp"
#include "problem/Reference.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

ExtremaResult enumerateVertices(const ExtremaProblem& problem,
                                const VertexEnumerationOptions& options, ContinuationStats* stats) {
  const StopClock clock(options.seconds);
  const ParameterBox& box = problem.box;
  const int np = box.size();
  if (np > kMaxVertexParameters)
    throw ModelError("the box has " + std::to_string(np) + " parameters; vertex enumeration " +
                     "stops at " + std::to_string(kMaxVertexParameters));
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  const CableParameters& nominal = problem.nominal.parameters;
  // The pose each vertex's error is measured from: one reference per vertex of the region.
  std::map<std::vector<int>, Eigen::VectorXd> references;
  auto referencePose = [&](const std::vector<int>& signs, const Eigen::VectorXd& point) {
    std::vector<int> key;
    for (int j = 0; j < np; ++j)
      if (box[j].region) key.push_back(signs[j]);
    auto found = references.find(key);
    if (found == references.end())
      found = references.emplace(key, referenceAt(problem, system, point).pose).first;
    return found->second;
  };

  Eigen::VectorXd u = system.toScaled(problem.nominal.configuration);
  Eigen::VectorXd point = box.nominalPoint();
  CableParameters params = nominal;
  std::vector<int> signs(np);
  ExtremaResult result;
  result.backend = "vertex";

  // Moves along the Gray code are alike: each starts with the step length the previous ended on.
  ContinuationOptions continuation = options.continuation;
  ContinuationStats moveStats;
  auto moveTo = [&](const Eigen::VectorXd& target) {
    const CableParameters next = box.at(nominal, target);
    u = continueBranch(system, u, params, next, continuation, &moveStats);
    continuation.initialStep = std::min(1.0, moveStats.lastStep);
    params = next;
    point = target;
  };
  auto record = [&] {
    VertexSample sample{signs, point, system.fromScaled(u).pose - referencePose(signs, point)};
    ++result.evaluations;
    if (result.extrema.empty()) {
      result.extrema.resize(sample.poseError.size());
      for (int k = 0; k < sample.poseError.size(); ++k)
        result.extrema[k].min = result.extrema[k].max = {sample.poseError[k], point, signs, {}};
    }
    for (int k = 0; k < sample.poseError.size(); ++k) {
      auto& e = result.extrema[k];
      if (sample.poseError[k] < e.min.value) e.min = {sample.poseError[k], point, signs, {}};
      if (sample.poseError[k] > e.max.value) e.max = {sample.poseError[k], point, signs, {}};
    }
    if (options.onVertex) options.onVertex(sample);
  };

  // From the nominal point to the nearest vertex, one parameter at a time.
  for (int j = 0; j < np; ++j) {
    const auto& q = box[j];
    if (point[j] == q.upper) {
      signs[j] = 1;
    } else if (point[j] == q.lower) {
      signs[j] = -1;
    } else {
      signs[j] = point[j] - q.lower <= q.upper - point[j] ? -1 : 1;
      Eigen::VectorXd target = point;
      target[j] = signs[j] > 0 ? q.upper : q.lower;
      moveTo(target);
    }
  }
  record();
  // Gray code: between codes k-1 and k, the bit that flips is the lowest set bit of k.
  const unsigned long count = 1ul << np;
  for (unsigned long k = 1; k < count; ++k) {
    if (clock.expired()) {
      result.message =
          std::to_string(k) + " of " + std::to_string(count) + " vertices visited " +
          (stopRequested() ? std::string("before the interruption")
                           : "in the limit of " + messageNumber(options.seconds) + " s");
      result.limitReached = true;
      result.seconds = clock.elapsed();
      if (stats) stats->add(moveStats);
      return result;
    }
    const int j = __builtin_ctzl(k);
    signs[j] = -signs[j];
    Eigen::VectorXd target = point;
    target[j] = signs[j] > 0 ? box[j].upper : box[j].lower;
    moveTo(target);
    record();
  }
  if (stats) stats->add(moveStats);
  result.ok = true;
  result.seconds = clock.elapsed();
  return result;
}

}  // namespace cdpr
