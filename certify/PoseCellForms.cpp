#include "certify/PoseCellForms.hpp"

#include <Eigen/LU>
#include <cmath>

namespace cdpr {

Interval symmetric(double r) { return Interval(-r, r); }

IntervalVector affine(const Eigen::VectorXd& centre, const Eigen::MatrixXd& A,
                      const std::vector<Interval>& d) {
  IntervalVector v(static_cast<std::size_t>(centre.size()));
  for (int r = 0; r < centre.size(); ++r) {
    Interval x = Interval(centre[r]);
    for (int k = 0; k < A.cols(); ++k)
      if (!exactlyZero(d[k]) && A(r, k) != 0) x += A(r, k) * d[k];
    v[r] = x;
  }
  return v;
}

void addTimes(IntervalVector& v, const Eigen::MatrixXd& A, const IntervalVector& w) {
  for (int r = 0; r < A.rows(); ++r)
    for (int k = 0; k < A.cols(); ++k)
      if (A(r, k) != 0) v[r] += A(r, k) * w[k];
}

void addTo(IntervalVector& v, const IntervalVector& w) {
  for (std::size_t r = 0; r < v.size(); ++r) v[r] += w[r];
}

IntervalVector inChordFrame(const Eigen::Matrix2d& Q, const Interval& x, const Interval& z) {
  return {Q(0, 0) * x + Q(1, 0) * z, Q(0, 1) * x + Q(1, 1) * z};
}

std::array<Interval, 2> rotatedForces(const PoseCell::Cable& c, const std::vector<Interval>& d,
                                      const IntervalVector& w, const IntervalVector& y) {
  IntervalVector an = affine(c.A, c.S, d);
  if (!c.curve.empty()) addTo(an, c.curve.over(d));
  addTimes(an, c.T, w);
  return {an[0] + y[0], an[1] + y[1]};
}

namespace {

// One term of a cable's rotated forces, (a, n) times x.
struct ForceTerm {
  double a, n;
  Interval x;
};

// n - t a over the forces, enclosed: affine in the terms' variables, each once, so its natural
// enclosure is its range but for rounding.
Interval excessOver(const std::vector<ForceTerm>& terms, double t) {
  Interval e = Interval(0.0);
  for (const ForceTerm& f : terms) e += (Interval(f.n) - t * Interval(f.a)) * f.x;
  return e;
}

// The root of the least (lower) or greatest value of n - t a over the forces, piecewise linear
// and decreasing in t (a > 0), by Newton steps from t: exact once a step stays on one piece.
double excessRoot(const std::vector<ForceTerm>& terms, double t, bool lower) {
  for (int step = 0; step < 8; ++step) {
    double value = 0, slope = 0;
    for (const ForceTerm& f : terms) {
      const double c = f.n - t * f.a;
      const double x = (c >= 0) == lower ? f.x.lo : f.x.hi;
      value += c * x;
      slope -= f.a * x;
    }
    if (!(slope < 0)) break;
    const double next = t - value / slope;
    if (next == t || !std::isfinite(next)) break;
    t = next;
  }
  return t;
}

}  // namespace

Interval rotatedForceDirection(const PoseCell::Cable& c, const std::vector<Interval>& d,
                               const IntervalVector& w, const IntervalVector& y,
                               const Interval& a) {
  if (!certainlyPositive(a) || !(c.A[0] > 0)) return Interval::entire();
  // The curve's range joins the remainder's: its pairs as terms of their own, which keep its a
  // and n together, cost 136 terms on 16 parameters for little (CoGiRo, E 10 % and every
  // L0 +-1 mm: 148 cells against 163, in 10 % more time).
  IntervalVector r = y;
  if (!c.curve.empty()) addTo(r, c.curve.over(d));
  std::vector<ForceTerm> terms{{c.A[0], c.A[1], Interval(1.0)}, {1, 0, r[0]}, {0, 1, r[1]}};
  for (int k = 0; k < c.S.cols(); ++k)
    if (!exactlyZero(d[k])) terms.push_back({c.S(0, k), c.S(1, k), d[k]});
  for (int k = 0; k < c.T.cols(); ++k) terms.push_back({c.T(0, k), c.T(1, k), w[k]});
  const double t0 = c.A[1] / c.A[0];
  // n / a >= t wherever n - t a >= 0 (a > 0), and <= t wherever n - t a <= 0: each root, moved
  // outwards until the enclosure proves it.
  auto provenBound = [&](bool lower) {
    const double root = excessRoot(terms, t0, lower), outwards = lower ? -1 : 1;
    for (double margin = 1e-15 * (std::abs(root) + 1e-3); margin < 1e-3; margin *= 1024) {
      const double t = root + outwards * margin;
      const Interval e = excessOver(terms, t);
      if (lower ? e.lo >= 0 : e.hi <= 0) return t;
    }
    return outwards * INFINITY;
  };
  return {provenBound(true), provenBound(false)};
}

std::array<Interval, 2> axisForces(const Eigen::Matrix2d& Q, const std::array<Interval, 2>& an) {
  return {Q(0, 0) * an[0] + Q(0, 1) * an[1], Q(1, 0) * an[0] + Q(1, 1) * an[1]};
}

Eigen::Matrix2d chordFrame(const Eigen::Vector2d& F, double w, double L0) {
  const double slope = (F[1] - 0.5 * w * L0) / F[0];
  const double r = std::sqrt(1 + slope * slope);
  Eigen::Matrix2d Q;
  Q << 1 / r, -slope / r, slope / r, 1 / r;
  return Q;
}

bool insideInterior(const IntervalVector& inner, const IntervalVector& outer) {
  for (std::size_t j = 0; j < inner.size(); ++j)
    if (!outer[j].containsInInterior(inner[j])) return false;
  return true;
}

IntervalVector inflated(const IntervalVector& K, const IntervalVector& W) {
  IntervalVector r(W.size());
  for (std::size_t j = 0; j < W.size(); ++j)
    r[j] = symmetric(std::max(1.5 * K[j].magnitude(), 2.0 * W[j].magnitude()));
  return r;
}

IntervalVector inflated(const IntervalVector& K, const IntervalVector& W,
                        const IntervalVector& fixed, const IntervalMatrix& E) {
  return inflatedByModel(K, W, fixed, krawczykModel(E));
}

Eigen::MatrixXd krawczykModel(const IntervalMatrix& E) {
  Eigen::MatrixXd m(E.rows, E.cols);
  for (int r = 0; r < E.rows; ++r)
    for (int c = 0; c < E.cols; ++c) m(r, c) = (r == c ? 1.0 : 0.0) - E(r, c).magnitude();
  return m;
}

IntervalVector inflatedByModel(const IntervalVector& K, const IntervalVector& W,
                               const IntervalVector& fixed, const Eigen::MatrixXd& model) {
  const int n = static_cast<int>(W.size());
  Eigen::VectorXd b(n);
  for (int r = 0; r < n; ++r) b[r] = fixed[r].magnitude();
  // The model's off-diagonal entries are <= 0, so it is a nonsingular M-matrix (the magnitudes
  // contract) exactly when it is invertible with a nonnegative inverse.
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(model);
  if (!lu.isInvertible()) return inflated(K, W);
  const Eigen::MatrixXd inverse = lu.inverse();
  if (!inverse.allFinite() || (inverse.array() < 0).any()) return inflated(K, W);
  const Eigen::VectorXd x = inverse * b;
  IntervalVector r(W.size());
  // A tiny positive term keeps a side the model puts at 0 an interval with an interior.
  for (int j = 0; j < n; ++j) r[j] = symmetric(1.25 * x[j] + 1e-300);
  return r;
}

namespace {

constexpr double kFirstRemainderFactor = 1.5;

}  // namespace

IntervalVector atLeastAround(const IntervalVector& R, const IntervalVector& proven) {
  IntervalVector r(R.size());
  for (std::size_t j = 0; j < R.size(); ++j)
    r[j] = symmetric(std::max(R[j].magnitude(), kFirstRemainderFactor * proven[j].magnitude()));
  return r;
}

IntervalVector holdingFixed(const IntervalVector& R, const IntervalVector& fixed) {
  for (std::size_t j = 0; j < R.size(); ++j)
    if (!(R[j].magnitude() > fixed[j].magnitude())) return atLeastAround(R, fixed);
  return R;
}

RotatedHessians hessiansInCompliance(const Robot& robot, int i, const std::array<Interval, 2>& an,
                                     const Interval& L0, const Interval& kappa,
                                     const Eigen::Matrix2d& Q, const Interval& direction) {
  const double area = robot.cables[i].area();
  const double q[2][2] = {{Q(0, 0), Q(0, 1)}, {Q(1, 0), Q(1, 1)}};
  RotatedHessians He = rotatedIrvineHessians(rotatedForceBox(an[0], an[1], q, direction), L0,
                                             kappa / area, robot.weightPerLength(i), q);
  for (auto& o : He)  // from the axial compliance f to kappa = A f
    for (int m = 0; m < 4; ++m) {
      o[m][3] = o[m][3] / area;
      o[3][m] = o[3][m] / area;
    }
  return He;
}

std::array<Interval, 2> residualSecondDerivative(const RotatedHessians& He,
                                                 const std::array<Interval, 2>& geo,
                                                 const Eigen::Matrix2d& Q,
                                                 const std::array<Interval, 4>& vk,
                                                 const std::array<Interval, 4>& vl) {
  std::array<Interval, 2> rho;
  for (int p = 0; p < 2; ++p) {
    Interval e = Interval(0.0);
    for (int m = 0; m < 4; ++m) {
      if (exactlyZero(vk[m])) continue;
      for (int n = 0; n < 4; ++n)
        if (!exactlyZero(vl[n])) e += He[p][m][n] * vk[m] * vl[n];
    }
    rho[p] = e - (Q(0, p) * geo[0] + Q(1, p) * geo[1]);
  }
  return rho;
}

std::vector<Interval> pairSecondDerivatives(const IntervalMatrix& H, const IntervalMatrix& S,
                                            const IntervalMatrix& Fp) {
  const int dof = S.rows, m = S.cols;
  const bool forces = Fp.cols > 0;
  // XX S + XF F' column by column, and XF F' alone for the pair's other order.
  IntervalMatrix HS(dof, m), HF(dof, m);
  for (int x = 0; x < dof; ++x)
    for (int k = 0; k < m; ++k) {
      Interval s(0.0), f(0.0);
      for (int y = 0; y < dof; ++y)
        if (!exactlyZero(S(y, k))) s += H(x, y) * S(y, k);
      if (forces)
        for (int g = 0; g < 2; ++g)
          if (!exactlyZero(Fp(g, k))) f += H(x, dof + g) * Fp(g, k);
      HS(x, k) = s + f;
      HF(x, k) = f;
    }
  // S_k^T (XX S_l + XF F'_l) + S_l^T XF F'_k.
  std::vector<Interval> pairs;
  pairs.reserve(static_cast<std::size_t>(m) * (m + 1) / 2);
  for (int k = 0; k < m; ++k)
    for (int l = k; l < m; ++l) {
      Interval v(0.0);
      for (int x = 0; x < dof; ++x) {
        if (!exactlyZero(S(x, k))) v += S(x, k) * HS(x, l);
        if (forces && !exactlyZero(S(x, l))) v += S(x, l) * HF(x, k);
      }
      pairs.push_back(v);
    }
  return pairs;
}

}  // namespace cdpr
