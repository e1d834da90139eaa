#include "certify/BranchQuantity.hpp"

#include "certify/BranchCover.hpp"
#include "certify/QuantityEnclosure.hpp"

namespace cdpr {

BranchQuantity::BranchQuantity(const ExtremaProblem& problem, const SquareSystem& system,
                               Quantity q, double alpha, const ReferenceBranch* reference)
    : problem_(problem), system_(system), q_(std::move(q)), alpha_(alpha), reference_(reference) {}

bool BranchQuantity::fromReference() const {
  return reference_ && measuredFromReference(problem_, q_);
}

bool BranchQuantity::onSlice(const std::vector<Interval>& box) const {
  for (int j = 0; j < problem_.box.size(); ++j) {
    const BoxCoordinate& c = problem_.box[j];
    if (!c.region && !(box[j].lo == c.nominal && box[j].hi == c.nominal)) return false;
  }
  return true;
}

const BranchProof& BranchQuantity::branchOf(const SearchCell& cell) const {
  if (!reference_) return proofOf(cell);
  return static_cast<const BranchProof&>(*static_cast<const RegionCellProof&>(*cell.proof).branch);
}

const BranchProof* BranchQuantity::referenceOf(const SearchCell& cell) const {
  return static_cast<const RegionCellProof&>(*cell.proof).reference.get();
}

std::optional<std::vector<Interval>> BranchQuantity::gradient(const SearchCell& cell) const {
  const BranchProof& proof = branchOf(cell);
  const IntervalParameters P = parametersOf(problem_, cell.box);
  const auto Y = proof.sensitivity(system_, P);
  if (!Y) return std::nullopt;
  const std::vector<Interval> full =
      quantityGradient(system_, q_, proof.enclosure(system_, P), P, *Y);
  std::vector<Interval> g = problem_.box.toCoordinates(full, familySlopeOver(problem_, cell.box));
  if (fromReference()) {
    // The reference moves with the region's sides alone; on the slice it is the branch itself.
    if (onSlice(cell.box)) {
      for (int j = 0; j < problem_.box.size(); ++j)
        if (problem_.box[j].region) g[j] = Interval(0.0);
      return g;
    }
    const auto R = reference_->sensitivity(referenceOf(cell), reference_->sliceOf(cell.box));
    if (!R) return std::nullopt;
    const double scale = system_.columnScale(q_.index);
    for (int j = 0; j < problem_.box.size(); ++j)
      if (problem_.box[j].region) g[j] -= (*R)(q_.index, problem_.box.column(j)) * scale;
  }
  return g;
}

Interval BranchQuantity::value(const SearchCell& cell, const std::vector<Interval>& box) const {
  if (fromReference() && onSlice(box)) return Interval(0.0);
  const IntervalParameters P = parametersOf(problem_, box);
  const IntervalVector U = branchOf(cell).enclosure(system_, P);
  if (!fromReference())
    return quantityValue(system_, q_, U, P, problem_.nominal.configuration.pose);
  const IntervalVector R = reference_->enclosure(referenceOf(cell), reference_->sliceOf(box));
  return (U[q_.index] - R[q_.index]) * system_.columnScale(q_.index);
}

Interval BranchQuantity::bound(const SearchCell& cell, const std::vector<Interval>* g) const {
  const Interval direct = value(cell, cell.box);
  if (!g) return direct;
  // Mean-value form about the centre: tight where the quantity is nearly affine.
  std::vector<Interval> centre;
  for (const Interval& x : cell.box) centre.emplace_back(x.mid());
  Interval mv = value(cell, centre);
  for (std::size_t j = 0; j < cell.box.size(); ++j) mv += (*g)[j] * (cell.box[j] - centre[j]);
  return intersect(direct, mv);
}

Interval BranchQuantity::valueAt(const SearchCell& point) const {
  Interval v = value(point, point.box);
  if (v.width() <= 0.25 * alpha_) return v;
  // The cell's remainder is too wide here: a proof of the point itself, on the same branch.
  if (auto proof = proveOver(point, point.box, false)) {
    const SearchCell thin{point.box, proof, point.depth};
    v = intersect(v, value(thin, thin.box));
  }
  return v;
}

std::shared_ptr<const CellProof> BranchQuantity::refine(const SearchCell& child,
                                                        const SearchCell& parent,
                                                        bool holdsBest) const {
  // A narrowed monotone cell bounds the branch without its slope: on the piece that holds the
  // best point it would be proven only to be cut again (half of Table III's pieces).
  if (auto proof = proveOver(parent, child.box, true, !holdsBest)) return proof;
  return parent.proof;
}

std::shared_ptr<const CellProof> BranchQuantity::proveOver(const SearchCell& outer,
                                                           const std::vector<Interval>& box,
                                                           bool keepSameSlice,
                                                           bool narrowing) const {
  std::shared_ptr<const CellProof> branch =
      proveWithin(system_, branchOf(outer), parametersOf(problem_, box), narrowing);
  if (!reference_) return branch;
  const auto& given = static_cast<const RegionCellProof&>(*outer.proof);
  std::shared_ptr<const BranchProof> reference =
      keepSameSlice ? reference_->refine(box, outer.box, given.reference)
                    : reference_->prove(reference_->sliceOf(box), given.reference.get());
  if (!branch && !reference) return nullptr;
  auto proof = std::make_shared<RegionCellProof>();
  proof->branch = branch ? branch : given.branch;
  proof->reference = reference ? reference : given.reference;
  return proof;
}

}  // namespace cdpr
