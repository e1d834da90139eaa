#include "certify/ForceDirections.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>

#include "certify/BranchTube.hpp"

namespace cdpr {

double ForceDirections::reach(int a) const { return V.col(a).cwiseAbs().sum(); }

std::optional<CableParameters> ForceDirections::at(const Eigen::VectorXd& s,
                                                   const Eigen::VectorXd& d) const {
  const Eigen::MatrixXd Vt = V.leftCols(thin);
  const CableParameters p =
      parametersAtOffsets(box.centre, perHalf * (Vt * s + d - Vt * (Vt.transpose() * d)));
  for (std::size_t i = 0; i < p.L0.size(); ++i)
    if (!box.hull.L0[i].contains(p.L0[i])) return std::nullopt;
  return p;
}

ForceDirections forceDirections(const SquareSystem& system, const IntervalParameters& P,
                                const Eigen::VectorXd& u) {
  ForceDirections f;
  f.box = axisCell(P);
  const CableParameters& p = f.box.centre;
  Eigen::VectorXd H;
  Eigen::MatrixXd Hu, Hp;
  system.linearize(u, p, H, Hu, &Hp);
  toComplianceColumns(Hp, p);
  const int dof = system.dof(), n = system.cableCount();
  const int m = static_cast<int>(f.box.extents.size());
  Eigen::VectorXd half(m);
  for (int a = 0; a < m; ++a) half[a] = f.box.extents[a].magnitude();
  f.perHalf = f.box.directions * half.asDiagonal();
  Eigen::MatrixXd rates = -Hu.lu().solve(Hp.leftCols(2 * n)).bottomRows(2 * n) * f.perHalf;
  for (int i = 0; i < n; ++i) rates.middleRows(2 * i, 2) /= u.segment(dof + 2 * i, 2).norm();
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(rates, Eigen::ComputeFullV);
  f.V = svd.matrixV();
  f.rates = svd.singularValues();
  while (f.thin < m && f.rates[f.thin] > f.rates[0] / 3) ++f.thin;
  return f;
}

ParameterCell sliceOf(const ForceDirections& f, const std::vector<Interval>& S) {
  const int m = static_cast<int>(f.V.rows()), k = f.thin;
  const Eigen::MatrixXd Vt = f.V.leftCols(k);
  Eigen::MatrixXd shape(m, k + m);
  shape << Vt, Eigen::MatrixXd::Identity(m, m) - Vt * Vt.transpose();
  // Centred on the slice's middle (the projection off the thin directions does not move it).
  Eigen::VectorXd middle(k);
  std::vector<Interval> T;
  for (int a = 0; a < k; ++a) {
    middle[a] = S[a].mid();
    T.push_back(S[a] - middle[a]);
  }
  for (int a = 0; a < m; ++a) T.push_back(Interval(-1.0, 1.0));
  return parallelotopeCell(f.box.hull, parametersAtOffsets(f.box.centre, f.perHalf * (Vt * middle)),
                           f.perHalf * shape, T);
}

}  // namespace cdpr
