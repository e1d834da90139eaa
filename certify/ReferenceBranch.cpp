#include "certify/ReferenceBranch.hpp"

#include <limits>

#include "certify/BranchCover.hpp"
#include "interval/IntervalBox.hpp"

namespace cdpr {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

}  // namespace

ReferenceBranch::ReferenceBranch(const ExtremaProblem& problem, const SquareSystem& system,
                                 std::vector<SearchCell> cover)
    : problem_(problem), system_(system), cover_(std::move(cover)) {}

std::vector<Interval> ReferenceBranch::sliceOf(const std::vector<Interval>& box) const {
  return problem_.box.referencePoint(box);
}

std::shared_ptr<const BranchProof> ReferenceBranch::prove(const std::vector<Interval>& slice,
                                                          const BranchProof* outer) const {
  const IntervalParameters Q = parametersOf(problem_, slice);
  if (outer) return proveWithin(system_, *outer, Q);
  std::vector<double> centre;
  for (const Interval& x : slice) centre.push_back(x.mid());
  for (const SearchCell& c : cover_)
    if (holds(c.box, centre)) return proveWithin(system_, proofOf(c), Q);
  return nullptr;
}

std::vector<SearchCell> ReferenceBranch::withReferences() const {
  std::vector<SearchCell> cells;
  for (const SearchCell& c : cover_) {
    auto proof = std::make_shared<RegionCellProof>();
    proof->branch = c.proof;
    proof->reference = prove(sliceOf(c.box), nullptr);
    cells.push_back({c.box, proof, c.depth});
  }
  return cells;
}

std::shared_ptr<const BranchProof> ReferenceBranch::refine(
    const std::vector<Interval>& child, const std::vector<Interval>& parent,
    const std::shared_ptr<const BranchProof>& outer) const {
  const std::vector<Interval> slice = sliceOf(child);
  if (outer && sameBox(slice, sliceOf(parent))) return outer;
  if (auto proof = prove(slice, outer.get())) return proof;
  return outer;
}

IntervalVector ReferenceBranch::enclosure(const BranchProof* proof,
                                          const std::vector<Interval>& slice) const {
  if (proof) return proof->enclosure(system_, parametersOf(problem_, slice));
  IntervalVector U;
  for (const SearchCell& c : cover_) {
    const auto part = common(c.box, slice);
    if (!part) continue;
    const IntervalVector Uc = proofOf(c).enclosure(system_, parametersOf(problem_, *part));
    if (U.empty()) U = Uc;
    for (std::size_t k = 0; k < U.size(); ++k) U[k] = hull(U[k], Uc[k]);
  }
  // Only where the cover left part of the box unresolved: nothing is known there.
  if (U.empty()) U.assign(system_.size(), Interval(-kInfinity, kInfinity));
  return U;
}

std::optional<IntervalMatrix> ReferenceBranch::sensitivity(
    const BranchProof* proof, const std::vector<Interval>& slice) const {
  if (proof) return proof->sensitivity(system_, parametersOf(problem_, slice));
  std::optional<IntervalMatrix> Y;
  for (const SearchCell& c : cover_) {
    const auto part = common(c.box, slice);
    if (!part) continue;
    const auto Yc = proofOf(c).sensitivity(system_, parametersOf(problem_, *part));
    if (!Yc) return std::nullopt;
    if (!Y) Y = Yc;
    for (std::size_t k = 0; k < Y->a.size(); ++k) Y->a[k] = hull(Y->a[k], Yc->a[k]);
  }
  return Y;
}

}  // namespace cdpr
