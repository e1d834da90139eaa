// The branch at the reference of the cells of a region problem (problem/Reference.hpp): over a
// cell's slice, its region sides with every uncertain parameter at its nominal value, the pose the
// cell's errors are measured from. Proven on the slice itself, around the branch of the cover's
// cell that holds the slice's centre; where that proof fails, the hull of the cover's
// enclosures over the slice still holds (looser, never wrong).
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include "certify/BranchProof.hpp"
#include "problem/ExtremaProblem.hpp"

namespace cdpr {

// The proof of a cell of a region problem: the cell's own branch and its reference's.
struct RegionCellProof : CellProof {
  std::shared_ptr<const CellProof> branch;       // a BranchProof over the cell
  std::shared_ptr<const BranchProof> reference;  // over the cell's slice; null: the cover's hull
};

class ReferenceBranch {
 public:
  // cover: the proven, connected cells of the robot's branch over the whole box.
  ReferenceBranch(const ExtremaProblem& problem, const SquareSystem& system,
                  std::vector<SearchCell> cover);

  // A box's slice (search coordinates): its region sides, the other sides at their nominal.
  std::vector<Interval> sliceOf(const std::vector<Interval>& box) const;
  // A proof over the slice: within `outer` (a proof over a larger slice) when given, else around
  // the cover's cell that holds the slice's centre; null when none holds.
  std::shared_ptr<const BranchProof> prove(const std::vector<Interval>& slice,
                                           const BranchProof* outer) const;
  // The cells of the cover with each one's reference proven over its slice.
  std::vector<SearchCell> withReferences() const;
  // The reference proof for a sub-cell: the parent's while the slice is the same, else a tighter
  // one if it can, else the parent's (which still holds).
  std::shared_ptr<const BranchProof> refine(const std::vector<Interval>& child,
                                            const std::vector<Interval>& parent,
                                            const std::shared_ptr<const BranchProof>& outer) const;

  // Encloses the scaled unknowns over the slice (from the proof, or the cover's hull when null).
  IntervalVector enclosure(const BranchProof* proof, const std::vector<Interval>& slice) const;
  // Encloses du/dp over the slice likewise; nullopt when it cannot.
  std::optional<IntervalMatrix> sensitivity(const BranchProof* proof,
                                            const std::vector<Interval>& slice) const;

 private:
  const ExtremaProblem& problem_;
  const SquareSystem& system_;
  std::vector<SearchCell> cover_;
};

}  // namespace cdpr
