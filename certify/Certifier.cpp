#include "certify/Certifier.hpp"

#include <chrono>
#include <limits>

#include "parallel/ParallelFor.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {

namespace {

// One quantity on the robot's branch, each cell carrying its tube.
class BranchQuantity : public SearchModel {
 public:
  BranchQuantity(const ExtremaProblem& problem, const SquareSystem& system, Quantity q,
                 double alpha)
      : problem_(problem), system_(system), q_(std::move(q)), alpha_(alpha) {}

  std::optional<std::vector<Interval>> gradient(const SearchCell& cell) const override {
    const BranchTube& tube = tubeOf(cell);
    const ParameterBox P = parametersOf(problem_, cell.box);
    const auto Y = sensitivityEnclosure(tube, P);
    if (!Y) return std::nullopt;
    const std::vector<Interval> full = quantityGradient(system_, q_, tube.enclosure(P), P, *Y);
    std::vector<Interval> g;
    for (const auto& p : problem_.box.parameters())
      g.push_back(full[(p.kind == ParameterKind::L0 ? 0 : system_.cableCount()) + p.cable]);
    return g;
  }

  Interval bound(const SearchCell& cell, const std::vector<Interval>* g) const override {
    const BranchTube& tube = tubeOf(cell);
    const ParameterBox P = parametersOf(problem_, cell.box);
    const Interval direct = value(tube, P);
    if (!g) return direct;
    // Mean-value form about the centre: tight where the quantity is nearly affine.
    std::vector<Interval> centre;
    for (const Interval& x : cell.box) centre.emplace_back(x.mid());
    Interval mv = value(tube, parametersOf(problem_, centre));
    for (std::size_t j = 0; j < cell.box.size(); ++j) mv += (*g)[j] * (cell.box[j] - centre[j]);
    return intersect(direct, mv);
  }

  Interval valueAt(const SearchCell& point) const override {
    const BranchTube& tube = tubeOf(point);
    const ParameterBox P = parametersOf(problem_, point.box);
    Interval v = value(tube, P);
    if (v.width() <= 0.25 * alpha_) return v;
    // The cell's remainder is too wide here: a tube of the point itself, on the same branch.
    if (const auto thin = proveWithin(system_, tube, P)) v = intersect(v, value(*thin, P));
    return v;
  }

  std::shared_ptr<const CellProof> refine(const SearchCell& child,
                                          const SearchCell& parent) const override {
    const auto tube = proveWithin(system_, tubeOf(parent), parametersOf(problem_, child.box));
    if (!tube) return parent.proof;
    return std::make_shared<TubeProof>(std::move(*tube));
  }

 private:
  Interval value(const BranchTube& tube, const ParameterBox& P) const {
    return quantityValue(system_, q_, tube.enclosure(P), P, problem_.nominal.configuration.pose);
  }

  const ExtremaProblem& problem_;
  const SquareSystem& system_;
  Quantity q_;
  double alpha_;
};

std::vector<double> toVector(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

}  // namespace

Certification certifyExtrema(const ExtremaProblem& problem, const CertifyOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  Certification result;

  // Candidates: the vertex enumeration (fast, and usually where the extrema are), for boxes
  // whose 2^n vertices stay cheap; otherwise, and when it fails, the search finds its own points.
  constexpr int kSeedingParameters = 12;
  ExtremaResult& vertices = result.vertices;
  try {
    if (problem.box.size() <= kSeedingParameters) vertices = enumerateVertices(problem);
  } catch (const ModelError&) {
    vertices.extrema.clear();
  }

  result.cover = coverBranch(problem, system, options.cover);
  const std::vector<Interval> root = searchBoxOf(problem.box);

  std::vector<Quantity> quantities;
  if (options.pose) quantities = poseQuantities(problem.robot);
  if (options.tensions)
    for (const Quantity& q : tensionQuantities(problem.robot)) quantities.push_back(q);

  // Every quantity and sense is its own search, run on every core.
  struct Job {
    Quantity quantity;
    bool maximize;
  };
  std::vector<Job> jobs;
  for (const Quantity& q : quantities)
    for (bool maximize : {false, true}) jobs.push_back({q, maximize});
  result.extrema.resize(jobs.size());
  parallelFor(jobs.size(), [&](std::size_t j) {
    const Quantity& q = jobs[j].quantity;
    const bool maximize = jobs[j].maximize, pose = q.kind == QuantityKind::PoseError;
    SearchOptions search;
    search.alpha = pose ? options.alpha : options.tensionAlpha;
    search.maxBoxes = options.maxBoxes;
    search.seconds = options.seconds;
    const BranchQuantity model(problem, system, q, search.alpha);
    std::vector<std::vector<double>> seeds;
    if (pose && !vertices.extrema.empty()) {
      const CoordinateExtrema& e = vertices.extrema[q.index];
      seeds.push_back(toVector((maximize ? e.max : e.min).point));
    }
    CertifiedExtremum& x = result.extrema[j];
    x.quantity = q;
    x.maximize = maximize;
    x.search = searchExtremum(model, result.cover.cells, root, maximize, search, seeds);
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
