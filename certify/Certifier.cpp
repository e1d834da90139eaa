#include "certify/Certifier.hpp"

#include <algorithm>
#include <chrono>
#include <limits>

#include "certify/BranchQuantity.hpp"
#include "kinematics/Continuation.hpp"
#include "parallel/ParallelFor.hpp"
#include "problem/Reference.hpp"

namespace cdpr {

namespace {

double valueAtBest(const ExtremaProblem& problem, const SquareSystem& system, const Quantity& q,
                   const SearchResult& s) {
  if (!s.found) return 0;
  const Eigen::VectorXd point =
      Eigen::Map<const Eigen::VectorXd>(s.best.data(), static_cast<int>(s.best.size()));
  const CableParameters p = problem.box.at(problem.nominal.parameters, point);
  try {
    const Eigen::VectorXd u = continueBranch(system, system.toScaled(problem.nominal.configuration),
                                             problem.nominal.parameters, p);
    const Eigen::VectorXd from = measuredFromReference(problem, q)
                                     ? referenceAt(problem, system, point).pose
                                     : problem.nominal.configuration.pose;
    const double v = quantityAt(system, q, u, p, from);
    if (s.bestValue.contains(v)) return v;
  } catch (const ModelError&) {
    // The floating-point path did not get there: the enclosure still holds.
  }
  return s.bestValue.mid();
}

std::vector<double> toVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

Certification certifyExtrema(const ExtremaProblem& problem, const std::vector<Target>& targets,
                             const CertifyOptions& options,
                             const std::vector<Eigen::VectorXd>& seeds) {
  const auto started = std::chrono::steady_clock::now();
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  Certification result;
  result.alpha = options.alpha;
  result.tensionAlpha = options.tensionAlpha;
  result.cover = coverBranch(problem, system, options.cover);
  const Bisector bisector = Bisector::linear(problem.box.sides<Interval>());
  // A region problem's cells carry their reference's proof too, made once for every search.
  std::optional<ReferenceBranch> reference;
  std::vector<SearchCell> cells = result.cover.cells;
  if (problem.box.hasLengthRegion()) {
    reference.emplace(problem, system, result.cover.cells);
    cells = reference->withReferences();
  }

  // Every target is its own search, run on every core.
  result.extrema.resize(targets.size());
  parallelFor(targets.size(), [&](std::size_t j) {
    const Quantity& q = targets[j].quantity;
    const bool maximize = targets[j].maximize, pose = q.kind == QuantityKind::PoseError;
    SearchOptions search;
    search.alpha = pose ? options.alpha : options.tensionAlpha;
    search.maxBoxes = options.maxBoxes;
    search.seconds = options.seconds;
    // Where the branch is not enclosed everywhere, one side of the bound stays open whatever the
    // search does: it only looks for its best point (the seed's and one in every proven cell),
    // instead of spending its budget on a bound that is then dropped.
    if (!result.cover.unresolved.empty())
      search.maxBoxes =
          std::min(search.maxBoxes, static_cast<long>(std::max<std::size_t>(cells.size(), 1)));
    const BranchQuantity model(problem, system, q, search.alpha, reference ? &*reference : nullptr);
    std::vector<std::vector<double>> seed;
    if (j < seeds.size() && seeds[j].size() > 0) seed.push_back(toVector(seeds[j]));
    CertifiedExtremum& x = result.extrema[j];
    x.quantity = q;
    x.maximize = maximize;
    x.search = searchExtremum(model, cells, bisector, maximize, search, seed);
    x.value = valueAtBest(problem, system, q, x.search);
    x.certified = x.search.certified && result.cover.unresolved.empty();
    if (!result.cover.unresolved.empty()) {
      // Nothing is known where the branch is not enclosed: that side of the bound is open.
      (maximize ? x.search.upper : x.search.lower) = maximize
                                                         ? std::numeric_limits<double>::infinity()
                                                         : -std::numeric_limits<double>::infinity();
      x.reason = result.cover.reason + " (" + std::to_string(result.cover.unresolved.size()) +
                 " unresolved box" + (result.cover.unresolved.size() > 1 ? "es" : "") + ")";
    } else if (!x.search.certified) {
      x.reason = x.search.reason;
    }
  });
  result.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return result;
}

}  // namespace cdpr
