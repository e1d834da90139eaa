// One quantity on the robot's branch as the branch and bound sees it (SearchModel): each cell
// carries the proof of its branch (a tube or a pose-only cell), and in a region problem the proof
// of its reference too (ReferenceBranch), the pose error there being X(r, p) - X(r, p_nominal).
#pragma once

#include "certify/ReferenceBranch.hpp"
#include "problem/Quantity.hpp"

namespace cdpr {

class BranchQuantity : public SearchModel {
 public:
  // reference: the region problem's reference branch, null without a region.
  BranchQuantity(const ExtremaProblem& problem, const SquareSystem& system, Quantity q,
                 double alpha, const ReferenceBranch* reference);

  std::optional<std::vector<Interval>> gradient(const SearchCell& cell) const override;
  Interval bound(const SearchCell& cell, const std::vector<Interval>* g) const override;
  Interval valueAt(const SearchCell& point) const override;
  std::shared_ptr<const CellProof> refine(const SearchCell& child, const SearchCell& parent,
                                          bool holdsBest) const override;

 private:
  // Whether the quantity is measured from the cell's reference (a pose error over a region).
  bool fromReference() const;
  // Whether every uncertain side of the box is its nominal point: there the branch is its own
  // reference, and the error exactly zero.
  bool onSlice(const std::vector<Interval>& box) const;
  const BranchProof& branchOf(const SearchCell& cell) const;
  const BranchProof* referenceOf(const SearchCell& cell) const;
  // Proofs over `box` (a part of outer's) on outer's branches, null when none is new. The
  // reference's is outer's own while the slice is the same and keepSameSlice is set; a narrowed
  // monotone cell only with `narrowing`.
  std::shared_ptr<const CellProof> proveOver(const SearchCell& outer,
                                             const std::vector<Interval>& box, bool keepSameSlice,
                                             bool narrowing = true) const;
  // Encloses the quantity over `box`, a part of the cell's.
  Interval value(const SearchCell& cell, const std::vector<Interval>& box) const;

  const ExtremaProblem& problem_;
  const SquareSystem& system_;
  Quantity q_;
  double alpha_;
  const ReferenceBranch* reference_;
};

}  // namespace cdpr
