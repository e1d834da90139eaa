#include "certify/BranchTube.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "certify/HansenSengupta.hpp"
#include "certify/Krawczyk.hpp"

namespace cdpr {

std::vector<Interval> tubeCoordinates(const IntervalParameters& P) {
  std::vector<Interval> p(P.L0.begin(), P.L0.end());
  for (const Interval& E : P.E) p.push_back(1.0 / E);
  for (int k = 0; k < offsetCount(P); ++k) p.push_back(offsetAt(P, k));  // as they are
  return p;
}

std::vector<double> coordinatesOf(const CableParameters& p) {
  std::vector<double> c(p.L0);
  for (double E : p.E) c.push_back(1.0 / E);
  return c;
}

CableParameters parametersAtOffsets(const CableParameters& centre, const Eigen::VectorXd& dv) {
  const int n = static_cast<int>(centre.L0.size());
  CableParameters q = centre;
  for (int i = 0; i < n; ++i) {
    q.L0[i] += dv[i];
    q.E[i] = 1.0 / (1.0 / centre.E[i] + dv[n + i]);
  }
  for (int k = 0; 2 * n + k < dv.size(); ++k) offsetAt(q, k) += dv[2 * n + k];
  return q;
}

void toComplianceColumns(Eigen::MatrixXd& Hp, const CableParameters& p) {
  const int n = static_cast<int>(p.E.size());
  for (int i = 0; i < n; ++i) Hp.col(n + i) *= -p.E[i] * p.E[i];
}

void toModulusColumns(IntervalMatrix& Y, const IntervalParameters& Q) {
  const int n = static_cast<int>(Q.E.size());
  for (int i = 0; i < n; ++i) {
    const Interval chain = -sqr(1.0 / Q.E[i]);
    for (int j = 0; j < Y.rows; ++j) Y(j, n + i) = Y(j, n + i) * chain;
  }
}

namespace {
// Corners of the parameter box tried for the first remainder: 2^8 at most.
constexpr int kGuessCornerBits = 8;
}  // namespace

std::vector<Eigen::VectorXd> remainderGuessCorners(const std::vector<Interval>& d, int bits) {
  std::vector<int> wide;
  for (std::size_t k = 0; k < d.size(); ++k)
    if (!(d[k].lo == 0 && d[k].hi == 0)) wide.push_back(static_cast<int>(k));
  const int corners = 1 << std::min<int>(static_cast<int>(wide.size()), bits);
  std::vector<Eigen::VectorXd> out;
  for (int v = 0; v < corners; ++v) {
    Eigen::VectorXd dv = Eigen::VectorXd::Zero(static_cast<int>(d.size()));
    for (std::size_t b = 0; b < wide.size(); ++b) {
      const int k = wide[b];
      const bool up = b < static_cast<std::size_t>(bits) ? (v >> b & 1) : (v + b) & 1;
      dv[k] = up ? d[k].hi : d[k].lo;
    }
    out.push_back(std::move(dv));
  }
  return out;
}

std::vector<Interval> coordinateOffsets(const IntervalParameters& P,
                                        const std::vector<double>& centre,
                                        const IntervalParameters& proven) {
  std::vector<Interval> d = tubeCoordinates(P);
  if (d.size() != centre.size())
    throw std::logic_error("a proof over " + std::to_string(centre.size()) +
                           " parameter coordinates asked about " + std::to_string(d.size()));
  for (std::size_t k = 0; k < d.size(); ++k) d[k] = d[k] - centre[k];
  const int n = static_cast<int>(P.E.size());
  for (int i = 0; i < n; ++i)
    if (proven.E[i].isPoint() && P.E[i].lo == proven.E[i].lo && P.E[i].hi == proven.E[i].hi)
      d[n + i] = Interval(0.0);
  return d;
}

Interval centreCompliance(const IntervalParameters& proven, const std::vector<double>& centre,
                          int cable) {
  const int n = static_cast<int>(proven.E.size());
  return proven.E[cable].isPoint() ? 1.0 / proven.E[cable] : Interval(centre[n + cable]);
}

void toComplianceColumns(IntervalMatrix& Y, const IntervalParameters& P) {
  const int n = static_cast<int>(P.E.size());
  for (int i = 0; i < n; ++i) {
    const Interval chain = -sqr(P.E[i]);
    for (int j = 0; j < Y.rows; ++j) Y(j, n + i) = Y(j, n + i) * chain;
  }
}

std::vector<Interval> BranchTube::offsets(const IntervalParameters& Q) const {
  return coordinateOffsets(Q, center, box);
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

// A + B c for interval matrices and an interval or a point c, accumulated into A.
template <typename Scale>
void addScaled(IntervalMatrix& A, const IntervalMatrix& B, const Scale& c) {
  if (exactlyZero(c)) return;
  if (B.a.size() != A.a.size())
    throw std::logic_error(
        "a tube's derivative along a column its box does not vary was asked for");
  for (std::size_t e = 0; e < A.a.size(); ++e)
    if (!(B.a[e].lo == 0 && B.a[e].hi == 0)) A.a[e] += B.a[e] * c;
}

// The matrix of the Krawczyk operator on the tube over the offsets d: I - C H_u.
// A point box's tube has no derivatives: its I - C H_u holds over its remainder already.
IntervalMatrix contraction(const BranchTube& t, const std::vector<Interval>& d) {
  IntervalMatrix M = t.identityMinusCJ;
  for (std::size_t k = 0; k < t.CDu.size(); ++k) addScaled(M, t.CDu[k], -d[k]);
  for (std::size_t j = 0; j < t.CdHu.size(); ++j) addScaled(M, t.CdHu[j], -t.W[j]);
  return M;
}

// The phases of one tube proof, each on the tube being built: its centre and tangent (point
// quantities), the rigorous quantities at the centre, a first guess of the remainder, the slack
// test of the tangent, then the Krawczyk test on remainders inflated a few times.
class TubeProver {
  // A remainder that did not prove is inflated to kInflation times |K|: K grows more slowly than
  // the remainder (see contract).
  static constexpr double kInflation = 2.5;
  // What a halving of the box leaves of the contraction's part the offsets make (measured, see
  // predictedHalvings), and of a piece's residual.
  static constexpr double kOffsetsPerHalving = 0.67;

 public:
  TubeProver(const SquareSystem& system, const IntervalParameters& P, const Eigen::VectorXd& uTilde,
             const RemainderHint* hint)
      : system_(system), P_(P), N_(system.size()), np_(parameterColumns(P)), hint_(hint) {
    t_.box = P;
    t_.uTilde = uTilde;
  }

  std::optional<BranchTube> prove(TubeFailure* failure) {
    TubeFailure f;
    if (centreAndTangent(f.reason)) {
      if (isPointBox()) {
        if (provePoint(f.reason)) return std::move(t_);
      } else {
        pointEnclosures();
        d_ = t_.offsets(P_);
        guessRemainder();
        if (tangentKeepsCablesPulling(f) && contract(f.reason)) return std::move(t_);
        f.heaviestColumn = heaviestColumn();
        f.halvings = predictedHalvings();
        f.residual = std::move(residual_);
      }
    }
    if (failure) *failure = std::move(f);
    return std::nullopt;
  }

 private:
  // The centre: mid P's lengths, and the compliances of mid P's moduli, as doubles; the model is
  // evaluated there with E = 1 / kappa~ enclosed, or at P's modulus where P holds it at a point
  // (that column then has no offset at all). Everything after it is in the cables' frames:
  // rows R H, unknowns v with u = u~ + T v.
  bool centreAndTangent(std::string& reason) {
    const int n = system_.cableCount();
    mid_ = midpoint(P_);
    t_.center = coordinatesOf(mid_);
    for (int k = 0; k < offsetCount(mid_); ++k) t_.center.push_back(offsetAt(mid_, k));
    Pc_ = pointParameters(mid_);
    for (int i = 0; i < n; ++i)
      if (!P_.E[i].isPoint()) Pc_.E[i] = 1.0 / Interval(t_.center[n + i]);

    t_.frames = CableFrames::at(system_, t_.uTilde, midpoint(Pc_));
    Eigen::VectorXd h;
    Eigen::MatrixXd J, Jp;
    system_.linearize(t_.uTilde, midpoint(Pc_), h, J, &Jp);
    toComplianceColumns(Jp, mid_);
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(t_.frames.R * J * t_.frames.T);
    if (!(lu.rcond() > 1e-15)) {
      reason = "the Jacobian H_u is singular at the box's centre";
      return false;
    }
    t_.C = lu.inverse();
    t_.S = -t_.C * (t_.frames.R * Jp);
    return true;
  }

  bool isPointBox() const { return isPoint(P_); }

  // A point of the parameters: Krawczyk's test with H_u enclosed over the remainder's hull
  // (first derivatives only, evaluated at P itself), the remainder inflated while it does not
  // prove, as on a box.
  bool provePoint(std::string& reason) {
    const Eigen::MatrixXd& T = t_.frames.T;
    const Eigen::MatrixXd CR = t_.C * t_.frames.R;
    const IntervalVector H0 = residualEnclosure(system_, pointBox(t_.uTilde), P_);
    IntervalVector residual(N_, Interval(0.0));
    for (int i = 0; i < N_; ++i)
      for (int j = 0; j < N_; ++j) residual[i] += CR(i, j) * H0[j];
    t_.W.assign(N_, Interval(0.0));
    for (int j = 0; j < N_; ++j) {
      const double r = 2 * residual[j].magnitude() + 1e-13 * (1.0 + std::abs(t_.uTilde[j]));
      t_.W[j] = Interval(-r, r);
    }
    constexpr int kInflations = 3;
    for (int attempt = 0; attempt < kInflations; ++attempt) {
      const IntervalVector hull = t_.enclosure(P_);
      if (!pullsEverywhere(hull)) {
        reason = "the remainder of the solution reaches Fx <= 0";
        return false;
      }
      IntervalMatrix Jp;
      const IntervalMatrix M =
          identityMinus(timesRight(times(CR, jacobianEnclosure(system_, hull, P_, &Jp)), T));
      const IntervalVector K = krawczykImage(negated(residual), M, t_.W);
      bool inside = true;
      for (int i = 0; i < N_; ++i)
        if (!t_.W[i].containsInInterior(K[i])) inside = false;
      if (!inside) {
        inflate(K);
        continue;
      }
      t_.uniqueIn = t_.W;
      t_.W = K;
      t_.identityMinusCJ = M;
      tighten(residual);
      toComplianceColumns(Jp, P_);
      t_.CJp = times(CR, Jp);
      return true;
    }
    reason = "the Krawczyk test does not contract at the point";
    return false;
  }

  // Rigorous point quantities at (u~, p~): I - C H_u, C H_p, the first-order residual of the
  // tangent (zero but for rounding) and C H.
  void pointEnclosures() {
    const Eigen::MatrixXd& T = t_.frames.T;
    const Eigen::MatrixXd& R = t_.frames.R;
    const IntervalVector Ut = pointBox(t_.uTilde);
    IntervalMatrix Jc, Jpc;
    Jc = timesRight(times(R, jacobianEnclosure(system_, Ut, Pc_, &Jpc)), T);
    toComplianceColumns(Jpc, Pc_);
    Jpc = times(R, Jpc);
    t_.identityMinusCJ = times(t_.C, Jc);
    for (int r = 0; r < N_; ++r)
      for (int c = 0; c < N_; ++c)
        t_.identityMinusCJ(r, c) = Interval(r == c ? 1.0 : 0.0) - t_.identityMinusCJ(r, c);
    t_.CJp = times(t_.C, Jpc);
    const IntervalVector H0 = residualEnclosure(system_, Ut, Pc_);
    IntervalMatrix tangentResidual = Jpc;  // H_u S + H_p
    for (int k = 0; k < np_; ++k)
      for (int r = 0; r < N_; ++r)
        for (int c = 0; c < N_; ++c) tangentResidual(r, k) += Jc(r, c) * t_.S(c, k);
    firstOrder_ = times(t_.C, tangentResidual);
    CR_ = t_.C * R;  // a point matrix: C R H0 in one product
    CH0_.assign(N_, Interval());
    for (int i = 0; i < N_; ++i)
      for (int j = 0; j < N_; ++j) CH0_[i] += CR_(i, j) * H0[j];
  }

  // The first remainder: twice the Newton correction C H(u~ + S d, p~ + d) at the corners of the
  // box (point evaluations, so a guess: the proof decides).
  void guessRemainder() {
    Eigen::VectorXd reach = Eigen::VectorXd::Zero(N_);
    for (const Eigen::VectorXd& dv : remainderGuessCorners(d_, kGuessCornerBits)) {
      const CableParameters q = parametersAt(dv);
      Eigen::VectorXd r;
      system_.residual(t_.uTilde + t_.frames.T * (t_.S * dv), q, r);
      reach = reach.cwiseMax((CR_ * r).cwiseAbs());
    }
    const bool hinted = hint_ && static_cast<int>(hint_->residual.size()) == N_;
    const double shrunk = hinted ? std::pow(kOffsetsPerHalving, hint_->halvings) : 0;
    t_.W.assign(N_, Interval(0.0));
    for (int j = 0; j < N_; ++j) {
      double r = 2.0 * reach[j] + 1e-13 * (1.0 + std::abs(t_.uTilde[j]));
      if (hinted) r = std::max(r, kInflation * shrunk * hint_->residual[j]);
      t_.W[j] = Interval(-r, r);
    }
  }

  CableParameters parametersAt(const Eigen::VectorXd& dv) const {
    return parametersAtOffsets(mid_, dv);
  }

  // A tube whose own tangent takes a cable's force to Fx <= 0 on the box cannot hold it: the
  // model (and any claim) ends where a cable stops pulling. Whether the cable does, the caller
  // can tell at the corner where the tangent puts its force lowest.
  bool tangentKeepsCablesPulling(TubeFailure& failure) {
    std::vector<Interval> remainder = t_.W;
    t_.W.assign(N_, Interval(0.0));
    const IntervalVector reachOfTangent = t_.enclosure(P_);
    t_.W = std::move(remainder);
    for (int j : system_.positiveVariables()) {
      if (reachOfTangent[j].lo > 0) continue;
      failure.cable = (j - system_.dof()) / 2;
      failure.reason = "the tube's tangent takes the horizontal force of cable " +
                       std::to_string(failure.cable + 1) + " to 0 on the box";
      const Eigen::RowVectorXd slope = t_.frames.T.row(j) * t_.S;  // dFx_j / d(offsets)
      Eigen::VectorXd dv(np_);
      for (int k = 0; k < np_; ++k) dv[k] = slope[k] > 0 ? d_[k].lo : d_[k].hi;
      failure.lowestCorner = parametersAt(dv);
      return false;
    }
    return true;
  }

  // The second derivatives over the tube's hull, contracted with C along the tangent.
  SecondDerivatives curvature(const IntervalVector& hull) {
    TubeShape shape{t_.uTilde, IntervalVector(N_)};
    for (int j = 0; j < N_; ++j) {
      Interval x = t_.W[j];
      for (int k = 0; k < np_; ++k) x += t_.S(j, k) * d_[k];
      shape.offsets[j] = x;
    }
    SecondDerivatives sd = secondDerivativesInFrames(system_, hull, P_, t_.frames, shape);
    t_.CDu.assign(np_, IntervalMatrix());
    t_.CDp.assign(np_, IntervalMatrix());
    for (int k = 0; k < np_; ++k) {
      if (exactlyZero(d_[k])) continue;  // a column the tube's box does not move (addScaled)
      IntervalMatrix Du = sd.dHu[N_ + k], Dp = sd.dHp[N_ + k];
      for (int j = 0; j < N_; ++j) {
        addScaled(Du, sd.dHu[j], t_.S(j, k));
        addScaled(Dp, sd.dHp[j], t_.S(j, k));
      }
      t_.CDu[k] = times(t_.C, Du);
      t_.CDp[k] = times(t_.C, Dp);
    }
    t_.CdHu.resize(N_);
    for (int j = 0; j < N_; ++j) t_.CdHu[j] = times(t_.C, sd.dHu[j]);
    return sd;
  }

  // How much each tube coordinate's offsets weigh in the Krawczyk test on the first remainder:
  // their second-order terms in the residual and their share of the contraction, relative to
  // the remainder, in the row where they weigh most (0 for a coordinate the box does not move).
  // Cutting the box along the heaviest helps the most.
  std::vector<double> sideWeights() const {
    std::vector<double> weights(np_, 0.0);
    for (int k = 0; k < np_; ++k) {
      if (exactlyZero(d_[k])) continue;
      for (int i = 0; i < N_; ++i) {
        double row = 0;
        for (int m = 0; m < np_; ++m)
          if (!exactlyZero(d_[m])) row += secondOrderTerm(i, k, m).magnitude();
        for (int j = 0; j < N_; ++j)
          row += (t_.CDu[k](i, j) * d_[k]).magnitude() * t_.W[j].magnitude();
        weights[k] = std::max(weights[k], row / t_.W[i].magnitude());
      }
    }
    return weights;
  }

  // The tube coordinate that weighed most in the first Krawczyk test, the side a bisection should
  // halve; -1 when none did (or the test was not reached).
  int heaviestColumn() const {
    const auto heaviest = std::max_element(weights_.begin(), weights_.end());
    return heaviest != weights_.end() && *heaviest > 0
               ? static_cast<int>(heaviest - weights_.begin())
               : -1;
  }

  // The contraction q on a remainder (M, in the remainder's weights) and, in its worst row, the
  // part of it that the offsets make, C D_k d_k summed over the tube coordinates k (their parts
  // partly cancel, so at most q); the rest is the remainder's own.
  struct Contraction {
    double q = INFINITY;
    double alongOffsets = 0;
  };
  Contraction contractionOf(const IntervalMatrix& M) const {
    Contraction c;
    c.q = 0;
    for (int i = 0; i < N_; ++i) {
      double row = 0;
      for (int j = 0; j < N_; ++j) row += M(i, j).magnitude() * t_.W[j].magnitude();
      row /= t_.W[i].magnitude();
      if (row <= c.q) continue;
      c.q = row;
      double along = 0;
      for (int k = 0; k < np_; ++k) {
        if (exactlyZero(d_[k])) continue;
        for (int j = 0; j < N_; ++j)
          along += (t_.CDu[k](i, j) * d_[k]).magnitude() * t_.W[j].magnitude();
      }
      c.alongOffsets = std::min(row, along / t_.W[i].magnitude());
    }
    return c;
  }

  // How many times to halve each tube coordinate for the contraction, at the remainder where it
  // was least, to fall to kProving, where the pieces' tubes prove. A halving cuts the offsets'
  // part by kOffsetsPerHalving (the second derivatives' enclosure narrows with the box too) and
  // the remainder's part by kRemainderPerHalving (the remainder follows the second-order
  // residual); the cuts go to the coordinates in proportion to their weight in the first
  // Krawczyk test (sideWeights), each halving its weight. Empty when q is not clearly above 1
  // (the residual, not the contraction, failed the tube), when the remainder's part weighs more
  // than kOffsetsWeigh allows (the rates were measured where the offsets' part led: elsewhere,
  // on wide moduli ranges, they cut too many pieces), or when one halving is predicted to be
  // enough (a bisection).
  std::vector<int> predictedHalvings() const {
    // Nitrile, E in [0.8 E, E]: q = 1.80 on the whole box (1.53 of it the offsets'), 1.21-1.28
    // on its halves, 0.77-0.83 on the quarters (which fail) and 0.49-0.58 on the eighths (which
    // prove).
    constexpr double kProving = 0.6, kRemainderPerHalving = 0.25;
    constexpr double kClearlyAbove = 1.1, kOffsetsWeigh = 0.6;
    constexpr int kMostHalvings = 4;
    const Contraction& c = leastContraction_;
    if (!(c.q > kClearlyAbove && std::isfinite(c.q)) || c.alongOffsets < kOffsetsWeigh * c.q)
      return {};
    int cuts = 0;
    for (double a = c.alongOffsets, r = c.q - c.alongOffsets; a + r > kProving;
         a *= kOffsetsPerHalving, r *= kRemainderPerHalving)
      if (++cuts == kMostHalvings) break;
    if (cuts < 2) return {};
    std::vector<int> halvings(np_, 0);
    for (int h = 0; h < cuts; ++h) {
      int k = 0;
      for (int j = 1; j < np_; ++j)
        if (weights_[j] / std::ldexp(1.0, halvings[j]) > weights_[k] / std::ldexp(1.0, halvings[k]))
          k = j;
      ++halvings[k];
    }
    return halvings;
  }

  // C G(0, P) = C H(u~ + S d, p~ + d) in row i: value, first order (rounding only), second order.
  Interval tubeResidual(int i) const {
    Interval cg = CH0_[i];
    for (int k = 0; k < np_; ++k) cg += firstOrder_(i, k) * d_[k];
    for (int k = 0; k < np_; ++k) {
      if (exactlyZero(d_[k])) continue;
      for (int m = 0; m < np_; ++m)
        if (!exactlyZero(d_[m])) cg += secondOrderTerm(i, k, m);
    }
    return cg;
  }

  // The second-order term of C G(0, P) in row i along the offsets k and m: the curvature of the
  // tangent, (C d(H_p)/d(direction m) + C d(H_u)/d(direction m) S)_(i, k), times d_k d_m / 2.
  Interval secondOrderTerm(int i, int k, int m) const {
    Interval g = t_.CDp[m](i, k);
    for (int c = 0; c < N_; ++c) g += t_.CDu[m](i, c) * t_.S(c, k);
    return 0.5 * g * (k == m ? sqr(d_[k]) : d_[k] * d_[m]);
  }

  // The Krawczyk test on the remainder, inflated while it does not prove. Each attempt encloses
  // the second derivatives anew, most of a tube's cost. K grows more slowly than the remainder
  // (its second-order part does not grow at all), so a remainder inflated to kInflation times
  // |K| proves in one more attempt where 1.5 times took two or failed (nitrile, E in
  // [0.8 E, E]: 15 tubes where 31 were tried, and the map in half the time).
  bool contract(std::string& reason) {
    const std::string wide = "the Krawczyk test does not contract (the box is too wide)";
    constexpr int kInflations = 3;
    for (int attempt = 0; attempt < kInflations; ++attempt) {
      const IntervalVector hull = t_.enclosure(P_);
      if (!pullsEverywhere(hull)) {
        reason = wide;
        return false;
      }
      const SecondDerivatives sd = curvature(hull);
      ++t_.enclosures;
      const IntervalMatrix M = contraction(t_, d_);
      if (attempt == 0) weights_ = sideWeights();
      // Contraction in the remainder's own weights: once it is lost, a wider remainder (which
      // only widens M) will not bring it back.
      Contraction contraction = contractionOf(M);
      const double q = contraction.q;
      if (q < leastContraction_.q) leastContraction_ = std::move(contraction);
      if (!(q < 1) && attempt > 0) {
        reason = wide;
        return false;
      }
      IntervalVector residual(N_);
      for (int i = 0; i < N_; ++i) {
        residual[i] = tubeResidual(i);
        if (attempt == 0) residual_.push_back(residual[i].magnitude());
      }
      IntervalVector K = image(M, negated(residual));
      bool inside = true;
      for (int i = 0; i < N_; ++i)
        if (!t_.W[i].containsInInterior(K[i])) inside = false;
      if (inside) {
        t_.uniqueIn = t_.W;
        t_.W = K;
        tighten(residual);
        // Only the sensitivities need these: made for proven tubes alone.
        t_.CdHp.resize(N_);
        for (int j = 0; j < N_; ++j) t_.CdHp[j] = times(t_.C, sd.dHp[j]);
        return true;
      }
      inflate(K);
    }
    reason = wide;
    return false;
  }

  // The remainder's image: C H_u's rows solved one after the other (HansenSengupta.hpp) where
  // that proves the remainder, unique in it where C H_u is an H-matrix there; else the Krawczyk
  // image fixed + M W. Tubes tried / cells, before and with the rows: CoGiRo E [0.8 E, E] 39 / 21
  // and 23 / 13, nitrile E and every L0 +-5 mm 73 / 44 and 49 / 32, the IK family 719 / 453 and
  // 565 / 376, a region of 1 cm 85 / 50 and 53 / 34.
  IntervalVector image(const IntervalMatrix& M, const IntervalVector& fixed) const {
    const IntervalMatrix A = identityMinus(M);  // C H_u
    if (const auto rows = solvedRowByRow(A, fixed, t_.W)) {
      bool inside = certainlyHMatrix(A, t_.W);
      for (int i = 0; i < N_ && inside; ++i) inside = t_.W[i].containsInInterior((*rows)[i]);
      if (inside) return *rows;
    }
    return krawczykImage(fixed, M, t_.W);
  }

  // Whether every horizontal force of the hull of unknowns is positive.
  bool pullsEverywhere(const IntervalVector& hull) const {
    for (int j : system_.positiveVariables())
      if (!(hull[j].lo > 0)) return false;
    return true;
  }

  // The remainder after a Krawczyk test that did not prove: kInflation times its image K, at
  // least twice itself.
  void inflate(const IntervalVector& K) {
    for (int i = 0; i < N_; ++i) {
      const double r = std::max(kInflation * K[i].magnitude(), 2.0 * t_.W[i].magnitude());
      t_.W[i] = Interval(-r, r);
    }
  }

  // The Krawczyk operator again on the proven remainder, intersected: each solution of the slice
  // lies in K(W) for any W that holds it. An inflated remainder leaves K wider than the
  // solutions need (the CoGiRo searches took 10 % more boxes at 2.5 |K|); the second
  // derivatives, enclosed over the wider hull, still hold, so this costs no new enclosure.
  // residual is C G(0, P) (tubeResidual), which does not depend on the remainder.
  void tighten(const IntervalVector& residual) {
    constexpr int kTightenings = 2;
    const IntervalVector fixed = negated(residual);
    for (int pass = 0; pass < kTightenings; ++pass) {
      IntervalVector K = krawczykImage(fixed, contraction(t_, d_), t_.W);
      for (int i = 0; i < N_; ++i) K[i] = intersect(t_.W[i], K[i]);
      t_.W = std::move(K);
    }
  }

  const SquareSystem& system_;
  const IntervalParameters& P_;
  const int N_, np_;
  BranchTube t_;
  CableParameters mid_;
  IntervalParameters Pc_;
  IntervalMatrix firstOrder_;
  Eigen::MatrixXd CR_;
  IntervalVector CH0_;
  std::vector<Interval> d_;
  std::vector<double> weights_;
  Contraction leastContraction_;
  const RemainderHint* hint_;
  std::vector<double> residual_;  // |C G(0, P)| on the first remainder
};

}  // namespace

std::optional<BranchTube> proveTube(const SquareSystem& system, const IntervalParameters& P,
                                    const Eigen::VectorXd& uTilde, TubeFailure* failure,
                                    const RemainderHint* hint) {
  return TubeProver(system, P, uTilde, hint).prove(failure);
}

namespace {

// The frame coordinates v of the tube at q: S d(q) + the remainder given.
IntervalVector frameSlice(const BranchTube& t, const IntervalParameters& q,
                          const IntervalVector& remainder) {
  const std::vector<Interval> d = t.offsets(q);
  IntervalVector v(remainder.size());
  for (std::size_t j = 0; j < remainder.size(); ++j) {
    Interval x = remainder[j];
    for (int k = 0; k < t.S.cols(); ++k) x += t.S(static_cast<int>(j), k) * d[k];
    v[j] = x;
  }
  return v;
}

// The inverse of a point 2x2 matrix, enclosed.
std::array<Interval, 4> inverse2(const Eigen::Matrix2d& A) {
  const Interval det = Interval(A(0, 0)) * A(1, 1) - Interval(A(0, 1)) * A(1, 0);
  return {A(1, 1) / det, -A(0, 1) / det, -A(1, 0) / det, A(0, 0) / det};
}

// Whether frame coordinates v (of this tube, at q) lie where the tube's solution is unique:
// v - [S d(q)] within uniqueIn (the exact S d(q) lies in its enclosure).
bool withinUniqueness(const BranchTube& tube, const IntervalParameters& q,
                      const IntervalVector& v) {
  if (tube.uniqueIn.empty()) return false;
  const IntervalVector sd = frameSlice(tube, q, IntervalVector(tube.W.size(), Interval(0.0)));
  for (std::size_t j = 0; j < v.size(); ++j)
    if (!tube.uniqueIn[j].contains(v[j] - sd[j])) return false;
  return true;
}

int poseCount(const BranchTube& t) {
  return static_cast<int>(t.W.size()) - 2 * static_cast<int>(t.frames.Q.size());
}

}  // namespace

bool enclosedWhereUnique(const BranchTube& tube, const BranchTube& other,
                         const IntervalParameters& q) {
  // The other's solution set at q, u = u~o + To vo, in this tube's frame:
  // v = T^-1 (u~o - u~) + (T^-1 To) vo, the product of the two rotations taken first (it is
  // nearly the identity; applied one after the other, each would widen the box it rotates).
  const IntervalVector vo = frameSlice(other, q, other.W);
  const int dof = poseCount(tube);
  IntervalVector v(vo.size());
  for (int j = 0; j < dof; ++j) v[j] = (Interval(other.uTilde[j]) - tube.uTilde[j]) + vo[j];
  for (std::size_t c = 0; c < tube.frames.Q.size(); ++c) {
    const int r = dof + 2 * static_cast<int>(c);
    const std::array<Interval, 4> inv = inverse2(tube.frames.Q[c]);
    const Eigen::Matrix2d& Qo = other.frames.Q[c];
    const Interval x0 = Interval(other.uTilde[r]) - tube.uTilde[r];
    const Interval x1 = Interval(other.uTilde[r + 1]) - tube.uTilde[r + 1];
    for (int i = 0; i < 2; ++i) {
      const Interval& a = inv[2 * i];
      const Interval& b = inv[2 * i + 1];
      v[r + i] = (a * x0 + b * x1) + (a * Qo(0, 0) + b * Qo(1, 0)) * vo[r] +
                 (a * Qo(0, 1) + b * Qo(1, 1)) * vo[r + 1];
    }
  }
  return withinUniqueness(tube, q, v);
}

bool boxWhereUnique(const BranchTube& tube, const IntervalParameters& q, const IntervalVector& U) {
  const int dof = poseCount(tube);
  IntervalVector v(U.size());
  for (int j = 0; j < dof; ++j) v[j] = U[j] - tube.uTilde[j];
  for (std::size_t c = 0; c < tube.frames.Q.size(); ++c) {
    const int r = dof + 2 * static_cast<int>(c);
    const std::array<Interval, 4> inv = inverse2(tube.frames.Q[c]);
    const Interval x0 = U[r] - tube.uTilde[r], x1 = U[r + 1] - tube.uTilde[r + 1];
    v[r] = inv[0] * x0 + inv[1] * x1;
    v[r + 1] = inv[2] * x0 + inv[3] * x1;
  }
  return withinUniqueness(tube, q, v);
}

bool slicesNest(const BranchTube& a, const BranchTube& b, const IntervalParameters& q) {
  return enclosedWhereUnique(a, b, q) || enclosedWhereUnique(b, a, q);
}

bool followsBranch(const BranchTube& inner, const BranchTube& outer) {
  return slicesNest(inner, outer, pointParameters(midpoint(inner.box)));
}

std::optional<IntervalMatrix> sensitivityEnclosure(const BranchTube& t,
                                                   const IntervalParameters& Q) {
  const std::vector<Interval> d = t.offsets(Q);
  const IntervalMatrix M = contraction(t, d);
  IntervalMatrix CHp = t.CJp;
  for (std::size_t k = 0; k < t.CDp.size(); ++k) addScaled(CHp, t.CDp[k], d[k]);
  for (std::size_t j = 0; j < t.CdHp.size(); ++j) addScaled(CHp, t.CdHp[j], t.W[j]);

  auto Y = linearKrawczyk(M, CHp, t.S);
  if (!Y) return std::nullopt;
  // du/dp = T dv/dq, in E columns.
  IntervalMatrix dudp = times(t.frames.T, *Y);
  toModulusColumns(dudp, Q);
  return dudp;
}

}  // namespace cdpr
