#include "model/InverseKinematicsSystem.hpp"

#include "model/CableTerms.hpp"
#include "model/Dual.hpp"

namespace cdpr {

InverseKinematicsSystem::InverseKinematicsSystem(const Robot& robot, Eigen::VectorXd pose,
                                                 std::vector<ClosureCondition> closure,
                                                 std::vector<double> E, Scaling scaling)
    : robot_(robot),
      pose_(std::move(pose)),
      closure_(std::move(closure)),
      E_(std::move(E)),
      scaling_(scaling) {}

std::vector<int> InverseKinematicsSystem::positiveVariables() const {
  std::vector<int> idx;
  const int n = robot_.cableCount();
  for (int i = 0; i < n; ++i) idx.push_back(2 * i);
  for (int i = 0; i < n; ++i) idx.push_back(2 * n + i);
  return idx;
}

void InverseKinematicsSystem::residual(const Eigen::VectorXd& v, Eigen::VectorXd& H) const {
  if (robot_.dof() == 3)
    evaluate<3>(v, H, nullptr);
  else
    evaluate<6>(v, H, nullptr);
}

void InverseKinematicsSystem::linearize(const Eigen::VectorXd& v, Eigen::VectorXd& H,
                                        Eigen::MatrixXd& J) const {
  if (robot_.dof() == 3)
    evaluate<3>(v, H, &J);
  else
    evaluate<6>(v, H, &J);
}

template <int Dof>
void InverseKinematicsSystem::evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& H,
                                       Eigen::MatrixXd* J) const {
  // Local variables of one cable: Fx, Fz, L0. The pose is data here.
  using D = Dual<double, 3>;
  const int n = robot_.cableCount();
  const double Fs = scaling_.force, Ls = scaling_.length;
  const int forceRows = kForceComponents<Dof>;
  H.resize(size());
  if (J) J->setZero(size(), size());
  D pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = D(pose_[j]);
  const auto placement = placePlatform<Dof>(robot_, pose);
  auto wrenchScale = [&](int k) { return k < forceRows ? Fs : Fs * Ls; };
  const auto applied = appliedWrench<Dof>(robot_);
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = applied[k] / wrenchScale(k);

  // Row r gets y, a function of cable i's (Fx, Fz, L0), divided by the row scale rs.
  auto scatter = [&](int r, int i, const D& y, double rs, bool accumulate) {
    H[r] = (accumulate ? H[r] : 0.0) + y.v / rs;
    if (!J) return;
    (*J)(r, 2 * i) += y.d[0] * Fs / rs;
    (*J)(r, 2 * i + 1) += y.d[1] * Fs / rs;
    (*J)(r, 2 * n + i) += y.d[2] * Ls / rs;
  };
  std::vector<std::array<D, 3>> local(n);
  for (int i = 0; i < n; ++i) {
    local[i] = {D::variable(v[2 * i] * Fs, 0), D::variable(v[2 * i + 1] * Fs, 1),
                D::variable(v[2 * n + i] * Ls, 2)};
    const auto& [Fx, Fz, L0] = local[i];
    const auto t =
        cableTerms<Dof, D>(robot_, i, placement, Fx, Fz, L0, D(E_[i] * robot_.cables[i].area()));
    scatter(2 * i, i, t.residualX, Ls, false);
    scatter(2 * i + 1, i, t.residualZ, Ls, false);
    for (int k = 0; k < Dof; ++k) scatter(2 * n + k, i, t.wrench[k], wrenchScale(k), true);
  }
  for (std::size_t c = 0; c < closure_.size(); ++c) {
    const auto& cond = closure_[c];
    const int i = cond.cable;
    const auto& [Fx, Fz, L0] = local[i];
    const D q = closedQuantity(cond.kind, Fx, Fz, L0, D(robot_.weightPerLength(i))) - cond.value;
    scatter(2 * n + Dof + static_cast<int>(c), i, q, cond.kind == ClosureKind::L0 ? Ls : Fs, false);
  }
}

}  // namespace cdpr
