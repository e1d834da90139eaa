// The assembly of the inverse-kinematics system (InverseKinematicsSystem.hpp) templated on the
// base scalar S (double for the solver, an interval type for the proofs over an IK family), so
// that its equations are written once. Raw arrays, column-major: v and H have 3n entries, J
// (3n x 3n) is zeroed by the caller; `values` holds one closure value per closure entry (the
// entries' own are not read), so that a family's proof can give them as intervals.
#pragma once

#include <vector>

#include "model/CableTerms.hpp"
#include "model/Closure.hpp"
#include "model/Dual.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

// The scale of a closure equation's row: the quantity it fixes, a length or a force.
inline double closureScale(ClosureKind kind, const Scaling& scaling) {
  return kind == ClosureKind::L0 ? scaling.length : scaling.force;
}

template <int Dof, typename S>
void assembleInverseKinematics(const Robot& robot, const Eigen::VectorXd& platformPose,
                               const std::vector<ClosureCondition>& closure, const S* values,
                               const std::vector<double>& E, const Scaling& scaling, const S* v,
                               S* H, S* J) {
  // Local variables of one cable: Fx, Fz, L0. The pose is data here.
  using D = Dual<S, 3>;
  const int n = robot.cableCount(), size = 3 * n;
  const double Fs = scaling.force, Ls = scaling.length;
  constexpr int forceRows = kForceComponents<Dof>;
  D pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = D(S(platformPose[j]));
  const auto placement = placePlatform<Dof>(robot, pose);
  auto wrenchScale = [&](int k) { return k < forceRows ? Fs : Fs * Ls; };
  const auto applied = appliedWrench<Dof>(robot);
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = S(applied[k] / wrenchScale(k));

  // Row r gets y, a function of cable i's (Fx, Fz, L0), divided by the row scale rs.
  auto scatter = [&](int r, int i, const D& y, double rs, bool accumulate) {
    H[r] = accumulate ? H[r] + y.v / rs : y.v / rs;
    if (!J) return;
    J[r + size * (2 * i)] = J[r + size * (2 * i)] + y.d[0] * (Fs / rs);
    J[r + size * (2 * i + 1)] = J[r + size * (2 * i + 1)] + y.d[1] * (Fs / rs);
    J[r + size * (2 * n + i)] = J[r + size * (2 * n + i)] + y.d[2] * (Ls / rs);
  };
  std::vector<std::array<D, 3>> local(n);
  for (int i = 0; i < n; ++i) {
    local[i] = {D::variable(v[2 * i] * Fs, 0), D::variable(v[2 * i + 1] * Fs, 1),
                D::variable(v[2 * n + i] * Ls, 2)};
    const auto& [Fx, Fz, L0] = local[i];
    const auto t =
        cableTerms<Dof, D>(robot, i, placement, Fx, Fz, L0, D(S(E[i] * robot.cables[i].area())));
    scatter(2 * i, i, t.residualX, Ls, false);
    scatter(2 * i + 1, i, t.residualZ, Ls, false);
    for (int k = 0; k < Dof; ++k) scatter(2 * n + k, i, t.wrench[k], wrenchScale(k), true);
  }
  for (std::size_t c = 0; c < closure.size(); ++c) {
    const ClosureCondition& cond = closure[c];
    const int i = cond.cable;
    const auto& [Fx, Fz, L0] = local[i];
    const D q =
        closedQuantity(cond.kind, Fx, Fz, L0, D(S(robot.weightPerLength(i)))) - D(values[c]);
    scatter(2 * n + Dof + static_cast<int>(c), i, q, closureScale(cond.kind, scaling), false);
  }
}

}  // namespace cdpr
