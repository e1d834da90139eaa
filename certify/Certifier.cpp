#include "certify/Certifier.hpp"

#include <chrono>
#include <limits>

#include "kinematics/Continuation.hpp"
#include "parallel/ParallelFor.hpp"

namespace cdpr {

namespace {

// One quantity on the robot's branch, each cell carrying its tube.
class BranchQuantity : public SearchModel {
 public:
  BranchQuantity(const ExtremaProblem& problem, const SquareSystem& system, Quantity q,
                 double alpha)
      : problem_(problem), system_(system), q_(std::move(q)), alpha_(alpha) {}

  std::optional<std::vector<Interval>> gradient(const SearchCell& cell) const override {
    const BranchProof& proof = proofOf(cell);
    const IntervalParameters P = parametersOf(problem_, cell.box);
    const auto Y = proof.sensitivity(system_, P);
    if (!Y) return std::nullopt;
    const std::vector<Interval> full =
        quantityGradient(system_, q_, proof.enclosure(system_, P), P, *Y);
    std::vector<Interval> g;
    for (int j = 0; j < problem_.box.size(); ++j) g.push_back(full[problem_.box.column(j)]);
    return g;
  }

  Interval bound(const SearchCell& cell, const std::vector<Interval>* g) const override {
    const BranchProof& proof = proofOf(cell);
    const IntervalParameters P = parametersOf(problem_, cell.box);
    const Interval direct = value(proof, P);
    if (!g) return direct;
    // Mean-value form about the centre: tight where the quantity is nearly affine.
    std::vector<Interval> centre;
    for (const Interval& x : cell.box) centre.emplace_back(x.mid());
    Interval mv = value(proof, parametersOf(problem_, centre));
    for (std::size_t j = 0; j < cell.box.size(); ++j) mv += (*g)[j] * (cell.box[j] - centre[j]);
    return intersect(direct, mv);
  }

  Interval valueAt(const SearchCell& point) const override {
    const BranchProof& proof = proofOf(point);
    const IntervalParameters P = parametersOf(problem_, point.box);
    Interval v = value(proof, P);
    if (v.width() <= 0.25 * alpha_) return v;
    // The cell's remainder is too wide here: a proof of the point itself, on the same branch.
    if (const auto thin = proveWithin(system_, proof, P)) v = intersect(v, value(*thin, P));
    return v;
  }

  std::shared_ptr<const CellProof> refine(const SearchCell& child,
                                          const SearchCell& parent) const override {
    auto proof = proveWithin(system_, proofOf(parent), parametersOf(problem_, child.box));
    if (!proof) return parent.proof;
    return proof;
  }

 private:
  Interval value(const BranchProof& proof, const IntervalParameters& P) const {
    return quantityValue(system_, q_, proof.enclosure(system_, P), P,
                         problem_.nominal.configuration.pose);
  }

  const ExtremaProblem& problem_;
  const SquareSystem& system_;
  Quantity q_;
  double alpha_;
};

double valueAtBest(const ExtremaProblem& problem, const SquareSystem& system, const Quantity& q,
                   const SearchResult& s) {
  if (!s.found) return 0;
  const Eigen::VectorXd point =
      Eigen::Map<const Eigen::VectorXd>(s.best.data(), static_cast<int>(s.best.size()));
  const CableParameters p = problem.box.at(problem.nominal.parameters, point);
  try {
    const Eigen::VectorXd u = continueBranch(system, system.toScaled(problem.nominal.configuration),
                                             problem.nominal.parameters, p);
    const double v = quantityAt(system, q, u, p, problem.nominal.configuration.pose);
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

  // Every target is its own search, run on every core.
  result.extrema.resize(targets.size());
  parallelFor(targets.size(), [&](std::size_t j) {
    const Quantity& q = targets[j].quantity;
    const bool maximize = targets[j].maximize, pose = q.kind == QuantityKind::PoseError;
    SearchOptions search;
    search.alpha = pose ? options.alpha : options.tensionAlpha;
    search.maxBoxes = options.maxBoxes;
    search.seconds = options.seconds;
    const BranchQuantity model(problem, system, q, search.alpha);
    std::vector<std::vector<double>> seed;
    if (j < seeds.size() && seeds[j].size() > 0) seed.push_back(toVector(seeds[j]));
    CertifiedExtremum& x = result.extrema[j];
    x.quantity = q;
    x.maximize = maximize;
    x.search = searchExtremum(model, result.cover.cells, bisector, maximize, search, seed);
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
