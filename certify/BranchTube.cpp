#include "certify/BranchTube.hpp"

#include <Eigen/LU>

#include "kinematics/DirectKinematics.hpp"

namespace cdpr {

std::vector<Interval> tubeCoordinates(const IntervalParameters& P) {
  std::vector<Interval> p(P.L0.begin(), P.L0.end());
  for (const Interval& E : P.E) p.push_back(1.0 / E);
  return p;
}

std::vector<Interval> BranchTube::offsets(const IntervalParameters& Q) const {
  std::vector<Interval> d = tubeCoordinates(Q);
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = d[k] - center[k];
  return d;
}

IntervalVector BranchTube::enclosure(const IntervalParameters& Q) const {
  const std::vector<Interval> d = offsets(Q);
  const int N = static_cast<int>(W.size());
  IntervalVector v(N);  // in the cables' frames
  for (int j = 0; j < N; ++j) {
    Interval x = W[j];
    for (int k = 0; k < S.cols(); ++k) x += S(j, k) * d[k];
    v[j] = x;
  }
  IntervalVector U(N);
  for (int i = 0; i < N; ++i) {
    Interval u = Interval(uTilde[i]);
    for (int j = 0; j < N; ++j)
      if (frames.T(i, j) != 0) u += frames.T(i, j) * v[j];
    U[i] = u;
  }
  return U;
}

Eigen::VectorXd BranchTube::predict(const CableParameters& p) const {
  const std::vector<Interval> d = offsets(pointParameters(p));
  Eigen::VectorXd dp(d.size());
  for (std::size_t k = 0; k < d.size(); ++k) dp[static_cast<int>(k)] = d[k].mid();
  return uTilde + frames.T * (S * dp);
}

namespace {

// Corners of the parameter box tried for the first remainder: 2^8 at most.
constexpr int kGuessCornerBits = 8;

// A + B c for interval matrices and an interval or a point c, accumulated into A.
template <typename Scale>
void addScaled(IntervalMatrix& A, const IntervalMatrix& B, const Scale& c) {
  if (exactlyZero(c)) return;
  for (std::size_t e = 0; e < A.a.size(); ++e)
    if (!(B.a[e].lo == 0 && B.a[e].hi == 0)) A.a[e] += B.a[e] * c;
}

// The matrix of the Krawczyk operator on the tube over the offsets d: I - C H_u.
IntervalMatrix contraction(const BranchTube& t, const std::vector<Interval>& d) {
  IntervalMatrix M = t.identityMinusCJ;
  for (std::size_t k = 0; k < d.size(); ++k) addScaled(M, t.CDu[k], -d[k]);
  for (std::size_t j = 0; j < t.W.size(); ++j) addScaled(M, t.CdHu[j], -t.W[j]);
  return M;
}

}  // namespace

std::optional<BranchTube> proveTube(const SquareSystem& system, const IntervalParameters& P,
                                    const Eigen::VectorXd& uTilde, std::string* why) {
  auto fail = [&](const std::string& reason) -> std::optional<BranchTube> {
    if (why) *why = reason;
    return std::nullopt;
  };
  const int N = system.size(), np = system.parameterCount();
  BranchTube t;
  t.box = P;
  t.uTilde = uTilde;
  // The centre: mid P's lengths, and the compliances of mid P's moduli, as doubles; the model is
  // evaluated there with E = 1 / kappa~ enclosed.
  const int n = system.cableCount();
  const CableParameters mid = midpoint(P);
  t.center.assign(mid.L0.begin(), mid.L0.end());
  for (double E : mid.E) t.center.push_back(1.0 / E);
  IntervalParameters Pc = pointParameters(mid);
  for (int i = 0; i < n; ++i) Pc.E[i] = 1.0 / Interval(t.center[n + i]);

  // Everything below in the cables' frames: rows R H, unknowns v with u = u~ + T v.
  t.frames = CableFrames::at(system, uTilde, midpoint(Pc));
  const Eigen::MatrixXd& T = t.frames.T;
  const Eigen::MatrixXd& R = t.frames.R;
  Eigen::VectorXd h;
  Eigen::MatrixXd J, Jp;
  system.linearize(uTilde, midpoint(Pc), h, J, &Jp);
  for (int i = 0; i < n; ++i) Jp.col(n + i) *= -mid.E[i] * mid.E[i];  // dH/dkappa = -E^2 dH/dE
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(R * J * T);
  if (!(lu.rcond() > 1e-15)) return fail("the Jacobian H_u is singular at the box's centre");
  t.C = lu.inverse();
  t.S = -t.C * (R * Jp);

  // Rigorous point quantities at (u~, p~).
  const IntervalVector Ut = pointBox(uTilde);
  IntervalMatrix Jc, Jpc;
  Jc = timesRight(times(R, jacobianEnclosure(system, Ut, Pc, &Jpc)), T);
  for (int i = 0; i < n; ++i) {
    const Interval chain = -sqr(Pc.E[i]);
    for (int r = 0; r < N; ++r) Jpc(r, n + i) = Jpc(r, n + i) * chain;
  }
  Jpc = times(R, Jpc);
  t.identityMinusCJ = times(t.C, Jc);
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c)
      t.identityMinusCJ(r, c) = Interval(r == c ? 1.0 : 0.0) - t.identityMinusCJ(r, c);
  t.CJp = times(t.C, Jpc);
  const IntervalVector H0 = residualEnclosure(system, Ut, Pc);
  IntervalMatrix tangentResidual = Jpc;  // H_u S + H_p: zero but for rounding
  for (int k = 0; k < np; ++k)
    for (int r = 0; r < N; ++r)
      for (int c = 0; c < N; ++c) tangentResidual(r, k) += Jc(r, c) * t.S(c, k);
  const IntervalMatrix firstOrder = times(t.C, tangentResidual);
  const Eigen::MatrixXd CR = t.C * R;  // a point matrix: C R H0 in one product
  IntervalVector CH0(N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) CH0[i] += CR(i, j) * H0[j];

  const std::vector<Interval> d = t.offsets(P);
  const std::vector<int> positive = system.positiveVariables();
  // The first remainder: twice the Newton correction C H(u~ + S d, p~ + d) at the corners of the
  // box (point evaluations, so a guess: the proof below decides).
  std::vector<int> wide;
  for (int k = 0; k < np; ++k)
    if (!(d[k].lo == 0 && d[k].hi == 0)) wide.push_back(k);
  const int corners = 1 << std::min<int>(static_cast<int>(wide.size()), kGuessCornerBits);
  Eigen::VectorXd reach = Eigen::VectorXd::Zero(N);
  for (int v = 0; v < corners; ++v) {
    Eigen::VectorXd dv = Eigen::VectorXd::Zero(np);
    for (std::size_t b = 0; b < wide.size(); ++b) {
      const int k = wide[b];
      const bool up = b < static_cast<std::size_t>(kGuessCornerBits) ? (v >> b & 1) : (v + b) & 1;
      dv[k] = up ? d[k].hi : d[k].lo;
    }
    CableParameters q = mid;
    for (int i = 0; i < n; ++i) {
      q.L0[i] += dv[i];
      q.E[i] = 1.0 / (t.center[n + i] + dv[n + i]);
    }
    Eigen::VectorXd r;
    system.residual(uTilde + T * (t.S * dv), q, r);
    reach = reach.cwiseMax((CR * r).cwiseAbs());
  }
  t.W.assign(N, Interval(0.0));
  for (int j = 0; j < N; ++j) {
    const double r = 2.0 * reach[j] + 1e-13 * (1.0 + std::abs(uTilde[j]));
    t.W[j] = Interval(-r, r);
  }

  // A cable whose force the branch's own tangent takes to Fx <= 0 on the box may go slack there:
  // the model (and any claim) ends where a cable stops pulling.
  {
    std::vector<Interval> tangentOnly = t.W;
    t.W.assign(N, Interval(0.0));
    const IntervalVector reachOfTangent = t.enclosure(P);
    t.W = std::move(tangentOnly);
    for (int j : positive)
      if (!(reachOfTangent[j].lo > 0))
        return fail("cable " + std::to_string((j - system.dof()) / 2 + 1) +
                    " may go slack (its horizontal force may reach 0)");
  }

  constexpr int kInflations = 3;
  for (int attempt = 0; attempt < kInflations; ++attempt) {
    const IntervalVector hull = t.enclosure(P);
    for (int j : positive)
      if (!(hull[j].lo > 0))
        return fail("the Krawczyk test does not contract (the box is too wide)");
    TubeShape shape{uTilde, IntervalVector(N)};
    for (int j = 0; j < N; ++j) {
      Interval x = t.W[j];
      for (int k = 0; k < np; ++k) x += t.S(j, k) * d[k];
      shape.offsets[j] = x;
    }
    const SecondDerivatives sd = secondDerivativesInFrames(system, hull, P, t.frames, shape);
    t.CDu.assign(np, IntervalMatrix());
    t.CDp.assign(np, IntervalMatrix());
    for (int k = 0; k < np; ++k) {
      IntervalMatrix Du = sd.dHu[N + k], Dp = sd.dHp[N + k];
      for (int j = 0; j < N; ++j) {
        addScaled(Du, sd.dHu[j], t.S(j, k));
        addScaled(Dp, sd.dHp[j], t.S(j, k));
      }
      t.CDu[k] = times(t.C, Du);
      t.CDp[k] = times(t.C, Dp);
    }
    t.CdHu.resize(N);
    for (int j = 0; j < N; ++j) t.CdHu[j] = times(t.C, sd.dHu[j]);
    const IntervalMatrix M = contraction(t, d);
    // Contraction in the remainder's own weights: once it is lost, a wider remainder (which
    // only widens M) will not bring it back.
    double q = 0;
    for (int i = 0; i < N; ++i) {
      double row = 0;
      for (int j = 0; j < N; ++j) row += M(i, j).magnitude() * t.W[j].magnitude();
      q = std::max(q, row / t.W[i].magnitude());
    }
    if (!(q < 1) && attempt > 0)
      return fail("the Krawczyk test does not contract (the box is too wide)");

    bool inside = true;
    IntervalVector K(N);
    for (int i = 0; i < N; ++i) {
      // C G(0, P) = C H(u~ + S d, p~ + d): value, first order (rounding only), second order.
      Interval cg = CH0[i];
      for (int k = 0; k < np; ++k) cg += firstOrder(i, k) * d[k];
      for (int k = 0; k < np; ++k) {
        if (d[k].lo == 0 && d[k].hi == 0) continue;
        for (int m = 0; m < np; ++m) {
          if (d[m].lo == 0 && d[m].hi == 0) continue;
          Interval g = t.CDp[m](i, k);
          for (int c = 0; c < N; ++c) g += t.CDu[m](i, c) * t.S(c, k);
          cg += 0.5 * g * (k == m ? sqr(d[k]) : d[k] * d[m]);
        }
      }
      Interval k = -cg;
      for (int j = 0; j < N; ++j) k += M(i, j) * t.W[j];
      K[i] = k;
      if (!t.W[i].containsInInterior(k)) inside = false;
    }
    if (inside) {
      t.W = K;
      // Only the sensitivities need these: made for proven tubes alone.
      t.CdHp.resize(N);
      for (int j = 0; j < N; ++j) t.CdHp[j] = times(t.C, sd.dHp[j]);
      return t;
    }
    for (int i = 0; i < N; ++i) {
      const double r = std::max(1.5 * K[i].magnitude(), 2.0 * t.W[i].magnitude());
      t.W[i] = Interval(-r, r);
    }
  }
  return fail("the Krawczyk test does not contract (the box is too wide)");
}

bool followsBranch(const BranchTube& inner, const BranchTube& outer) {
  const IntervalParameters at = pointParameters(midpoint(inner.box));
  const IntervalVector slice = outer.enclosure(at), own = inner.enclosure(at);
  for (std::size_t j = 0; j < slice.size(); ++j)
    if (!slice[j].contains(own[j])) return false;
  return true;
}

std::optional<BranchTube> proveWithin(const SquareSystem& system, const BranchTube& outer,
                                      const IntervalParameters& Q) {
  const IntervalParameters at = pointParameters(midpoint(Q));
  Eigen::VectorXd u = outer.predict(midpoint(at));
  if (!solveDirectKinematics(system, midpoint(at), u).converged) return std::nullopt;
  auto tube = proveTube(system, Q, u);
  if (!tube || !followsBranch(*tube, outer)) return std::nullopt;
  return tube;
}

std::optional<IntervalMatrix> sensitivityEnclosure(const BranchTube& t, const IntervalParameters& Q) {
  const int N = static_cast<int>(t.W.size()), np = static_cast<int>(t.S.cols());
  const std::vector<Interval> d = t.offsets(Q);
  const IntervalMatrix M = contraction(t, d);
  IntervalMatrix CHp = t.CJp;
  for (int k = 0; k < np; ++k) addScaled(CHp, t.CDp[k], d[k]);
  for (int j = 0; j < N; ++j) addScaled(CHp, t.CdHp[j], t.W[j]);

  IntervalMatrix Y(N, np);
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < np; ++k) {
      const double r = 0.1 * std::abs(t.S(j, k)) + 1e-300;
      Y(j, k) = Interval(t.S(j, k) - r, t.S(j, k) + r);
    }
  constexpr int kIterations = 30;
  for (int it = 0; it < kIterations; ++it) {
    IntervalMatrix next(N, np);
    bool inside = true;
    for (int k = 0; k < np; ++k)
      for (int i = 0; i < N; ++i) {
        Interval y = -CHp(i, k);
        for (int j = 0; j < N; ++j) y += M(i, j) * Y(j, k);
        next(i, k) = y;
        if (!Y(i, k).containsInInterior(y)) inside = false;
      }
    if (inside) {
      // du/dp = T dv/dq, and dkappa/dE = -kappa^2 over Q.
      IntervalMatrix Y = times(t.frames.T, next);
      const int n = np / 2;
      for (int i = 0; i < n; ++i) {
        const Interval chain = -sqr(1.0 / Q.E[i]);
        for (int j = 0; j < N; ++j) Y(j, n + i) = Y(j, n + i) * chain;
      }
      return Y;
    }
    for (std::size_t e = 0; e < Y.a.size(); ++e) {
      const Interval h = hull(Y.a[e], next.a[e]);
      const double m = h.mid(), r = 0.55 * h.width() + 1e-300;
      Y.a[e] = Interval(m - r, m + r);
    }
  }
  return std::nullopt;
}

}  // namespace cdpr
