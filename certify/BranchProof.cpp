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
// lengths alone on taut cables, whose flexibility along the chord is mostly elastic (the sag's
// share w^2 L^3 / (12 T^3) below L / EA: 0.001 of it on CoGiRo, 0 on aramid at 100 kg), it
// proves boxes about twice as wide as the tube's, and a tube that fails costs more than a cell
// (CoGiRo, every L0 +-2 mm, the central 30 to 50 %: a failing tube 14 to 23 ms, a cell 9 ms), so
// it goes alone there. Where the sag dominates (aramid at 1 kg: 86 to 330 times the elastic
// part) only the tube proves; the cell comes after it, the tube's failure choosing the cuts
// (AfterTube). With moduli too, on taut cables, the tube goes first, for it proves a box whose
// lengths are narrow (a region's); where it fails, the cell is what proves the pieces, cut where
// it failed, the pieces' tubes skipped (TubeThenCell). CoGiRo, 8 cables, E in [(1 - e) E, E] and
// every L0 +-l, cells / tries and seconds (`certify`), with the tube's cuts and tubes on the
// pieces, then as now: e 10 %, l 0.5 mm, 32 / 63 in 0.51 s, 24 / 47 in 0.26 s; e 20 %, l 0.25 mm,
// 249 / 497 in 3.5 s, 728 / 1455 in 2.7 s; e 20 %, l 0.1 mm, 64 / 127 in 1.4 s (14 of them tubes),
// 94 / 187 in 0.53 s. With e 5 %, l 1 mm no tube proved a piece even before the cell's curvature
// and stiffness were preconditioned term by term (593 cells), each failed tube costing the time of
// four cells.
enum class PoseCellOrder { Never, AfterTube, TubeThenCell, Alone };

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
  bool elastic = true;  // every cable's flexibility along its chord mostly elastic
  for (int i = 0; i < system.cableCount(); ++i) {
    const double tension = std::hypot(c.forces(i, 0), c.forces(i, 1));
    const double EA = P.E[i].mid() * robot.cables[i].area(), L = P.L0[i].mid();
    if (!(tension < kStiffStrain * EA)) return PoseCellOrder::Never;
    const double w = robot.weightPerLength(i);
    elastic = elastic && w * w * L * L * L / (12 * tension * tension * tension) < L / EA;
  }
  if (!elastic) return PoseCellOrder::AfterTube;
  return moduli ? PoseCellOrder::TubeThenCell : PoseCellOrder::Alone;
}

std::shared_ptr<const BranchProof> proveInOrder(const SquareSystem& system,
                                                const IntervalParameters& P,
                                                const Eigen::VectorXd& u, TubeFailure* failure,
                                                const RemainderHint* hint, PoseCellOrder order) {
  if (order == PoseCellOrder::Alone) {
    auto cell = provePoseCell(system, P, u, failure);
    return cell ? std::make_shared<PoseProof>(std::move(*cell)) : nullptr;
  }
  if (auto tube = proveTube(system, P, u, failure, hint))
    return std::make_shared<TubeProof>(std::move(*tube));
  if (order == PoseCellOrder::Never) return nullptr;
  TubeFailure cellFailure;
  if (auto cell = provePoseCell(system, P, u, &cellFailure))
    return std::make_shared<PoseProof>(std::move(*cell));
  if (!failure) return nullptr;
  if (order == PoseCellOrder::AfterTube) {
    // The tube's predicted cuts are a tube's: a pose cell may prove a piece the tube would not.
    failure->halvings.clear();
    return nullptr;
  }
  // The pieces are the cell's to prove: they are cut where the cell failed. A cable the tube's
  // tangent took slack is kept.
  if (cellFailure.cable < 0) {
    cellFailure.cable = failure->cable;
    cellFailure.lowestCorner = failure->lowestCorner;
  }
  *failure = std::move(cellFailure);
  return nullptr;
}

}  // namespace

std::shared_ptr<const BranchProof> proveBranch(const SquareSystem& system,
                                               const IntervalParameters& P,
                                               const Eigen::VectorXd& u, TubeFailure* failure,
                                               const RemainderHint* hint, bool cellAlone) {
  const PoseCellOrder order = poseCellOrder(system, P, u);
  const bool spent = order == PoseCellOrder::TubeThenCell;
  auto proof =
      proveInOrder(system, P, u, failure, hint, spent && cellAlone ? PoseCellOrder::Alone : order);
  if (proof) return proof;
  // Where those fail on taut stiff cables, the monotone cell. It bounds the branch without its
  // slope, so a search on it bisects where the others' sensitivities fix parameters: where the
  // sag dominates, the tubes that prove the pieces are worth the longer cover (aramid at 1 kg,
  // every L0 +-0.1 mm, off the centre: 171 tubes and 0.41 s in all, against one monotone cell
  // and 7.3 s of searches).
  if ((order == PoseCellOrder::Alone || order == PoseCellOrder::TubeThenCell) &&
      monotoneCellApplies(system, P))
    if (auto cell = proveMonotoneCell(system, P, u))
      return std::make_shared<MonotoneProof>(std::move(*cell));
  // Its tube failed, or was skipped on a piece: the pieces are the cell's.
  if (failure && spent) failure->tubeSpent = true;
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
                                               const IntervalParameters& Q, bool narrowing) {
  const CableParameters at = midpoint(Q);
  Eigen::VectorXd u = outer.predict(system, at);
  if (!solveDirectKinematics(system, at, u).converged) return nullptr;
  // A piece of a tube is proven by a tube first: the search's bounds on a region are the
  // differences of a cell's enclosures and its reference's, which a pose cell's remainder widens
  // (CoGiRo's region of lengths +-5e-5 m with E: 4.97 s by tubes, past 200 s by pose cells).
  // A piece of a pose cell, where the cell proves the wider boxes, is proven by a cell alone.
  PoseCellOrder order = poseCellOrder(system, Q, u);
  const bool ofCell = dynamic_cast<const PoseProof*>(&outer) != nullptr;
  if (order == PoseCellOrder::Alone && !ofCell) order = PoseCellOrder::AfterTube;
  if (order == PoseCellOrder::TubeThenCell && ofCell) order = PoseCellOrder::Alone;
  std::shared_ptr<const BranchProof> proof = proveInOrder(system, Q, u, nullptr, nullptr, order);
  if (proof) return followsBranch(system, *proof, outer) ? proof : nullptr;
  // A piece of a monotone cell that the others do not prove is the same cell, its pose box
  // narrowed to the piece: outer's branch by construction.
  const auto* monotone = dynamic_cast<const MonotoneProof*>(&outer);
  if (monotone && narrowing && monotoneCellApplies(system, Q))
    return std::make_shared<MonotoneProof>(narrowedCell(system, monotone->cell, Q, u));
  return nullptr;
}

}  // namespace cdpr
