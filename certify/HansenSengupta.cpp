#include "certify/HansenSengupta.hpp"

namespace cdpr {

std::optional<IntervalVector> solvedRowByRow(const IntervalMatrix& A, const IntervalVector& fixed,
                                             const IntervalVector& R,
                                             const std::vector<int>& order) {
  for (int r : order)
    if (!certainlyPositive(A(r, r))) return std::nullopt;
  IntervalVector y = R;  // each row's y once solved (within R where it meets R), R before
  IntervalVector K(R.size());
  for (int r : order) {
    Interval k = fixed[r];
    for (int m = 0; m < A.cols; ++m)
      if (m != r) k -= A(r, m) * y[m];
    K[r] = k / A(r, r);
    if (K[r].lo <= R[r].hi && R[r].lo <= K[r].hi) y[r] = intersect(K[r], R[r]);
  }
  return K;
}

std::optional<IntervalVector> solvedRowByRow(const IntervalMatrix& A, const IntervalVector& fixed,
                                             const IntervalVector& R) {
  std::vector<int> order(R.size());
  for (std::size_t r = 0; r < order.size(); ++r) order[r] = static_cast<int>(r);
  return solvedRowByRow(A, fixed, R, order);
}

IntervalVector krawczykImage(const IntervalVector& fixed, const IntervalMatrix& E,
                             const IntervalVector& R) {
  IntervalVector K = fixed;
  for (int r = 0; r < E.rows; ++r)
    for (int m = 0; m < E.cols; ++m) K[r] += E(r, m) * R[m];
  return K;
}

IntervalMatrix identityMinus(const IntervalMatrix& A) {
  IntervalMatrix E(A.rows, A.cols);
  for (int r = 0; r < A.rows; ++r)
    for (int c = 0; c < A.cols; ++c) E(r, c) = Interval(r == c ? 1.0 : 0.0) - A(r, c);
  return E;
}

IntervalVector negated(const IntervalVector& v) {
  IntervalVector m(v.size());
  for (std::size_t j = 0; j < v.size(); ++j) m[j] = -v[j];
  return m;
}

bool certainlyHMatrix(const IntervalMatrix& A, const IntervalVector& R) {
  for (int r = 0; r < A.rows; ++r) {
    Interval s = Interval(A(r, r).lo) * R[r].magnitude();
    for (int m = 0; m < A.cols; ++m)
      if (m != r) s -= Interval(A(r, m).magnitude()) * R[m].magnitude();
    if (!(s.lo > 0)) return false;
  }
  return true;
}

Eigen::MatrixXd comparisonMatrix(const IntervalMatrix& A) {
  Eigen::MatrixXd m(A.rows, A.cols);
  for (int r = 0; r < A.rows; ++r)
    for (int c = 0; c < A.cols; ++c) m(r, c) = r == c ? A(r, c).lo : -A(r, c).magnitude();
  return m;
}

}  // namespace cdpr
