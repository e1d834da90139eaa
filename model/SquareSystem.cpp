#include "model/SquareSystem.hpp"

#include <cmath>

#include "model/CableTerms.hpp"
#include "model/Dual.hpp"
#include "model/SquareSystemAssembly.hpp"

namespace cdpr {

SquareSystem::SquareSystem(const Robot& robot, Scaling scaling)
    : robot_(robot), scaling_(scaling), dof_(robot.dof()), cables_(robot.cableCount()) {}

double SquareSystem::columnScale(int j) const {
  if (j < robot_.positionCount()) return scaling_.length;
  if (j < dof_) return 1.0;
  return scaling_.force;
}

double SquareSystem::rowScale(int i) const {
  if (i < 2 * cables_) return scaling_.length;
  return i - 2 * cables_ < robot_.positionCount() ? scaling_.force
                                                  : scaling_.force * scaling_.length;
}

Eigen::VectorXd SquareSystem::toScaled(const Configuration& c) const {
  Eigen::VectorXd u(size());
  for (int j = 0; j < dof_; ++j) u[j] = c.pose[j] / columnScale(j);
  for (int i = 0; i < cables_; ++i) {
    u[dof_ + 2 * i] = c.forces(i, 0) / scaling_.force;
    u[dof_ + 2 * i + 1] = c.forces(i, 1) / scaling_.force;
  }
  return u;
}

Configuration SquareSystem::fromScaled(const Eigen::VectorXd& u) const {
  Configuration c;
  c.pose.resize(dof_);
  c.forces.resize(cables_, 2);
  for (int j = 0; j < dof_; ++j) c.pose[j] = u[j] * columnScale(j);
  for (int i = 0; i < cables_; ++i) {
    c.forces(i, 0) = u[dof_ + 2 * i] * scaling_.force;
    c.forces(i, 1) = u[dof_ + 2 * i + 1] * scaling_.force;
  }
  return c;
}

std::vector<int> SquareSystem::positiveVariables() const {
  std::vector<int> idx;
  for (int i = 0; i < cables_; ++i) idx.push_back(dof_ + 2 * i);
  return idx;
}

void SquareSystem::residual(const Eigen::VectorXd& u, const CableParameters& p,
                            Eigen::VectorXd& H) const {
  H.resize(size());
  auto assemble = dof_ == 3 ? assembleResidual<3, double> : assembleResidual<6, double>;
  assemble(*this, u.data(), p, H.data());
}

void SquareSystem::linearize(const Eigen::VectorXd& u, const CableParameters& p, Eigen::VectorXd& H,
                             Eigen::MatrixXd& Hu, Eigen::MatrixXd* Hp) const {
  H.resize(size());
  Hu.setZero(size(), size());
  if (Hp) Hp->setZero(size(), parameterColumns(p));
  auto assemble = dof_ == 3 ? assembleLinearization<3, double> : assembleLinearization<6, double>;
  assemble(*this, u.data(), p, H.data(), Hu.data(), Hp ? Hp->data() : nullptr);
}

Eigen::VectorXd SquareSystem::parameterDerivative(const Eigen::VectorXd& u,
                                                  const CableParameters& p,
                                                  const Eigen::VectorXd& dp) const {
  // H(u; p + t dp) in one-direction duals: its derivative at t = 0.
  using D = Dual<double, 1>;
  const int n = cables_;
  auto along = [](double x, double d) {
    D r(x);
    r.d[0] = d;
    return r;
  };
  CableParametersOf<D> q;
  q.layout = p.layout;
  for (int i = 0; i < n; ++i) {
    q.L0.push_back(along(p.L0[i], dp[i]));
    q.E.push_back(along(p.E[i], dp[n + i]));
  }
  for (int k = 0; k < offsetCount(p); ++k) {
    (k < static_cast<int>(p.load.size()) ? q.load : q.geometry)
        .push_back(along(offsetAt(p, k), dp[2 * n + k]));
  }
  std::vector<D> U(u.data(), u.data() + u.size()), H(static_cast<std::size_t>(size()));
  if (dof_ == 3)
    assembleResidual<3, D>(*this, U.data(), q, H.data());
  else
    assembleResidual<6, D>(*this, U.data(), q, H.data());
  Eigen::VectorXd r(size());
  for (int j = 0; j < size(); ++j) r[j] = H[static_cast<std::size_t>(j)].d[0];
  return r;
}

CableHessians SquareSystem::cableHessians(const Eigen::VectorXd& u, const CableParameters& p,
                                          bool withParameters) const {
  const bool geometry = !p.geometry.empty();
  if (dof_ == 3) {
    if (!withParameters) return cableHessiansImpl<3, 5, false>(u, p);
    return geometry ? cableHessiansImpl<3, kCableLocals<3, true>, true>(u, p)
                    : cableHessiansImpl<3, kCableLocals<3, false>, false>(u, p);
  }
  if (!withParameters) return cableHessiansImpl<6, 8, false>(u, p);
  return geometry ? cableHessiansImpl<6, kCableLocals<6, true>, true>(u, p)
                  : cableHessiansImpl<6, kCableLocals<6, false>, false>(u, p);
}

template <int Dof, int K, bool WithGeometry>
CableHessians SquareSystem::cableHessiansImpl(const Eigen::VectorXd& u,
                                              const CableParameters& p) const {
  using D1 = Dual<double, K>;
  using D2 = Dual<D1, K>;
  constexpr bool withParameters = K > Dof + 2;
  constexpr int kMounting = Dof + 4, kCenterOfMass = kMounting + kMountingEntries;
  auto seed = [](double x, int k) {
    D2 r(D1::variable(x, k));
    r.d[k] = D1(1.0);
    return r;
  };
  const int n = cables_;
  const bool geometry = !p.geometry.empty();
  CableHessians h;
  h.dof = Dof;
  h.cables = n;
  h.outputs = Dof + 2;
  h.locals = K;
  h.hessian.resize(static_cast<std::size_t>(n * h.outputs * K * K));
  h.row.resize(n * h.outputs);
  double scale[K];
  for (int j = 0; j < K; ++j) scale[j] = 1.0;
  for (int j = 0; j < Dof; ++j) scale[j] = columnScale(j);
  scale[Dof] = scale[Dof + 1] = scaling_.force;

  D2 pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = seed(u[j] * scale[j], j);
  PlatformPlacement<D2> placement;
  if (geometry) {
    const Vec3<double> g0 = centerOfMassWith(robot_, p);
    Vec3<D2> g;
    for (int k = 0; k < 3; ++k) g[k] = WithGeometry ? seed(g0[k], kCenterOfMass + k) : D2(g0[k]);
    placement = placePlatform<Dof>(pose, g);
  } else {
    placement = placePlatform<Dof>(robot_, pose);
  }
  for (int c = 0; c < n; ++c) {
    const int cx = Dof + 2 * c;
    const D2 Fx = seed(u[cx] * scaling_.force, Dof);
    const D2 Fz = seed(u[cx + 1] * scaling_.force, Dof + 1);
    D2 L0(p.L0[c]), E(p.E[c]);
    if constexpr (withParameters) {
      L0 = seed(p.L0[c], Dof + 2);
      E = seed(p.E[c], Dof + 3);
      const auto columns = parameterLocalColumns<Dof, WithGeometry>(p, c);
      h.parameterColumn.insert(h.parameterColumn.end(), columns.begin(), columns.end());
    }
    const D2 EA = E * robot_.cables[c].area();
    CableTerms<Dof, D2> t;
    if (geometry) {
      const CableMounting<double> m0 = mountingWith(robot_, c, p);
      if constexpr (WithGeometry)
        t = cableTerms<Dof, D2>(mountingLocals<double, K>(m0, kMounting, robot_.gravity), c,
                                placement, Fx, Fz, L0, EA);
      else
        t = cableTerms<Dof, D2>(asScalar<D2>(m0), c, placement, Fx, Fz, L0, EA);
    } else {
      t = cableTerms<Dof, D2>(robot_, c, placement, Fx, Fz, L0, EA);
    }
    for (int o = 0; o < h.outputs; ++o) {
      const D2& y = o == 0 ? t.residualX : o == 1 ? t.residualZ : t.wrench[o - 2];
      const int e = c * h.outputs + o;
      h.row[e] = o < 2 ? 2 * c + o : 2 * n + o - 2;
      const double rs = rowScale(h.row[e]);
      double* block = &h.hessian[static_cast<std::size_t>(e * K * K)];
      for (int j = 0; j < K; ++j)
        for (int k = 0; k < K; ++k) block[j * K + k] = y.d[j].d[k] * scale[j] * scale[k] / rs;
    }
  }
  return h;
}

}  // namespace cdpr
