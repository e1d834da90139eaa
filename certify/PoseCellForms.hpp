// What the pose-only proof's two halves share (PoseCell.cpp: the cell's enclosures and
// sensitivities; PoseCellProver.cpp: the proof): interval helpers, a cable's forces in its chord
// frame, and its residual's second derivatives. An internal header of certify/.
#pragma once

#include <Eigen/Core>
#include <array>
#include <vector>

#include "certify/IntervalSystem.hpp"
#include "certify/PoseCell.hpp"

namespace cdpr {

Interval symmetric(double r);

// centre + A d, a point matrix times an interval vector (the point offsets skipped).
IntervalVector affine(const Eigen::VectorXd& centre, const Eigen::MatrixXd& A,
                      const std::vector<Interval>& d);
// v += A w.
void addTimes(IntervalVector& v, const Eigen::MatrixXd& A, const IntervalVector& w);
// v += w.
void addTo(IntervalVector& v, const IntervalVector& w);
// Q^T (x, z): a vector's components in the chord frame Q.
IntervalVector inChordFrame(const Eigen::Matrix2d& Q, const Interval& x, const Interval& z);

// The column of the pair a <= b of m directions in the order (0, 0), (0, 1), ..., (0, m - 1),
// (1, 1), ...
inline std::size_t pairColumn(std::size_t a, std::size_t b, std::size_t m) {
  return a * m - a * (a - 1) / 2 + (b - a);
}

// A cable's rotated forces A + S d + curve(d) + T w + y, and the same in the axes, Q (a, n).
std::array<Interval, 2> rotatedForces(const PoseCell::Cable& c, const std::vector<Interval>& d,
                                      const IntervalVector& w, const IntervalVector& y);
// The range of n / a over the same forces (a the hull of their a, certainly positive; otherwise
// the whole line), enclosed: a side that cannot be proven is left open. The forces' hull loses
// that a and n move together; n - t a over the forces themselves keeps it (but for the curve's
// and the remainder's ranges).
Interval rotatedForceDirection(const PoseCell::Cable& c, const std::vector<Interval>& d,
                               const IntervalVector& w, const IntervalVector& y, const Interval& a);
std::array<Interval, 2> axisForces(const Eigen::Matrix2d& Q, const std::array<Interval, 2>& an);

// The cable's own chord frame at forces F: (1, c)/r and (-c, 1)/r for the mean slope c.
Eigen::Matrix2d chordFrame(const Eigen::Vector2d& F, double w, double L0);

bool insideInterior(const IntervalVector& inner, const IntervalVector& outer);
// The next remainder tried after a Krawczyk image K of W that is not inside W.
IntervalVector inflated(const IntervalVector& K, const IntervalVector& W);
// The same for an image K = fixed + E W: the remainder the linear model predicts to hold,
// 1.25 (I - |E|)^-1 |fixed| (|.| the magnitudes), where I - |E| is a nonsingular M-matrix (its
// inverse nonnegative); the rule above elsewhere. Growing every side by the same factor
// instead makes the sides that E couples strongly (a stiff cable's across-chord force, whose
// column of I - C D holds the along-chord flexibility's ratio to the across one) far wider
// than they need be, and the test then fails on them.
IntervalVector inflated(const IntervalVector& K, const IntervalVector& W,
                        const IntervalVector& fixed, const IntervalMatrix& E);
// The same with the model given: a matrix whose off-diagonal entries are <= 0, the remainder
// 1.25 model^-1 |fixed| where it is a nonsingular M-matrix. For an image K = fixed + E W it is
// I - |E|; for rows solved one by one (y_r = (fixed_r - sum A_rm y_m) / A_rr), the comparison
// matrix of A (comparisonMatrix).
IntervalVector inflatedByModel(const IntervalVector& K, const IntervalVector& W,
                               const IntervalVector& fixed, const Eigen::MatrixXd& model);
// I - |E|, the model of an image fixed + E W.
Eigen::MatrixXd krawczykModel(const IntervalMatrix& E);

// The first remainder tried where an image's fixed part is known before the test: R itself
// when its magnitudes exceed the fixed part's on every side, else each side at least 1.5 times
// the fixed part's (a remainder that cannot hold it fails its test for certain, and the corners'
// guess fell short by 10 to 100 times on CoGiRo's +-2 mm cover).
IntervalVector holdingFixed(const IntervalVector& R, const IntervalVector& fixed);
// R widened where it is narrower than 1.5 times a remainder proven nearby (the cables' tests over
// the pose's remainder start from what the tangent's line proved).
IntervalVector atLeastAround(const IntervalVector& R, const IntervalVector& proven);

// Cable i's rotated Hessians with respect to (a, n, L0, kappa) over its rotated forces an,
// direction an enclosure of n / a over them.
RotatedHessians hessiansInCompliance(const Robot& robot, int i, const std::array<Interval, 2>& an,
                                     const Interval& L0, const Interval& kappa,
                                     const Eigen::Matrix2d& Q, const Interval& direction);

// The second derivative of a cable's residual rho = Q^T (e(a, n, L0, kappa) - (h, v)(X)) along
// two directions: vk, vl of the cable's own arguments; geo the end point's (h, v) along the
// pose's two directions (pairSecondDerivatives of its Hessians). The directions may be intervals
// (along a curve, whose direction changes over the cell).
std::array<Interval, 2> residualSecondDerivative(const RotatedHessians& He,
                                                 const std::array<Interval, 2>& geo,
                                                 const Eigen::Matrix2d& Q,
                                                 const std::array<Interval, 4>& vk,
                                                 const std::array<Interval, 4>& vl);

// A function's second derivative along (S_k, F'_k) and (S_l, F'_l) for every pair k <= l of the
// m columns, in the order (0, 0), (0, 1), ..., (0, m - 1), (1, 1), ...: H its Hessian over
// (X, F) ((dof + 2) square), S (dof x m) and F' (2 x m, or no columns where the function does not
// depend on F); the second derivatives in F are not taken (the wrench and the end point are
// linear in the forces or do not depend on them). H S is formed once, so that each pair costs
// dof products instead of dof^2.
std::vector<Interval> pairSecondDerivatives(const IntervalMatrix& H, const IntervalMatrix& S,
                                            const IntervalMatrix& Fp);

// 1/2 sum_kl v_kl d_k d_l over the wide offsets, from the pairs k <= l (value(a, b) gives v for
// the pair of wide offsets a <= b; a pair k != l stands for both its orders).
template <typename PairValue>
IntervalVector quadraticForm(const std::vector<int>& wide, const std::vector<Interval>& d, int size,
                             PairValue value) {
  IntervalVector total(size, Interval(0.0));
  for (std::size_t a = 0; a < wide.size(); ++a)
    for (std::size_t b = a; b < wide.size(); ++b) {
      const int k = wide[a], l = wide[b];
      const Interval weight = k == l ? 0.5 * sqr(d[k]) : d[k] * d[l];  // both orders of k != l
      const IntervalVector v = value(a, b);
      for (int o = 0; o < size; ++o) total[o] += v[o] * weight;
    }
  return total;
}

}  // namespace cdpr
