// The assembly of H(u; p) and its Jacobians from the cables' terms, templated on the base
// scalar S (double for SquareSystem, an interval type for certification), so that the scaling
// and the layout are written once. Raw arrays: H has size() entries; Hu (size() x size()) and Hp
// (size() x parameterColumns(p), columns L0_1..L0_n then E_1..E_n, then the offsets p has) are
// column-major and zeroed by the caller; u is scaled, the parameters physical.
#pragma once

#include <array>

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
void assembleResidual(const SquareSystem& sys, const S* u, const CableParametersOf<S>& p, S* H) {
  const Robot& robot = sys.robot();
  const int n = sys.cableCount();
  const double Fs = sys.scaling().force, Ls = sys.scaling().length;
  const bool geometry = !p.geometry.empty();
  S pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = u[j] * sys.columnScale(j);
  const auto placement = geometry ? placePlatform<Dof>(pose, centerOfMassWith(robot, p))
                                  : placePlatform<Dof>(robot, pose);
  S wrench[Dof];
  appliedWithLoad<Dof>(robot, loadOf(p), wrench);
  for (int i = 0; i < n; ++i) {
    const S Fx = u[Dof + 2 * i] * Fs, Fz = u[Dof + 2 * i + 1] * Fs;
    const S EA = p.E[i] * robot.cables[i].area();
    const auto t =
        geometry ? cableTerms<Dof, S>(mountingWith(robot, i, p), i, placement, Fx, Fz, p.L0[i], EA)
                 : cableTerms<Dof, S>(robot, i, placement, Fx, Fz, p.L0[i], EA);
    H[2 * i] = t.residualX / Ls;
    H[2 * i + 1] = t.residualZ / Ls;
    for (int k = 0; k < Dof; ++k) wrench[k] = wrench[k] + t.wrench[k];
  }
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = wrench[k] / sys.rowScale(2 * n + k);
}

// The local variables of one cable, in this order: pose, Fx, Fz, L0, E, and when the parameters
// vary the geometry, the cable's mounting (its winch point, its attachment, its density: 7) and
// the centre of mass (3).
constexpr int kMountingEntries = 7;
template <int Dof, bool WithGeometry>
constexpr int kCableLocals = Dof + 4 + (WithGeometry ? kMountingEntries + 3 : 0);

// A cable's mounting as second-order dual locals (for Hessians), first the index of A_x: A (3),
// b (3), then the density's offset, of which w = mu g is linear (dw = g, no second derivative).
template <typename B, int K>
CableMounting<Dual<Dual<B, K>, K>> mountingLocals(const CableMounting<B>& m0, int first,
                                                  double gravity) {
  using D1 = Dual<B, K>;
  using D2 = Dual<D1, K>;
  auto seed = [](const B& x, int k) {
    D2 r(D1::variable(x, k));
    r.d[k] = D1(1.0);
    return r;
  };
  CableMounting<D2> m;
  for (int k = 0; k < 3; ++k) {
    m.A[k] = seed(m0.A[k], first + k);
    m.b[k] = seed(m0.b[k], first + 3 + k);
  }
  m.w = D2(m0.w);
  m.w.v.d[first + 6] = B(gravity);
  m.w.d[first + 6] = D1(gravity);
  return m;
}

// The H_p column of each parameter local of cable i (locals Dof + 2 on) in the layout of p, -1
// for a local whose section p does not vary.
template <int Dof, bool WithGeometry, typename S>
std::array<int, kCableLocals<Dof, WithGeometry> - Dof - 2> parameterLocalColumns(
    const CableParametersOf<S>& p, int i) {
  const int n = static_cast<int>(p.L0.size());
  std::array<int, kCableLocals<Dof, WithGeometry> - Dof - 2> c{};
  c[0] = parameterColumn(CableParameter::L0, i, n);
  c[1] = parameterColumn(CableParameter::E, i, n);
  if constexpr (WithGeometry) {
    const GeometryLayout& g = p.layout;
    for (int k = 0; k < 3; ++k) {
      c[2 + k] = geometryColumn(p, g.winch(i, k));
      c[5 + k] = geometryColumn(p, g.attachment(i, k));
      c[9 + k] = geometryColumn(p, g.centerOfMassEntry(k));
    }
    c[8] = geometryColumn(p, g.density(i));
  }
  return c;
}

// WithGeometry: the geometry's offsets as locals (their H_p columns); without, p's geometry (if
// any) enters as values and H_p gets no geometry columns.
template <int Dof, bool WithGeometry, typename S>
void assembleLinearizationWith(const SquareSystem& sys, const S* u, const CableParametersOf<S>& p,
                               S* H, S* Hu, S* Hp) {
  constexpr int K = kCableLocals<Dof, WithGeometry>;
  constexpr int kMounting = Dof + 4, kCenterOfMass = kMounting + kMountingEntries;
  using D = Dual<S, K>;
  const Robot& robot = sys.robot();
  const int n = sys.cableCount(), N = sys.size();
  const double Fs = sys.scaling().force;
  D pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = D::variable(u[j] * sys.columnScale(j), j);
  PlatformPlacement<D> placement;
  if constexpr (WithGeometry) {
    const Vec3<S> g0 = centerOfMassWith(robot, p);
    Vec3<D> g;
    for (int k = 0; k < 3; ++k) g[k] = D::variable(g0[k], kCenterOfMass + k);
    placement = placePlatform<Dof>(pose, g);
  } else if (!p.geometry.empty()) {
    placement = placePlatform<Dof>(pose, asScalar<D>(centerOfMassWith(robot, p)));
  } else {
    placement = placePlatform<Dof>(robot, pose);
  }
  S applied[Dof];
  appliedWithLoad<Dof>(robot, loadOf(p), applied);
  for (int k = 0; k < Dof; ++k) H[2 * n + k] = applied[k] / sys.rowScale(2 * n + k);
  if (Hp && !p.load.empty()) {  // the load enters the equilibrium rows alone, linearly
    const int r = 2 * n + kVerticalForce<Dof>;
    Hp[r + loadColumn(0, n) * N] = S(-robot.gravity) / sys.rowScale(r);
    for (int k = 0; k < Dof; ++k)
      Hp[2 * n + k + loadColumn(kLoadMass + k, n) * N] = S(1.0) / sys.rowScale(2 * n + k);
  }
  for (int i = 0; i < n; ++i) {
    const int cx = Dof + 2 * i, cz = cx + 1;
    const D Fx = D::variable(u[cx] * Fs, Dof);
    const D Fz = D::variable(u[cz] * Fs, Dof + 1);
    const D L0i = D::variable(p.L0[i], Dof + 2);
    const D EA = D::variable(p.E[i], Dof + 3) * robot.cables[i].area();
    CableTerms<Dof, D> t;
    if constexpr (WithGeometry) {
      const CableMounting<S> m0 = mountingWith(robot, i, p);
      CableMounting<D> m;
      for (int k = 0; k < 3; ++k) {
        m.A[k] = D::variable(m0.A[k], kMounting + k);
        m.b[k] = D::variable(m0.b[k], kMounting + 3 + k);
      }
      // w = mu g: its local is the density's offset.
      m.w = D::variable(m0.w, kMounting + 6);
      m.w.d[kMounting + 6] = S(robot.gravity);
      t = cableTerms<Dof, D>(m, i, placement, Fx, Fz, L0i, EA);
    } else if (!p.geometry.empty()) {
      t = cableTerms<Dof, D>(asScalar<D>(mountingWith(robot, i, p)), i, placement, Fx, Fz, L0i, EA);
    } else {
      t = cableTerms<Dof, D>(robot, i, placement, Fx, Fz, L0i, EA);
    }
    const auto columns = parameterLocalColumns<Dof, WithGeometry>(p, i);

    // Row r gets the derivatives of y: local variables mapped to u columns and scaled (one
    // operation at a time, so that an interval S encloses the scaled derivative).
    auto scatter = [&](int r, const D& y, bool accumulate) {
      const double rs = sys.rowScale(r);
      H[r] = (accumulate ? H[r] : S(0.0)) + y.v / rs;
      for (int j = 0; j < Dof; ++j)
        Hu[r + j * N] = Hu[r + j * N] + y.d[j] * sys.columnScale(j) / rs;
      Hu[r + cx * N] = Hu[r + cx * N] + y.d[Dof] * Fs / rs;
      Hu[r + cz * N] = Hu[r + cz * N] + y.d[Dof + 1] * Fs / rs;
      if (Hp)
        for (std::size_t k = 0; k < columns.size(); ++k) {
          if (columns[k] < 0) continue;
          S& h = Hp[r + columns[k] * N];
          h = h + y.d[Dof + 2 + static_cast<int>(k)] / rs;
        }
    };
    scatter(2 * i, t.residualX, false);
    scatter(2 * i + 1, t.residualZ, false);
    for (int k = 0; k < Dof; ++k) scatter(2 * n + k, t.wrench[k], true);
  }
}

template <int Dof, typename S>
void assembleLinearization(const SquareSystem& sys, const S* u, const CableParametersOf<S>& p, S* H,
                           S* Hu, S* Hp) {
  // The geometry's locals only where its columns of H_p are asked for.
  if (Hp && !p.geometry.empty())
    assembleLinearizationWith<Dof, true>(sys, u, p, H, Hu, Hp);
  else
    assembleLinearizationWith<Dof, false>(sys, u, p, H, Hu, Hp);
}

}  // namespace cdpr
