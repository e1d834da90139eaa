#include "certify/IntervalSystem.hpp"

#include "model/SquareSystemAssembly.hpp"

namespace cdpr {

IntervalParameters pointParameters(const CableParameters& p) {
  IntervalParameters b;
  b.L0.assign(p.L0.begin(), p.L0.end());
  b.E.assign(p.E.begin(), p.E.end());
  b.load.assign(p.load.begin(), p.load.end());
  b.geometry.assign(p.geometry.begin(), p.geometry.end());
  b.layout = p.layout;
  return b;
}

bool variesColumn(const IntervalParameters& P, int c) {
  const int n = static_cast<int>(P.L0.size());
  const Interval& x = c < n ? P.L0[c] : c < 2 * n ? P.E[c - n] : offsetAt(P, c - 2 * n);
  return !x.isPoint();
}

bool isPoint(const IntervalParameters& P) {
  for (int c = 0; c < parameterColumns(P); ++c)
    if (variesColumn(P, c)) return false;
  return true;
}

CableParameters midpoint(const IntervalParameters& P) {
  CableParameters p;
  for (const auto& x : P.L0) p.L0.push_back(x.mid());
  for (const auto& x : P.E) p.E.push_back(x.mid());
  for (const auto& x : P.load) p.load.push_back(x.mid());
  for (const auto& x : P.geometry) p.geometry.push_back(x.mid());
  p.layout = P.layout;
  return p;
}

IntervalVector pointBox(const Eigen::VectorXd& u) {
  return IntervalVector(u.data(), u.data() + u.size());
}

Eigen::VectorXd midpoint(const IntervalVector& U) {
  Eigen::VectorXd m(static_cast<int>(U.size()));
  for (std::size_t j = 0; j < U.size(); ++j) m[static_cast<int>(j)] = U[j].mid();
  return m;
}

Eigen::MatrixXd midpoint(const IntervalMatrix& M) {
  Eigen::MatrixXd m(M.rows, M.cols);
  for (int c = 0; c < M.cols; ++c)
    for (int r = 0; r < M.rows; ++r) m(r, c) = M(r, c).mid();
  return m;
}

IntervalVector residualEnclosure(const SquareSystem& system, const IntervalVector& U,
                                 const IntervalParameters& P) {
  IntervalVector H(system.size());
  if (system.dof() == 3)
    assembleResidual<3, Interval>(system, U.data(), P, H.data());
  else
    assembleResidual<6, Interval>(system, U.data(), P, H.data());
  return H;
}

IntervalMatrix jacobianEnclosure(const SquareSystem& system, const IntervalVector& U,
                                 const IntervalParameters& P, IntervalMatrix* Hp) {
  const int N = system.size();
  IntervalMatrix Hu(N, N);
  IntervalVector H(N);
  if (Hp) *Hp = IntervalMatrix(N, parameterColumns(P));
  Interval* hp = Hp ? Hp->a.data() : nullptr;
  if (system.dof() == 3)
    assembleLinearization<3, Interval>(system, U.data(), P, H.data(), Hu.a.data(), hp);
  else
    assembleLinearization<6, Interval>(system, U.data(), P, H.data(), Hu.a.data(), hp);
  return Hu;
}

}  // namespace cdpr
