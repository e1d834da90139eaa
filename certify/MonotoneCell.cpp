#include "certify/MonotoneCell.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>

#include "certify/PlanarPoseState.hpp"
#include "certify/PlanarStiffness.hpp"
#include "kinematics/Continuation.hpp"
#include "kinematics/DirectKinematics.hpp"
#include "model/ModelError.hpp"

namespace cdpr {

namespace {

// Pieces of B (or of a face) tried before a cell is given up, and how finely B is cut.
constexpr long kPieceBudget = 4096;
constexpr int kPaveDepth = 14;
// Cuts of a piece's forces along the self-stress before its stiffness is given up.
constexpr int kForceDepth = 8;
// Halvings beyond kPaveDepth for B's pieces about the zero at the cell's tautest corner.
constexpr int kCentreDepth = 8;
// The box about a point's zero where its strong monotonicity is sought first [m], [rad].
constexpr double kPointRadius = 1e-6;
// The pose box around the branch's predicted range over the cell: inflations tried in turn.
constexpr double kInflations[] = {1.25, 2.5, 5};
// Corners of the cell whose branch point is found by Newton (the cell's range); above, first
// order alone.
constexpr int kCornerParameters = 6;

struct PaveLimits {
  int depth;
  long budget;
};
constexpr PaveLimits kCellPaving{kPaveDepth, kPieceBudget};
// A slab of B shaved off is given up sooner: most that fail hold a zero.
constexpr PaveLimits kSlabPaving{10, 512};
// Shavings tried on each side of B: halvings of the step.
constexpr int kShaveSteps = 8;

// Paves X (a face of B when fixed >= 0): every piece accepted, or cut in two along its side
// widest relative to B's. False once a piece at the depth limit, or past the budget, is not.
bool pave(const PoseBox& X, const PoseBox& B, int fixed, int depth, long& pieces,
          const std::function<bool(const PoseBox&)>& accept,
          const PaveLimits& limits = kCellPaving) {
  ++pieces;
  if (accept(X)) return true;
  if (depth >= limits.depth || pieces >= limits.budget) return false;
  int cut = -1;
  double widest = -1;
  for (int k = 0; k < 3; ++k)
    if (k != fixed && X[k].width() / B[k].width() > widest) {
      widest = X[k].width() / B[k].width();
      cut = k;
    }
  PoseBox low = X, high = X;
  const double m = X[cut].mid();
  low[cut].hi = m;
  high[cut].lo = m;
  return pave(low, B, fixed, depth + 1, pieces, accept, limits) &&
         pave(high, B, fixed, depth + 1, pieces, accept, limits);
}

// B with the slabs along its faces that hold no equilibrium for any p in P cut off: each side
// moved inwards by steps that halve where a slab is not excluded.
PoseBox shaved(const Robot& robot, PoseBox B, const IntervalParameters& P,
               const std::array<bool, 3>& axes = {true, true, true}) {
  for (int k = 0; k < 3; ++k)
    for (int side = 0; side < 2; ++side) {
      if (!axes[k]) continue;
      double step = 0.5 * B[k].width();
      for (int attempt = 0; attempt < kShaveSteps; ++attempt, step *= 0.5) {
        PoseBox slab = B;
        slab[k] = side == 0 ? Interval(B[k].lo, B[k].lo + step) : Interval(B[k].hi - step, B[k].hi);
        long pieces = 0;
        if (!pave(
                slab, slab, -1, 0, pieces, [&](const PoseBox& X) { return excluded(robot, X, P); },
                kSlabPaving))
          continue;
        (side == 0 ? B[k].lo : B[k].hi) = side == 0 ? slab[k].hi : slab[k].lo;
        step *= 2;  // the same step again from the new side
      }
    }
  return B;
}

// Whether every face of B holds no equilibrium for any p in P; *failed: the axis of the first
// face that does not.
bool facesExcluded(const Robot& robot, const PoseBox& B, const IntervalParameters& P, long& pieces,
                   int* failed = nullptr) {
  for (int k = 0; k < 3; ++k)
    for (double side : {B[k].lo, B[k].hi}) {
      PoseBox face = B;
      face[k] = Interval(side);
      if (!pave(face, B, k, 0, pieces, [&](const PoseBox& X) { return excluded(robot, X, P); })) {
        if (failed) *failed = k;
        return false;
      }
    }
  return true;
}

// Whether every zero in B x P is a regular one of positive stiffness: B paved until each piece
// holds none or has -G_X's symmetric part proven positive definite over it. *least: the least
// of those bounds.
bool stiffWhereZeros(const Robot& robot, const PoseBox& B, const IntervalParameters& P,
                     long& pieces, double* least) {
  *least = INFINITY;
  // Where the bound fails, the forces are cut along the self-stress: the cable whose force ranges
  // most relative to its least, at its geometric middle, the others narrowed by the equilibrium.
  std::function<bool(const PoseState&, int)> stiff = [&](const PoseState& s, int depth) {
    const auto balanced = inEquilibrium(s);
    if (!balanced) return true;
    const double mu = stiffnessBound(*balanced);
    if (mu > 0) {
      *least = std::min(*least, mu);
      return true;
    }
    if (depth >= kForceDepth) return false;
    std::size_t cable = 0;
    double most = 0;
    for (std::size_t i = 0; i < balanced->cables.size(); ++i) {
      const Interval& t = balanced->cables[i].forces.along;
      const double ratio = t.hi / std::max(t.lo, 1e-300);
      if (ratio > most) most = ratio, cable = i;
    }
    const Interval t = balanced->cables[cable].forces.along;
    const double m = t.lo > 0 ? std::sqrt(t.lo) * std::sqrt(t.hi) : t.mid();
    PoseState low = *balanced, high = *balanced;
    low.cables[cable].forces.along.hi = m;
    high.cables[cable].forces.along.lo = m;
    return stiff(low, depth + 1) && stiff(high, depth + 1);
  };
  return pave(B, B, -1, 0, pieces, [&](const PoseBox& X) {
    const auto s = poseState(robot, X, P);
    return s && stiff(*s, 0);
  });
}

Eigen::Vector3d physicalPose(const SquareSystem& system, const Eigen::VectorXd& u) {
  Eigen::Vector3d X;
  for (int j = 0; j < 3; ++j) X[j] = u[j] * system.columnScale(j);
  return X;
}

PoseBox around(const Eigen::Vector3d& X, double radius) {
  return {X[0] + Interval(-radius, radius), X[1] + Interval(-radius, radius),
          X[2] + Interval(-radius, radius)};
}

bool inside(const PoseBox& X, const PoseBox& Y) {
  return Y[0].contains(X[0]) && Y[1].contains(X[1]) && Y[2].contains(X[2]);
}

// G(., q)'s strong monotonicity on the box X +- radius: every state of the box taken (nothing
// narrowed by the equilibrium, for it must hold off the zeros too).
double monotonicityOn(const Robot& robot, const Eigen::Vector3d& X, double radius,
                      const IntervalParameters& q) {
  const auto s = poseState(robot, around(X, radius), q);
  return s ? stiffnessBound(*s) : -INFINITY;
}

// The zero of G(., q) near X (Newton's point): the ball |G(X)| / mu about X, as a box, mu the
// strong monotonicity on a box X +- radius that holds the ball (-G then points outwards on the
// ball's sphere); the radius shrinks until one does.
std::optional<PoseBox> zeroNear(const Robot& robot, const Eigen::Vector3d& X,
                                const IntervalParameters& q, double radius) {
  const auto s = poseState(robot, around(X, 0), q);
  if (!s) return std::nullopt;
  const Wrench G = residual(*s);
  const Interval norm = sqrt(sqr(G[0]) + sqr(G[1]) + sqr(G[2]));
  for (int attempt = 0; attempt < 8; ++attempt, radius *= 0.125) {
    const double mu = monotonicityOn(robot, X, radius, q);
    if (!(mu > 0)) continue;
    const double r = (norm / mu).hi;
    if (r <= radius) return around(X, r);
  }
  return std::nullopt;
}

// Whether G(., q) has exactly one zero in B: one near X, in the widest box about X of B's shape
// where it is strongly monotone, and none in the pieces of B outside that box.
bool oneZeroAt(const Robot& robot, const Eigen::Vector3d& X, const IntervalParameters& q,
               const PoseBox& B, long& pieces) {
  PoseBox monotone;
  double share = 1;
  for (int halvings = 0;; ++halvings, share *= 0.5) {
    if (halvings > kPaveDepth) return false;
    for (int k = 0; k < 3; ++k) monotone[k] = X[k] + share * 0.5 * B[k].width() * Interval(-1, 1);
    const auto s = poseState(robot, monotone, q);
    if (s && stiffnessBound(*s) > 0) break;
  }
  const double radius = 0.5 * share * std::min({B[0].width(), B[1].width(), B[2].width()});
  // The zero found must be B's, not one beyond its faces.
  const auto zero = zeroNear(robot, X, q, radius);
  if (!zero || !inside(*zero, B)) return false;
  return pave(B, B, -1, -kCentreDepth, pieces,
              [&](const PoseBox& S) { return inside(S, monotone) || excluded(robot, S, q); });
}

}  // namespace

bool monotoneCellApplies(const SquareSystem& system, const IntervalParameters& P) {
  return system.robot().kind == RobotKind::Planar && offsetCount(P) == 0 && !isPoint(P);
}

Eigen::VectorXd MonotoneCell::firstOrder(const CableParameters& p) const {
  const CableParameters c = midpoint(box);
  const int n = static_cast<int>(p.L0.size());
  Eigen::VectorXd dp(2 * n);
  for (int i = 0; i < n; ++i) {
    dp[i] = p.L0[i] - c.L0[i];
    dp[n + i] = p.E[i] - c.E[i];
  }
  return centre + slope * dp;
}

Eigen::VectorXd MonotoneCell::predict(const SquareSystem& system, const CableParameters& p) const {
  // Over a cell where the forces change by orders of magnitude the first order is no guess:
  // the branch followed from the centre is.
  ContinuationOptions options;
  options.kantorovichSteps = false;
  try {
    return continueBranch(system, centre, midpoint(box), p, options);
  } catch (const ModelError&) {
    return firstOrder(p);
  }
}

IntervalVector MonotoneCell::enclosure(const SquareSystem& system,
                                       const IntervalParameters& Q) const {
  const Robot& robot = system.robot();
  PoseBox X = pose;
  if (isPoint(Q)) {
    const CableParameters q = midpoint(Q);
    Eigen::VectorXd u = predict(system, q);
    if (solveDirectKinematics(system, q, u).converged)
      if (const auto zero = zeroNear(robot, physicalPose(system, u), Q, kPointRadius))
        if (inside(*zero, pose)) X = *zero;
  }
  IntervalVector U(static_cast<std::size_t>(system.size()), Interval::entire());
  for (int j = 0; j < 3; ++j) U[j] = X[j] / system.columnScale(j);
  if (const auto s = poseState(robot, X, Q))
    for (int i = 0; i < system.cableCount(); ++i) {
      const int j = 3 + 2 * i;
      U[j] = s->cables[i].forces.Fx / system.columnScale(j);
      U[j + 1] = s->cables[i].forces.Fz / system.columnScale(j + 1);
    }
  return U;
}

bool MonotoneCell::uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                            const IntervalVector& U) const {
  for (std::size_t i = 0; i < q.L0.size(); ++i)
    if (!box.L0[i].contains(q.L0[i]) || !box.E[i].contains(q.E[i])) return false;
  for (int j = 0; j < 3; ++j)
    if (!pose[j].contains(U[j] * system.columnScale(j))) return false;
  for (int j : system.positiveVariables())
    if (!certainlyPositive(U[j])) return false;
  return true;
}

namespace {

// The cell over P around u without its pose box: its slope, and the branch's range over P
// guessed by first order and Newton at P's corners.
struct RangeGuess {
  Eigen::Vector3d low, high;
};
std::optional<RangeGuess> startCell(const SquareSystem& system, const IntervalParameters& P,
                                    const Eigen::VectorXd& u, MonotoneCell& cell) {
  const int n = system.cableCount();
  cell.box = P;
  cell.centre = u;
  const CableParameters centre = midpoint(P);
  Eigen::VectorXd H;
  Eigen::MatrixXd Hu, Hp;
  system.linearize(u, centre, H, Hu, &Hp);
  cell.slope = -Hu.lu().solve(Hp.leftCols(2 * n));
  if (!cell.slope.allFinite()) return std::nullopt;

  const Eigen::Vector3d Xc = physicalPose(system, u);
  std::vector<int> varied;
  std::vector<double> half;
  for (int i = 0; i < n; ++i)
    if (!P.L0[i].isPoint()) varied.push_back(i), half.push_back(0.5 * P.L0[i].width());
  for (int i = 0; i < n; ++i)
    if (!P.E[i].isPoint()) varied.push_back(n + i), half.push_back(0.5 * P.E[i].width());
  RangeGuess range{Xc, Xc};
  for (int k = 0; k < 3; ++k) {
    double reach = 0;
    for (std::size_t v = 0; v < varied.size(); ++v)
      reach += std::abs(cell.slope(k, varied[v])) * half[v] * system.columnScale(k);
    range.low[k] -= reach;
    range.high[k] += reach;
  }
  if (varied.size() <= static_cast<std::size_t>(kCornerParameters))
    for (long corner = 0; corner < (1L << varied.size()); ++corner) {
      CableParameters p = centre;
      for (std::size_t v = 0; v < varied.size(); ++v) {
        const int c = varied[v];
        const Interval& side = c < n ? P.L0[c] : P.E[c - n];
        (c < n ? p.L0[c] : p.E[c - n]) = (corner >> v & 1) ? side.hi : side.lo;
      }
      Eigen::VectorXd uc = cell.firstOrder(p);
      if (!solveDirectKinematics(system, p, uc).converged) continue;
      const Eigen::Vector3d X = physicalPose(system, uc);
      range.low = range.low.cwiseMin(X);
      range.high = range.high.cwiseMax(X);
    }
  return range;
}

// The guessed range widened about its middle, by inflation[k] along axis k.
PoseBox inflatedRange(const SquareSystem& system, const RangeGuess& range, const Eigen::VectorXd& u,
                      const std::array<double, 3>& inflation) {
  const Eigen::Vector3d Xc = physicalPose(system, u);
  PoseBox B;
  for (int k = 0; k < 3; ++k) {
    const double radius =
        0.5 * (range.high[k] - range.low[k]) * inflation[k] + 1e-12 * (1 + std::abs(Xc[k]));
    const double mid = 0.5 * (range.high[k] + range.low[k]);
    B[k] = Interval(mid - radius, mid + radius);
  }
  return B;
}

}  // namespace

MonotoneCell narrowedCell(const SquareSystem& system, const MonotoneCell& outer,
                          const IntervalParameters& Q, const Eigen::VectorXd& u) {
  const Robot& robot = system.robot();
  MonotoneCell cell = outer;
  const auto range = startCell(system, Q, u, cell);
  if (!range) cell.slope = outer.slope;
  // The branch over Q is continuous and in outer's B: a box whose faces hold no equilibrium for
  // any p in Q, and which holds the branch's zero at one point of Q, holds it over all of Q.
  const auto zero =
      zeroNear(robot, physicalPose(system, u), pointParameters(midpoint(Q)), kPointRadius);
  // Each axis is widened on its own, where a face across it fails: the soft directions of a
  // platform hanging on two cables need the room, the others keep the guess's tightness.
  std::array<int, 3> level = {0, 0, 0};
  constexpr int kLevels = sizeof kInflations / sizeof kInflations[0];
  if (range && zero && inside(*zero, outer.pose))
    for (;;) {
      const PoseBox B = inflatedRange(
          system, *range, u, {kInflations[level[0]], kInflations[level[1]], kInflations[level[2]]});
      // An axis along which the zero at Q's centre lies beyond the box is widened too.
      int failed = -1;
      for (int k = 0; k < 3 && failed < 0; ++k)
        if (!B[k].contains((*zero)[k])) failed = k;
      cell.facePieces = 0;
      if (failed >= 0 || !facesExcluded(robot, B, Q, cell.facePieces, &failed)) {
        if (++level[failed] == kLevels) break;
        continue;
      }
      for (int k = 0; k < 3; ++k) cell.pose[k] = intersect(B[k], outer.pose[k]);
      // Where the first guess's faces fail the branch bends: the box that holds it is shaved
      // across the widened axes (measured on Table III's searches, shaving every box costs 7 to
      // 10 s per search, these alone 0.5 to 2 s, and without them the searches take 59 to 427
      // boxes instead of 39 to 47).
      cell.pose = shaved(robot, cell.pose, Q, {level[0] > 0, level[1] > 0, level[2] > 0});
      return cell;
    }
  cell.pose = shaved(robot, outer.pose, Q);
  return cell;
}

std::optional<MonotoneCell> proveMonotoneCell(const SquareSystem& system,
                                              const IntervalParameters& P, const Eigen::VectorXd& u,
                                              std::string* reason) {
  auto fail = [&](const char* why) -> std::optional<MonotoneCell> {
    if (reason) *reason = why;
    return std::nullopt;
  };
  if (!monotoneCellApplies(system, P)) return fail("not a planar box of lengths and moduli");
  const Robot& robot = system.robot();
  const int n = system.cableCount();
  MonotoneCell cell;
  const auto range = startCell(system, P, u, cell);
  if (!range) return fail("the branch's slope at the centre is singular");
  const CableParameters centre = midpoint(P);
  for (double inflation : kInflations) {
    cell.pose = inflatedRange(system, *range, u, {inflation, inflation, inflation});
    cell.facePieces = 0;
    if (!facesExcluded(robot, cell.pose, P, cell.facePieces)) continue;
    // The count of zeros in B is the same over the cell: one point with a single zero fixes it.
    // The tautest corner (every length at its shortest, every modulus at its highest): a cable
    // hanging on its own weight makes the platform soft, and its zero hard to isolate.
    CableParameters taut = centre;
    for (int i = 0; i < n; ++i) {
      taut.L0[i] = P.L0[i].lo;
      taut.E[i] = P.E[i].hi;
    }
    Eigen::VectorXd ut = cell.predict(system, taut);
    long pieces = 0;
    if (!solveDirectKinematics(system, taut, ut).converged ||
        !oneZeroAt(robot, physicalPose(system, ut), pointParameters(taut), cell.pose, pieces))
      return fail("no point of the cell is proven to have one equilibrium only in the pose box");
    if (!stiffWhereZeros(robot, cell.pose, P, pieces, &cell.stiffness))
      return fail("the stiffness is not proven positive where the cell's equilibria may be");
    return cell;
  }
  return fail("an equilibrium is not excluded from a face of the pose box");
}

}  // namespace cdpr
