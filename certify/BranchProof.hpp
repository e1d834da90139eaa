// A proof of the robot's branch over a box of parameters, whichever formulation made it: the tube
// in the unknowns u = (pose, forces) in the cables' frames (BranchTube), the pose-only cell with
// the forces eliminated (PoseCell), which proves stiff cables with length errors where the tube
// cannot, or the planar monotone cell (MonotoneCell), which needs no contraction and proves where
// the forces range over orders of magnitude. The cover, its links and the search see this
// interface only.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "certify/BranchAndBound.hpp"
#include "certify/BranchTube.hpp"
#include "certify/MonotoneCell.hpp"
#include "certify/PoseCell.hpp"

namespace cdpr {

class BranchProof : public CellProof {
 public:
  virtual const IntervalParameters& box() const = 0;
  // Encloses u (scaled unknowns) for every p in the sub-box Q of box().
  virtual IntervalVector enclosure(const SquareSystem& system,
                                   const IntervalParameters& Q) const = 0;
  // Encloses du/dp over Q (scaled unknowns per parameter unit, H_p's columns); nullopt if not.
  virtual std::optional<IntervalMatrix> sensitivity(const SquareSystem& system,
                                                    const IntervalParameters& Q) const = 0;
  // Whether every solution in the scaled box U at the point q of box() is this proof's.
  virtual bool uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                        const IntervalVector& U) const = 0;
  // A point estimate of u at p.
  virtual Eigen::VectorXd predict(const SquareSystem& system, const CableParameters& p) const = 0;
};

class TubeProof : public BranchProof {
 public:
  explicit TubeProof(BranchTube t) : tube(std::move(t)) {}
  const IntervalParameters& box() const override { return tube.box; }
  IntervalVector enclosure(const SquareSystem&, const IntervalParameters& Q) const override;
  std::optional<IntervalMatrix> sensitivity(const SquareSystem&,
                                            const IntervalParameters& Q) const override;
  bool uniqueAt(const SquareSystem&, const IntervalParameters& q,
                const IntervalVector& U) const override;
  Eigen::VectorXd predict(const SquareSystem&, const CableParameters& p) const override;
  BranchTube tube;
};

class PoseProof : public BranchProof {
 public:
  explicit PoseProof(PoseCell c) : cell(std::move(c)) {}
  const IntervalParameters& box() const override { return cell.box; }
  IntervalVector enclosure(const SquareSystem& system, const IntervalParameters& Q) const override;
  std::optional<IntervalMatrix> sensitivity(const SquareSystem& system,
                                            const IntervalParameters& Q) const override;
  bool uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                const IntervalVector& U) const override;
  Eigen::VectorXd predict(const SquareSystem& system, const CableParameters& p) const override;
  PoseCell cell;
};

class MonotoneProof : public BranchProof {
 public:
  explicit MonotoneProof(MonotoneCell c) : cell(std::move(c)) {}
  const IntervalParameters& box() const override { return cell.box; }
  IntervalVector enclosure(const SquareSystem& system, const IntervalParameters& Q) const override {
    return cell.enclosure(system, Q);
  }
  // Not enclosed: the cell bounds the branch, not its slope.
  std::optional<IntervalMatrix> sensitivity(const SquareSystem&,
                                            const IntervalParameters&) const override {
    return std::nullopt;
  }
  bool uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                const IntervalVector& U) const override {
    return cell.uniqueAt(system, q, U);
  }
  Eigen::VectorXd predict(const SquareSystem& system, const CableParameters& p) const override {
    return cell.predict(system, p);
  }
  MonotoneCell cell;
};

// The proof of a cell of the robot's cover.
inline const BranchProof& proofOf(const SearchCell& c) {
  return static_cast<const BranchProof&>(*c.proof);
}

// The branch over P around u (the scaled solution at mid P): the tube, the pose-only cell, or
// both, as the box's cables call for (the cell only where the box has length uncertainty on stiff
// cables, strain below 1 % at the centre; where both prove, the tube is the tighter); where they
// fail on such a box of a planar robot, the monotone cell, which holds where the forces range
// over orders of magnitude. nullptr when none proves, with the reason in *failure: the
// tube's, or the cell's where the cell is the proof that proves the wider boxes there. cellAlone:
// the box is a piece of one whose failure was tubeSpent, and tries the pose cell only.
std::shared_ptr<const BranchProof> proveBranch(
    const SquareSystem& system, const IntervalParameters& P, const Eigen::VectorXd& u,
    TubeFailure* failure = nullptr, const RemainderHint* hint = nullptr, bool cellAlone = false);

// Whether two proofs follow the same solution at the point q of both boxes: one's enclosure there
// lies where the other's solution is unique.
bool sameBranchAt(const SquareSystem& system, const BranchProof& a, const BranchProof& b,
                  const IntervalParameters& q);

// Whether `inner` (over a sub-box of outer's, or a point) follows outer's branch, at its centre.
bool followsBranch(const SquareSystem& system, const BranchProof& inner, const BranchProof& outer);

// A proof over Q (a sub-box of outer's box, possibly a point) on outer's branch: around the
// solution at mid Q that Newton finds from outer's prediction, kept only if it follows outer.
// Where outer is a monotone cell and no tube or pose cell proves Q, outer narrowed to Q when
// `narrowing` is set.
std::shared_ptr<const BranchProof> proveWithin(const SquareSystem& system, const BranchProof& outer,
                                               const IntervalParameters& Q, bool narrowing = true);

}  // namespace cdpr
