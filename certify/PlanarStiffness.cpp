#include "certify/PlanarStiffness.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <vector>

namespace cdpr {

namespace {

// A lower bound of the smallest eigenvalue over the symmetric interval matrix M: the centre's
// (proven by a Cholesky factorization of the centre less that value, in intervals) less the
// radius' row-sum norm (Weyl).
double smallestEigenvalueBound(const Interval M[3][3]) {
  Eigen::Matrix3d C;
  double radius = 0;
  for (int r = 0; r < 3; ++r) {
    double row = 0;
    for (int c = 0; c < 3; ++c) {
      C(r, c) = M[r][c].mid();
      row = (Interval(row) + std::max(M[r][c].hi - C(r, c), C(r, c) - M[r][c].lo)).hi;
    }
    radius = std::max(radius, roundUp(row));
  }
  const double lambda = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(C).eigenvalues()[0];
  const double shift = lambda - 1e-9 * C.cwiseAbs().maxCoeff();
  Interval L[3][3];
  for (int j = 0; j < 3; ++j) {
    Interval d = Interval(C(j, j)) - shift;
    for (int k = 0; k < j; ++k) d -= sqr(L[j][k]);
    if (!certainlyPositive(d)) return -INFINITY;
    L[j][j] = sqrt(d);
    for (int i = j + 1; i < 3; ++i) {
      Interval e(C(i, j));
      for (int k = 0; k < j; ++k) e -= L[i][k] * L[j][k];
      L[i][j] = e / L[j][j];
    }
  }
  return (Interval(shift) - radius).lo;
}

// The cable's flexibility D in the frame Q over the force box F: (D11, D12, D22). The rotated
// mean forms keep a taut cable's small along-chord entry; where the sag makes them give up (a
// cable hanging on its own weight, w L0 / Fx above 1), the axis frame's, turned.
std::array<Interval, 3> flexibilityInFrame(const RotatedForceBox& F, const CableState& c,
                                           const double Q[2][2]) {
  const RotatedGradient g = rotatedIrvineGradient(F, c.L0, 1.0 / c.EA, c.w, Q, false);
  if (g[0][0].isFinite() && g[1][1].isFinite() && g[0][1].isFinite() && g[1][0].isFinite())
    return {g[0][0], intersect(g[0][1], g[1][0]), g[1][1]};
  const IrvineBoxEnclosure e = encloseIrvineOverBox(F.Fx, F.Fz, c.L0, c.EA, c.w);
  const Interval D[2][2] = {{e.x.gradient[0], e.x.gradient[1]}, {e.z.gradient[0], e.z.gradient[1]}};
  Interval turned[2][2];
  for (int r = 0; r < 2; ++r)
    for (int col = 0; col < 2; ++col) {
      turned[r][col] = Interval(0.0);
      for (int i = 0; i < 2; ++i)
        for (int j = 0; j < 2; ++j) turned[r][col] += Q[i][r] * (D[i][j] * Q[j][col]);
    }
  return {turned[0][0], intersect(turned[0][1], turned[1][0]), turned[1][1]};
}

// One term k v v^T of the stiffness' lower bound, v = J^T (a direction of the cable's frame in
// the world) over the pose box: v = centre + delta.
struct StiffTerm {
  double k;
  Eigen::Vector3d centre;
  double deltaSquared;  // an upper bound of |delta|^2
};

}  // namespace

// A lower bound of -G_X's symmetric part over the states: every cable's stiffness bounded below
// in the Loewner order, in the chord frame at the states' centre, by the inverse of an upper
// bound diag(a, b) of its flexibility D there (D <= diag(a, b) when a - D11, b - D22 >= 0 and
// their product >= D12^2); the platform's turning by its least value.
// Each term k v v^T with v over the box is bounded below by k ((1 - e) c c^T - (1/e - 1) |d|^2 I)
// for any e in (0, 1) (c the centre, d the offset): an interval product would perturb the soft
// direction u of a platform swinging on two taut cables by k |c| |d| (~100 N/m against a soft
// eigenvalue of ~80), where k (u . v)^2 itself changes by k |d|^2 (~0.04) only. e is chosen per
// term for u, the least eigenvector of the centre's sum: e = |d| / |u . c|.
double stiffnessBound(const PoseState& s) {
  std::vector<StiffTerm> terms;
  Interval turning = s.loadFx * s.rg[0] + s.loadFz * s.rg[2];
  for (const CableState& c : s.cables) {
    const CableForceBounds& f = c.forces;
    Eigen::Vector2d q1(f.chordX.mid(), f.chordZ.mid());
    q1.normalize();
    const Eigen::Vector2d q2(-q1.y(), q1.x());
    const double Q[2][2] = {{q1.x(), q2.x()}, {q1.y(), q2.y()}};
    const Interval alongOn1 = f.chordX * q1.x() + f.chordZ * q1.y();
    const Interval alongOn2 = f.chordX * q2.x() + f.chordZ * q2.y();
    const Interval acrossOn1 = f.chordX * q1.y() - f.chordZ * q1.x();
    const Interval acrossOn2 = f.chordX * q2.y() - f.chordZ * q2.x();
    RotatedForceBox F = rotatedForceBox(f.along * alongOn1 + f.across * acrossOn1,
                                        f.along * alongOn2 + f.across * acrossOn2, Q);
    F.Fx = intersect(F.Fx, f.Fx);
    if (!certainlyPositive(F.Fx)) return -INFINITY;
    double k[2] = {0, 0};
    // A cable hanging on its own weight: its bound is the isotropic one below, so the mean
    // forms' cost is spared (measured on the +-2 cm box's cell, they were the tighter bound in
    // 3 % of such states, and the cell took 2.4 s with them against 0.44 s without).
    if (slopeSpan(c.L0, c.w, F.Fx) <= kHangingSpan) {
      const std::array<Interval, 3> D = flexibilityInFrame(F, c, Q);
      const double d11 = D[0].hi, d22 = D[2].hi, d12 = D[1].magnitude();
      if (d11 > 0 && d22 > 0 && std::isfinite(d11) && std::isfinite(d22) && std::isfinite(d12)) {
        const double alpha = d12 > 0 ? d12 * std::sqrt(d11 / d22) : 0;
        const Interval a = Interval(d11) + alpha;
        const Interval b = alpha > 0 ? Interval(d22) + sqr(Interval(d12)) / alpha : Interval(d22);
        k[0] = (1.0 / a).lo;
        k[1] = (1.0 / b).lo;
      }
    }
    // D is the integral over the cable of (I - t t^T) / T + I / EA (t its unit tangent, T its
    // tension), so D <= (integral of 1 / T + L0 / EA) I = (h / Fx) I: the horizontal span is
    // Fx times that integral. Where the forms above give up (a cable hanging on its own weight)
    // or are looser on both axes, that bound.
    const double isotropic = (1.0 / (c.h / F.Fx)).lo;
    if (isotropic > 0 && isotropic >= std::max(k[0], k[1])) k[0] = k[1] = isotropic;
    if (!(k[0] > 0 && k[1] > 0)) return -INFINITY;
    const Eigen::Vector2d q[2] = {q1, q2};
    for (int j = 0; j < 2; ++j) {
      const double sx = c.ex * q[j].x(), sz = q[j].y();
      const Interval turned = c.rb[0] * sz - c.rb[2] * sx;
      const double mid = turned.mid();
      terms.push_back({k[j], Eigen::Vector3d(sx, sz, mid),
                       sqr(Interval(std::max(turned.hi - mid, mid - turned.lo))).hi});
    }
    // f . (R b) with f = -(along (ex cx, cz) + across (-ex cz, cx)) on the platform.
    turning -= f.along * (c.ex * f.chordX * c.rb[0] + f.chordZ * c.rb[2]) +
               f.across * (f.chordX * c.rb[2] - c.ex * f.chordZ * c.rb[0]);
  }
  Eigen::Matrix3d centre = Eigen::Matrix3d::Zero();
  centre(2, 2) = turning.lo;
  for (const StiffTerm& t : terms) centre += t.k * t.centre * t.centre.transpose();
  const Eigen::Vector3d soft =
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(centre).eigenvectors().col(0);
  Interval M[3][3];
  for (auto& row : M)
    for (Interval& e : row) e = Interval(0.0);
  M[2][2] = Interval(turning.lo);
  Interval offsets(0.0);
  for (const StiffTerm& t : terms) {
    const double along = std::abs(soft.dot(t.centre)), d = std::sqrt(t.deltaSquared);
    const double e = along > 0 ? std::clamp(d / along, 1e-9, 0.99) : 0.99;
    const Interval kept = Interval(t.k) * (1.0 - Interval(e));
    for (int r = 0; r < 3; ++r)
      for (int col = 0; col < 3; ++col) M[r][col] += kept * (Interval(t.centre[r]) * t.centre[col]);
    offsets += Interval(t.k) * (1.0 / Interval(e) - 1.0) * t.deltaSquared;
  }
  return (Interval(smallestEigenvalueBound(M)) - offsets).lo;
}

}  // namespace cdpr
