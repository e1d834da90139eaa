// The assembly of H(u; p) and its Jacobians from the cables' terms, templated on the base
// scalar S (double for SquareSystem, an interval type for certification), so that the scaling
// and the layout are written once. Raw arrays: H has size() entries; Hu (size() x size()) and Hp
// (size() x parameterColumns(p), columns L0_1..L0_n then E_1..E_n, then the load's when there is
// one) are column-major and zeroed by the caller; u is scaled, L0 [m] and E [Pa] are per cable,
// load is null or CableParametersOf::load.
#pragma once

#include "model/CableTerms.hpp"
#include "model/Dual.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

// The applied wrench at G (the robot's weight and external wrench) with a load beyond them.
template <int Dof, typename S>
void appliedWithLoad(const Robot& robot, const S* load, S* wrench) {
  const auto applied = appliedWrench<Dof>(robot);
  for (int k = 0; k < Dof; ++k) wrench[k] = S(applied[k]);
  if (!load) return;
  constexpr int vertical = kVerticalForce<Dof>;
  wrench[vertical] = wrench[vertical] - load[0] * robot.gravity;
  for (int k = 0; k < Dof; ++k) wrench[k] = wrench[k] + load[kLoadMass + k];
}

template <int Dof, typename S>
void assembleResidual(const SquareSystem& sys, const S* u, const S* L0, const S* E, const S* load,
                      S* H) {
  const Robot& robot = sys.robot();
  const int n = sys.cableCount();
  const double Fs = sys.scaling().force, Ls = sys.scaling().length;
  S pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = u[j] * sys.columnScale(j);
  const auto placement = placePlatform<Dof>(robot, pose);
  S wrench[Dof];
  appliedWithLoad<Dof>(robot, load, wrench);
  for (int i = 0; i < n; ++i) {
    const S Fx = u[Dof + 2 * i] * Fs, Fz = u[Dof + 2 * i + 1] * Fs;
    const auto t =
        cableTerms<Dof, S>(robot, i, placement, Fx, Fz, L0[i], E[i] * robot.cables[i].area());
    H[2 * i] = t.residualX / Ls;
    H[2 * i + 1] = t.residualZ / Ls;
    for (int k = 0; k < Dof; ++k) wrench[k] = wrench[k] + t.wrench[k];
  }
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = wrench[k] / sys.rowScale(2 * n + k);
}

template <int Dof, typename S>
void assembleLinearization(const SquareSystem& sys, const S* u, const S* L0, const S* E,
                           const S* load, S* H, S* Hu, S* Hp) {
  // Local variables of one cable: pose, Fx, Fz, L0, E.
  constexpr int K = Dof + 4;
  using D = Dual<S, K>;
  const Robot& robot = sys.robot();
  const int n = sys.cableCount(), N = sys.size();
  const double Fs = sys.scaling().force;
  D pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = D::variable(u[j] * sys.columnScale(j), j);
  const auto placement = placePlatform<Dof>(robot, pose);
  S applied[Dof];
  appliedWithLoad<Dof>(robot, load, applied);
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = applied[k] / sys.rowScale(2 * n + k);
  if (Hp && load) {  // the load enters the equilibrium rows alone, linearly
    const int r = 2 * n + kVerticalForce<Dof>;
    Hp[r + loadColumn(0, n) * N] = S(-robot.gravity) / sys.rowScale(r);
    for (int k = 0; k < Dof; ++k)
      Hp[2 * n + k + loadColumn(kLoadMass + k, n) * N] = S(1.0) / sys.rowScale(2 * n + k);
  }
  for (int i = 0; i < n; ++i) {
    const int cx = Dof + 2 * i, cz = cx + 1;
    const D Fx = D::variable(u[cx] * Fs, Dof);
    const D Fz = D::variable(u[cz] * Fs, Dof + 1);
    const D L0i = D::variable(L0[i], Dof + 2);
    const D Ei = D::variable(E[i], Dof + 3);
    const auto t =
        cableTerms<Dof, D>(robot, i, placement, Fx, Fz, L0i, Ei * robot.cables[i].area());

    // Row r gets the derivatives of y: local variables mapped to u columns and scaled (one
    // operation at a time, so that an interval S encloses the scaled derivative).
    auto scatter = [&](int r, const D& y, bool accumulate) {
      const double rs = sys.rowScale(r);
      H[r] = (accumulate ? H[r] : S(0.0)) + y.v / rs;
      for (int j = 0; j < Dof; ++j)
        Hu[r + j * N] = Hu[r + j * N] + y.d[j] * sys.columnScale(j) / rs;
      Hu[r + cx * N] = Hu[r + cx * N] + y.d[Dof] * Fs / rs;
      Hu[r + cz * N] = Hu[r + cz * N] + y.d[Dof + 1] * Fs / rs;
      if (Hp) {
        Hp[r + i * N] = Hp[r + i * N] + y.d[Dof + 2] / rs;
        Hp[r + (n + i) * N] = Hp[r + (n + i) * N] + y.d[Dof + 3] / rs;
      }
    };
    scatter(2 * i, t.residualX, false);
    scatter(2 * i + 1, t.residualZ, false);
    for (int k = 0; k < Dof; ++k) scatter(2 * n + k, t.wrench[k], true);
  }
}

}  // namespace cdpr
