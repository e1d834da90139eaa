#include "certify/PlanarPoseState.hpp"

#include <Eigen/Dense>
#include <algorithm>

#include "model/CableTerms.hpp"
#include "model/ModelError.hpp"

namespace cdpr {

Wrench plus(Wrench a, const Wrench& b, const Interval& s) {
  for (int k = 0; k < 3; ++k) a[k] += s * b[k];
  return a;
}

std::optional<PoseState> poseState(const Robot& robot, const PoseBox& X,
                                   const IntervalParameters& P) {
  const Interval pose[3] = {X[0], X[1], X[2]};
  PlatformPlacement<Interval> aboutP = placePlatform<3>(robot, pose);
  PoseState s;
  s.rg = aboutP.rg;
  aboutP.rg = {Interval(0.0), Interval(0.0), Interval(0.0)};
  for (int i = 0; i < robot.cableCount(); ++i) {
    const CableMounting<double> m = robotMounting(robot, i);
    CableChord<Interval> c;
    try {
      c = cableChord<3>(m, i, aboutP);
    } catch (const ModelError&) {
      return std::nullopt;
    }
    const Interval EA = P.E[i] * robot.cables[i].area();
    const auto f = cableForceBounds(c.horizontal, c.dz, P.L0[i], EA, m.w);
    if (!f) return std::nullopt;
    CableState cable{*f, c.rb,        certainlyNegative(c.dx) ? -1.0 : 1.0, P.L0[i], EA, m.w, {},
                     {}, c.horizontal};
    // The force on the platform is -(F along the chord frame, in the world).
    const Interval zero(0.0);
    cable.along = wrenchAtAttachment<3>(aboutP, c.rb,
                                        Vec3<Interval>{-(cable.ex * f->chordX), zero, -f->chordZ});
    cable.across =
        wrenchAtAttachment<3>(aboutP, c.rb, Vec3<Interval>{cable.ex * f->chordZ, zero, -f->chordX});
    s.cables.push_back(cable);
  }
  s.loadFx = Interval(robot.externalWrenchComponent(0));
  s.loadFz = robot.externalWrenchComponent(1) - Interval(robot.mass) * robot.gravity;
  s.load = wrenchAtAttachment<3>(aboutP, s.rg, Vec3<Interval>{s.loadFx, Interval(0.0), s.loadFz});
  s.load[2] += robot.externalWrenchComponent(2);
  return s;
}

namespace {

// The t_i of sum_i t_i a_i = rhs narrowed within their intervals, nullopt when it has no solution
// there: Gauss-Seidel steps on the system preconditioned by the inverse of every choice of dof
// columns but one's.
std::optional<std::vector<Interval>> narrowed(const std::vector<Wrench>& a, const Wrench& rhs,
                                              std::vector<Interval> t) {
  const int n = static_cast<int>(a.size());
  Eigen::Matrix3Xd centre(3, n);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) centre(k, i) = a[i][k].mid();
  for (int sweep = 0; sweep < 3; ++sweep)
    for (int left = 0; left < (n == 3 ? 1 : n); ++left) {
      Eigen::Matrix3d basis;
      for (int i = 0, col = 0; i < n && col < 3; ++i)
        if (n == 3 || i != left) basis.col(col++) = centre.col(i);
      const Eigen::Matrix3d Y = basis.inverse();
      if (!Y.allFinite()) continue;
      for (int r = 0; r < 3; ++r) {
        Interval b(0.0);
        std::vector<Interval> m(static_cast<std::size_t>(n), Interval(0.0));
        for (int k = 0; k < 3; ++k) {
          b += Y(r, k) * rhs[k];
          for (int i = 0; i < n; ++i) m[i] += Y(r, k) * a[i][k];
        }
        for (int i = 0; i < n; ++i) {
          if (m[i].contains(0.0)) continue;
          Interval rest = b;
          for (int j = 0; j < n; ++j)
            if (j != i) rest -= m[j] * t[j];
          t[i] = intersect(t[i], rest / m[i]);
          if (t[i].lo > t[i].hi) return std::nullopt;
        }
      }
    }
  return t;
}

// One narrowing of the states by the equilibrium; *tightened: whether a force across a chord
// shrank with it (a cable whose least force rose, its weight's share then better placed).
std::optional<PoseState> balanceOnce(PoseState s, bool* tightened) {
  std::vector<Wrench> a;
  std::vector<Interval> t;
  Wrench rhs = plus({Interval(0.0), Interval(0.0), Interval(0.0)}, s.load, Interval(-1.0));
  for (const CableState& c : s.cables) {
    const CableForceBounds& f = c.forces;
    if (!f.linked) {
      a.push_back(c.along);
      t.push_back(f.along);
      rhs = plus(rhs, c.across, -f.across);
      continue;
    }
    // A sagging cable's forces move together with its length: its wrench is Fx times the unit
    // horizontal force's, plus Fz (tied to Fx) times the unit vertical force's, so that Fx alone
    // is unknown and what its forces change together is not counted twice.
    const LinkedForces& k = *f.linked;
    const Interval zero(0.0);
    const Wrench unitX = {Interval(-c.ex), zero, -c.ex * c.rb[2]};
    const Wrench unitZ = {zero, Interval(-1.0), c.rb[0]};
    const double slope = k.slope.mid();
    a.push_back(plus(unitX, unitZ, Interval(slope)));
    t.push_back(f.Fx);
    const Interval constant =
        k.Fz0 - slope * Interval(k.Fx0) + (k.slope - slope) * (f.Fx - k.Fx0) + k.rest;
    rhs = plus(rhs, unitZ, -constant);
  }
  const auto balanced = narrowed(a, rhs, std::move(t));
  if (!balanced) return std::nullopt;
  *tightened = false;
  for (std::size_t i = 0; i < s.cables.size(); ++i) {
    CableState& c = s.cables[i];
    CableForceBounds& f = c.forces;
    if (!f.linked) {
      const double before = f.across.width();
      if (!narrowAlong(f, (*balanced)[i], c.L0, c.w)) return std::nullopt;
      *tightened = *tightened || f.across.width() < 0.5 * before;
      continue;
    }
    if (!narrowLinked(f, (*balanced)[i])) return std::nullopt;
  }
  return s;
}

}  // namespace

std::optional<PoseState> inEquilibrium(PoseState s) {
  bool tightened = false;
  auto balanced = balanceOnce(std::move(s), &tightened);
  if (balanced && tightened) balanced = balanceOnce(std::move(*balanced), &tightened);
  return balanced;
}

bool excluded(const Robot& robot, const PoseBox& X, const IntervalParameters& P) {
  const auto s = poseState(robot, X, P);
  return s && !inEquilibrium(*s);
}

Wrench residual(const PoseState& s) {
  Wrench G = s.load;
  for (const CableState& c : s.cables)
    G = plus(plus(G, c.along, c.forces.along), c.across, c.forces.across);
  return G;
}

}  // namespace cdpr
