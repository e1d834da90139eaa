#include "certify/BranchCurve.hpp"

#include "certify/BranchTube.hpp"
#include "certify/PoseCellForms.hpp"

namespace cdpr {

Eigen::MatrixXd branchSecondDerivatives(const SquareSystem& system, const Eigen::VectorXd& u,
                                        const CableParameters& centre, const Eigen::MatrixXd& M,
                                        const std::vector<Interval>& extents,
                                        const Eigen::MatrixXd& Ut,
                                        const Eigen::PartialPivLU<Eigen::MatrixXd>& Hu) {
  const int m = static_cast<int>(M.cols());
  std::vector<Eigen::MatrixXd> bends(m);  // d(H_u Ut + H_p M)/dt_b
  for (int b = 0; b < m; ++b) {
    const double h = 1e-2 * extents[b].magnitude();
    Eigen::MatrixXd rates[2];
    for (int side = 0; side < 2; ++side) {
      const double step = side == 0 ? h : -h;
      const CableParameters q = parametersAtOffsets(centre, step * M.col(b));
      Eigen::VectorXd r;
      Eigen::MatrixXd J, Jp;
      system.linearize(u + step * Ut.col(b), q, r, J, &Jp);
      toComplianceColumns(Jp, q);
      rates[side] = J * Ut + Jp * M;
    }
    bends[b] = (rates[0] - rates[1]) / (2 * h);
  }
  Eigen::MatrixXd second(system.size(), m * (m + 1) / 2);
  for (int a = 0; a < m; ++a)
    for (int b = a; b < m; ++b)
      second.col(static_cast<int>(pairColumn(a, b, m))) = 0.5 * (bends[b].col(a) + bends[a].col(b));
  return -Hu.solve(second);
}

namespace {

// Q^T x / A.
IntervalVector rotatedOverArea(const Eigen::Matrix2d& Q, const std::array<Interval, 2>& x,
                               double area) {
  IntervalVector r = inChordFrame(Q, x[0], x[1]);
  for (Interval& c : r) c = c / area;
  return r;
}

}  // namespace

std::vector<IntervalVector> ElasticStretch::pairs() const {
  const int m = static_cast<int>(K.size());
  std::vector<IntervalVector> out;
  for (int a = 0; a < m; ++a)
    for (int b = a; b < m; ++b) {
      const int col = static_cast<int>(pairColumn(a, b, m));
      const double KL = K[a] * L[b] + K[b] * L[a];
      std::array<Interval, 2> x;
      for (int r = 0; r < 2; ++r)
        x[r] = kappa * L0 * F2.V(r, col) + kappa * (L[a] * F1(r, b) + L[b] * F1(r, a)) +
               L0 * (K[a] * F1(r, b) + K[b] * F1(r, a)) + F[r] * KL;
      x[1] -= 0.5 * weight * (kappa * (2 * L[a] * L[b]) + 2.0 * L0 * KL);
      out.push_back(rotatedOverArea(Q, x, area));
    }
  return out;
}

IntervalVector ElasticStretch::beyondSecondOrder(const std::vector<Interval>& t) const {
  Interval K1(0.0), L1(0.0);
  for (int a = 0; a < K.size(); ++a) {
    K1 += K[a] * t[a];
    L1 += L[a] * t[a];
  }
  const IntervalVector linear = affine(Eigen::VectorXd::Zero(2), F1, t);
  const IntervalVector quadratic = F2.over(t);
  std::array<Interval, 2> x;
  for (int r = 0; r < 2; ++r)
    x[r] = (kappa * L1 + L0 * K1 + K1 * L1) * quadratic[r] + K1 * L1 * linear[r];
  x[1] -= 0.5 * weight * K1 * sqr(L1);
  return rotatedOverArea(Q, x, area);
}

}  // namespace cdpr
