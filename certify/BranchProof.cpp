#include "certify/BranchProof.hpp"

#include <cmath>

#include "kinematics/DirectKinematics.hpp"

namespace cdpr {

IntervalVector TubeProof::enclosure(const SquareSystem&, const IntervalParameters& Q) const {
  return tube.enclosure(Q);
}

std::optional<IntervalMatrix> TubeProof::sensitivity(const SquareSystem&,
                                                     const IntervalParameters& Q) const {
  return sensitivityEnclosure(tube, Q);
}

bool TubeProof::uniqueAt(const SquareSystem&, const IntervalParameters& q,
                         const IntervalVector& U) const {
  return boxWhereUnique(tube, q, U);
}

Eigen::VectorXd TubeProof::predict(const SquareSystem&, const CableParameters& p) const {
  return tube.predict(p);
}

IntervalVector PoseProof::enclosure(const SquareSystem& system, const IntervalParameters& Q) const {
  return cell.enclosure(system, Q);
}

std::optional<IntervalMatrix> PoseProof::sensitivity(const SquareSystem& system,
                                                     const IntervalParameters& Q) const {
  return poseSensitivity(system, cell, Q);
}

bool PoseProof::uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                         const IntervalVector& U) const {
  return cell.uniqueAt(system, q, U);
}

Eigen::VectorXd PoseProof::predict(const SquareSystem& system, const CableParameters& p) const {
  return cell.predict(system, p);
}

namespace {

// Strain below which a cable counts as stiff: its axial stiffness then dwarfs its transverse one,
// the regime where the pose-only cell proves boxes the tube cannot.
constexpr double kStiffStrain = 0.01;

// Where the pose-only cell is worth its time on P, and whether before the tube: measured, it
// proves wider boxes than the tube only with length uncertainty on stiff cables (for soft cables
// or moduli alone the tube proves the wider boxes, and the cell's attempt is time lost). With
// lengths alone it proves boxes about twice as wide as the tube's, and a tube that fails costs
// more than a cell (CoGiRo, every L0 +-2 mm, the central 30 to 50 %: a failing tube 14 to 23 ms,
// a cell 9 ms), so it goes alone there; with moduli too the tube's boxes are the wider ones.
enum class PoseCellOrder { Never, AfterTube, Alone };

PoseCellOrder poseCellOrder(const SquareSystem& system, const IntervalParameters& P,
                            const Eigen::VectorXd& u) {
  // The pose cell's coordinates are the cables' (lengths and compliances) alone.
  if (offsetCount(P) > 0) return PoseCellOrder::Never;
  bool lengths = false, moduli = false;
  for (const Interval& L0 : P.L0) lengths = lengths || !L0.isPoint();
  for (const Interval& E : P.E) moduli = moduli || !E.isPoint();
  if (!lengths) return PoseCellOrder::Never;
  const Configuration c = system.fromScaled(u);
  const Robot& robot = system.robot();
  for (int i = 0; i < system.cableCount(); ++i) {
    const double tension = std::hypot(c.forces(i, 0), c.forces(i, 1));
    if (!(tension < kStiffStrain * P.E[i].mid() * robot.cables[i].area()))
      return PoseCellOrder::Never;
  }
  return moduli ? PoseCellOrder::AfterTube : PoseCellOrder::Alone;
}

}  // namespace

std::shared_ptr<const BranchProof> proveBranch(const SquareSystem& system,
                                               const IntervalParameters& P,
                                               const Eigen::VectorXd& u, TubeFailure* failure,
                                               const RemainderHint* hint) {
  const PoseCellOrder order = poseCellOrder(system, P, u);
  if (order == PoseCellOrder::Alone) {
    auto cell = provePoseCell(system, P, u, failure);
    return cell ? std::make_shared<PoseProof>(std::move(*cell)) : nullptr;
  }
  if (auto tube = proveTube(system, P, u, failure, hint))
    return std::make_shared<TubeProof>(std::move(*tube));
  if (order == PoseCellOrder::AfterTube)
    if (auto cell = provePoseCell(system, P, u))
      return std::make_shared<PoseProof>(std::move(*cell));
  // The tube's predicted cuts are a tube's: a pose cell may prove a piece the tube would not.
  if (failure && order == PoseCellOrder::AfterTube) failure->halvings.clear();
  return nullptr;
}

bool sameBranchAt(const SquareSystem& system, const BranchProof& a, const BranchProof& b,
                  const IntervalParameters& q) {
  const auto* ta = dynamic_cast<const TubeProof*>(&a);
  const auto* tb = dynamic_cast<const TubeProof*>(&b);
  // Two tubes compare their slices in each other's frames, without a box in u in between.
  if (ta && tb) return slicesNest(ta->tube, tb->tube, q);
  return b.uniqueAt(system, q, a.enclosure(system, q)) ||
         a.uniqueAt(system, q, b.enclosure(system, q));
}

bool followsBranch(const SquareSystem& system, const BranchProof& inner, const BranchProof& outer) {
  return sameBranchAt(system, inner, outer, pointParameters(midpoint(inner.box())));
}

std::shared_ptr<const BranchProof> proveWithin(const SquareSystem& system, const BranchProof& outer,
                                               const IntervalParameters& Q) {
  const CableParameters at = midpoint(Q);
  Eigen::VectorXd u = outer.predict(system, at);
  if (!solveDirectKinematics(system, at, u).converged) return nullptr;
  auto proof = proveBranch(system, Q, u);
  if (!proof || !followsBranch(system, *proof, outer)) return nullptr;
  return proof;
}

}  // namespace cdpr
