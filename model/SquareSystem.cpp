#include "model/SquareSystem.hpp"

#include <cmath>

#include "model/CableTerms.hpp"
#include "model/Dual.hpp"

namespace cdpr {

SquareSystem::SquareSystem(const Robot& robot, Scaling scaling)
    : robot_(robot), scaling_(scaling), dof_(robot.dof()), cables_(robot.cableCount()) {}

double SquareSystem::columnScale(int j) const {
  const int positions = dof_ == 3 ? 2 : 3;
  if (j < positions) return scaling_.length;
  if (j < dof_) return 1.0;
  return scaling_.force;
}

double SquareSystem::rowScale(int i) const {
  if (i < 2 * cables_) return scaling_.length;
  const int forces = dof_ == 3 ? 2 : 3;
  return i - 2 * cables_ < forces ? scaling_.force : scaling_.force * scaling_.length;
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
  if (dof_ == 3)
    residualImpl<3>(u, p, H);
  else
    residualImpl<6>(u, p, H);
}

void SquareSystem::linearize(const Eigen::VectorXd& u, const CableParameters& p, Eigen::VectorXd& H,
                             Eigen::MatrixXd& Hu, Eigen::MatrixXd* Hp) const {
  if (dof_ == 3)
    linearizeImpl<3>(u, p, H, Hu, Hp);
  else
    linearizeImpl<6>(u, p, H, Hu, Hp);
}

CableHessians SquareSystem::cableHessians(const Eigen::VectorXd& u,
                                          const CableParameters& p) const {
  return dof_ == 3 ? cableHessiansImpl<3>(u, p) : cableHessiansImpl<6>(u, p);
}

template <int Dof>
void SquareSystem::residualImpl(const Eigen::VectorXd& u, const CableParameters& p,
                                Eigen::VectorXd& H) const {
  const int n = cables_;
  H.resize(size());
  double pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = u[j] * columnScale(j);
  const auto placement = placePlatform<Dof>(robot_, pose);
  std::array<double, Dof> wrench = appliedWrench<Dof>(robot_);
  for (int i = 0; i < n; ++i) {
    const double Fx = u[Dof + 2 * i] * scaling_.force, Fz = u[Dof + 2 * i + 1] * scaling_.force;
    const auto t = cableTerms<Dof, double>(robot_, i, placement, Fx, Fz, p.L0[i],
                                           p.E[i] * robot_.cables[i].area());
    H[2 * i] = t.residualX / scaling_.length;
    H[2 * i + 1] = t.residualZ / scaling_.length;
    for (int k = 0; k < Dof; ++k) wrench[k] += t.wrench[k];
  }
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = wrench[k] / rowScale(2 * n + k);
}

template <int Dof>
void SquareSystem::linearizeImpl(const Eigen::VectorXd& u, const CableParameters& p,
                                 Eigen::VectorXd& H, Eigen::MatrixXd& Hu,
                                 Eigen::MatrixXd* Hp) const {
  // Local variables of one cable: pose, Fx, Fz, L0, E.
  constexpr int K = Dof + 4;
  using D = Dual<double, K>;
  const int n = cables_;
  H.resize(size());
  Hu.setZero(size(), size());
  if (Hp) Hp->setZero(size(), 2 * n);
  D pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = D::variable(u[j] * columnScale(j), j);
  const auto placement = placePlatform<Dof>(robot_, pose);
  std::array<double, Dof> wrench = appliedWrench<Dof>(robot_);
  for (int i = 0; i < n; ++i) {
    const int cx = Dof + 2 * i, cz = cx + 1;
    const D Fx = D::variable(u[cx] * scaling_.force, Dof);
    const D Fz = D::variable(u[cz] * scaling_.force, Dof + 1);
    const D L0 = D::variable(p.L0[i], Dof + 2);
    const D E = D::variable(p.E[i], Dof + 3);
    const auto t =
        cableTerms<Dof, D>(robot_, i, placement, Fx, Fz, L0, E * robot_.cables[i].area());

    // Row r of H gets the derivatives of y, local variables mapped to u columns and scaled.
    auto scatter = [&](int r, const D& y, bool accumulate) {
      const double rs = rowScale(r);
      if (accumulate)
        H[r] += y.v / rs;
      else
        H[r] = y.v / rs;
      for (int j = 0; j < Dof; ++j) Hu(r, j) += y.d[j] * columnScale(j) / rs;
      Hu(r, cx) += y.d[Dof] * scaling_.force / rs;
      Hu(r, cz) += y.d[Dof + 1] * scaling_.force / rs;
      if (Hp) {
        (*Hp)(r, i) += y.d[Dof + 2] / rs;
        (*Hp)(r, n + i) += y.d[Dof + 3] / rs;
      }
    };
    scatter(2 * i, t.residualX, false);
    scatter(2 * i + 1, t.residualZ, false);
    if (i == 0)
      for (int k = 0; k < Dof; ++k) H[2 * n + k] = wrench[k] / rowScale(2 * n + k);
    for (int k = 0; k < Dof; ++k) scatter(2 * n + k, t.wrench[k], true);
  }
}

template <int Dof>
CableHessians SquareSystem::cableHessiansImpl(const Eigen::VectorXd& u,
                                              const CableParameters& p) const {
  constexpr int K = Dof + 2;
  using D1 = Dual<double, K>;
  using D2 = Dual<D1, K>;
  auto seed = [](double x, int k) {
    D2 r(D1::variable(x, k));
    r.d[k] = D1(1.0);
    return r;
  };
  const int n = cables_;
  CableHessians h;
  h.dof = Dof;
  h.cables = n;
  h.outputs = Dof + 2;
  h.hessian.resize(static_cast<std::size_t>(n * h.outputs * K * K));
  h.row.resize(n * h.outputs);
  double scale[K];
  for (int j = 0; j < Dof; ++j) scale[j] = columnScale(j);
  scale[Dof] = scale[Dof + 1] = scaling_.force;

  D2 pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = seed(u[j] * scale[j], j);
  const auto placement = placePlatform<Dof>(robot_, pose);
  for (int c = 0; c < n; ++c) {
    const int cx = Dof + 2 * c;
    const D2 Fx = seed(u[cx] * scaling_.force, Dof);
    const D2 Fz = seed(u[cx + 1] * scaling_.force, Dof + 1);
    const auto t = cableTerms<Dof, D2>(robot_, c, placement, Fx, Fz, D2(p.L0[c]),
                                       D2(p.E[c] * robot_.cables[c].area()));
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
