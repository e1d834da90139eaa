#include "certify/PreconditionedJacobian.hpp"

#include "model/CableTerms.hpp"
#include "model/Dual.hpp"
#include "model/SquareSystemAssembly.hpp"

namespace cdpr {

namespace {

// Pieces of a force box per side, by its relative width: the interval second derivatives of a
// cable overestimate in proportion to the box, so a wide box is cut finer. The tubes cut along
// each cable's own axes (kWidePieces on the longer one, secondDerivativesInFrames; nitrile: 16
// cells cover the box, against 61 with 3 x 3 pieces in (Fx, Fz) and 24 with 6 x 6); the box
// hull of the plain Krawczyk test uses a grid in (Fx, Fz) (piecesFor).
constexpr double kNarrowBox = 1e-6, kWideBox = 1e-2;
constexpr int kWidePieces = 8;

int piecesFor(const Interval& Fx, const Interval& Fz) {
  const double width = std::max(Fx.width() / Fx.magnitude(), Fz.width() / Fz.magnitude());
  return width < kNarrowBox ? 1 : width < kWideBox ? 3 : 6;
}

// Piece a of `pieces` equal parts of x, rounded outward (the pieces cover x).
Interval piece(const Interval& x, int a, int pieces) {
  const double step = (x.hi - x.lo) / pieces;
  const double lo = a == 0 ? x.lo : roundDown(x.lo + a * step);
  const double hi = a == pieces - 1 ? x.hi : roundUp(x.lo + (a + 1) * step);
  return {lo, hi};
}

void hullInto(Interval& a, const Interval& b) { a = hull(a, b); }
template <typename T, int K>
void hullInto(Dual<T, K>& a, const Dual<T, K>& b) {
  hullInto(a.v, b.v);
  for (int k = 0; k < K; ++k) hullInto(a.d[k], b.d[k]);
}

// Hessians of a cable's two rotated outputs (rows Q^T (x, z)) in its frame's locals: the rotated
// forces a, n (F = Q (a, n)), L0 [m], the compliance f = 1/EA [1/N] and the weight per length w
// [N/m]; [output][m][q].
constexpr int kFrameLocals = 5;
using CableHessiansInFrame =
    std::array<std::array<std::array<Interval, kFrameLocals>, kFrameLocals>, 2>;

// Over a force box. With the cable's weight exact, from the mean forms (rotatedIrvineHessians;
// no entry in w). With a weight that varies over the box, which the mean forms do not take,
// from the exact formulas in plain second-order interval duals: valid at any width, looser.
CableHessiansInFrame cableHessiansInFrame(const Interval& Fx, const Interval& Fz,
                                          const Interval& L0, const Interval& f, const Interval& w,
                                          const double Q[2][2]) {
  CableHessiansInFrame h{};
  if (w.isPoint()) {
    const RotatedHessians r = rotatedIrvineHessians(axisForceBox(Fx, Fz, Q), L0, f, w.lo, Q);
    for (int o = 0; o < 2; ++o)
      for (int m = 0; m < 4; ++m)
        for (int q = 0; q < 4; ++q) h[o][m][q] = r[o][m][q];
    return h;
  }
  if (!certainlyPositive(Fx)) {
    for (auto& o : h)
      for (auto& row : o) row.fill(Interval::entire());
    return h;
  }
  using D1 = Dual<Interval, kFrameLocals>;
  using D2 = Dual<D1, kFrameLocals>;
  auto linear = [](const Interval& x, double da, double dn) {
    D2 r(D1{x});
    r.v.d[0] = Interval(da);
    r.v.d[1] = Interval(dn);
    r.d[0] = D1(da);
    r.d[1] = D1(dn);
    return r;
  };
  auto seed = [](const Interval& x, int k) {
    D2 r(D1::variable(x, k));
    r.d[k] = D1(1.0);
    return r;
  };
  const CableEndPoint<D2> e =
      irvineEndPoint(linear(Fx, Q[0][0], Q[0][1]), linear(Fz, Q[1][0], Q[1][1]), seed(L0, 2),
                     D2(1.0) / seed(f, 3), seed(w, 4));
  for (int o = 0; o < 2; ++o) {
    const D2 y = e.x * Q[0][o] + e.z * Q[1][o];
    for (int m = 0; m < kFrameLocals; ++m)
      for (int q = 0; q < kFrameLocals; ++q) h[o][m][q] = y.d[m].d[q];
  }
  return h;
}

template <int Dof, bool WithGeometry>
SecondDerivatives second(const SquareSystem& sys, const IntervalVector& U,
                         const IntervalParameters& P, bool withIrvine) {
  // Local variables of one cable, physical units: pose, Fx, Fz, L0, E (and the geometry's).
  constexpr int K = kCableLocals<Dof, WithGeometry>;
  constexpr int kMounting = Dof + 4, kCenterOfMass = kMounting + kMountingEntries;
  using D1 = Dual<Interval, K>;
  using D2 = Dual<D1, K>;
  const Robot& robot = sys.robot();
  const int n = sys.cableCount(), N = sys.size(), np = parameterColumns(P), V = N + np;
  const double Fs = sys.scaling().force;

  SecondDerivatives s;
  s.dHu.assign(V, IntervalMatrix(N, N));
  s.dHp.assign(V, IntervalMatrix(N, np));

  auto seed = [](const Interval& x, int k) {
    D2 r(D1::variable(x, k));
    r.d[k] = D1(1.0);
    return r;
  };
  D2 pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = seed(U[j] * sys.columnScale(j), j);
  PlatformPlacement<D2> placement;
  if constexpr (WithGeometry) {
    const Vec3<Interval> g0 = centerOfMassWith(robot, P);
    Vec3<D2> g;
    for (int k = 0; k < 3; ++k) g[k] = seed(g0[k], kCenterOfMass + k);
    placement = placePlatform<Dof>(pose, g);
  } else {
    placement = placePlatform<Dof>(robot, pose);
  }

  for (int i = 0; i < n; ++i) {
    const int cx = Dof + 2 * i, cz = cx + 1;
    const D2 L0 = seed(P.L0[i], Dof + 2), E = seed(P.E[i], Dof + 3);
    // The mounting: the robot's own (doubles), or varied by the box (seeded locals).
    auto mounting = [&] {
      if constexpr (WithGeometry) {
        return mountingLocals<Interval, K>(mountingWith(robot, i, P), kMounting, robot.gravity);
      } else {
        return robotMounting(robot, i);
      }
    }();
    // The force box in pieces, the hull of their enclosures: the interval second derivatives
    // overestimate in proportion to the box, and the forces are what the box is widest in.
    // (The geometry and the wrenches are bilinear in the forces: one piece serves them.)
    const Interval FxBox = U[cx] * Fs, FzBox = U[cz] * Fs;
    const int pieces = withIrvine ? piecesFor(FxBox, FzBox) : 1;
    CableTerms<Dof, D2> t;
    for (int a = 0; a < pieces; ++a)
      for (int b = 0; b < pieces; ++b) {
        const D2 Fx = seed(piece(FxBox, a, pieces), Dof),
                 Fz = seed(piece(FzBox, b, pieces), Dof + 1);
        const auto tp = withIrvine ? cableTerms<Dof, D2>(mounting, i, placement, Fx, Fz, L0,
                                                         E * robot.cables[i].area())
                                   : cableTermsAround<Dof, D2>(mounting, i, placement, Fx, Fz,
                                                               {D2(0.0), D2(0.0)});
        if (a == 0 && b == 0) {
          t = tp;
          continue;
        }
        hullInto(t.residualX, tp.residualX);
        hullInto(t.residualZ, tp.residualZ);
        for (int k = 0; k < Dof; ++k) hullInto(t.wrench[k], tp.wrench[k]);
      }

    // Column of each local unknown and its scale; global index and scale of each local variable
    // (the parameters' in physical units, after the N unknowns).
    const auto columns = parameterLocalColumns<Dof, WithGeometry>(P, i);
    int column[Dof + 2], global[K];
    double scale[K];
    for (int j = 0; j < Dof; ++j) {
      column[j] = global[j] = j;
      scale[j] = sys.columnScale(j);
    }
    column[Dof] = global[Dof] = cx;
    column[Dof + 1] = global[Dof + 1] = cz;
    scale[Dof] = scale[Dof + 1] = Fs;
    for (int k = Dof + 2; k < K; ++k) {
      global[k] = columns[k - Dof - 2] < 0 ? -1 : N + columns[k - Dof - 2];
      scale[k] = 1.0;
    }

    auto add = [&](int r, const D2& y) {
      const double rs = sys.rowScale(r);
      for (int v = 0; v < K; ++v) {
        if (global[v] < 0) continue;  // a local p does not vary
        for (int c = 0; c < Dof + 2; ++c)
          s.dHu[global[v]](r, column[c]) += y.d[c].d[v] * (scale[c] * scale[v] / rs);
        for (int k = Dof + 2; k < K; ++k)
          if (columns[k - Dof - 2] >= 0)
            s.dHp[global[v]](r, columns[k - Dof - 2]) += y.d[k].d[v] * (scale[v] / rs);
      }
    };
    add(2 * i, t.residualX);
    add(2 * i + 1, t.residualZ);
    for (int k = 0; k < Dof; ++k) add(2 * n + k, t.wrench[k]);
  }
  return s;
}

}  // namespace

SecondDerivatives secondDerivatives(const SquareSystem& system, const IntervalVector& U,
                                    const IntervalParameters& P, bool withIrvine) {
  if (!P.geometry.empty())
    return system.dof() == 3 ? second<3, true>(system, U, P, withIrvine)
                             : second<6, true>(system, U, P, withIrvine);
  return system.dof() == 3 ? second<3, false>(system, U, P, withIrvine)
                           : second<6, false>(system, U, P, withIrvine);
}

IntervalMatrix timesRight(const IntervalMatrix& A, const Eigen::MatrixXd& T) {
  IntervalMatrix R(A.rows, static_cast<int>(T.cols()));
  for (int j = 0; j < R.cols; ++j)
    for (int l = 0; l < A.cols; ++l) {
      if (T(l, j) == 0) continue;
      for (int i = 0; i < A.rows; ++i) {
        const Interval& a = A(i, l);
        if (!(a.lo == 0 && a.hi == 0)) R(i, j) += a * T(l, j);
      }
    }
  return R;
}

SecondDerivatives secondDerivativesInFrames(const SquareSystem& sys, const IntervalVector& U,
                                            const IntervalParameters& P, const CableFrames& frames,
                                            const TubeShape& shape) {
  const int n = sys.cableCount(), N = sys.size(), dof = sys.dof(), np = parameterColumns(P),
            V = N + np;
  const double Fs = sys.scaling().force;
  // The pose's geometry and the wrenches, rotated: d/dv~ = sum_v T(v, v~) d/dv on the unknowns.
  const SecondDerivatives geo = secondDerivatives(sys, U, P, false);
  SecondDerivatives s;
  s.dHu.assign(V, IntervalMatrix(N, N));
  s.dHp.assign(V, IntervalMatrix(N, np));
  // A parameter P does not vary has a zero tube offset (the tube's centre is its value), so its
  // derivatives only ever meet zero: they are left zero, and a box varying a few of its many
  // columns (the geometry's, or the lengths of a box of moduli) pays for those alone.
  auto fixed = [&](int v) { return v >= N && !variesColumn(P, v - N); };
  for (int v = 0; v < V; ++v) {
    if (fixed(v)) continue;
    IntervalMatrix du(N, N), dp(N, np);
    for (int w = 0; w < V; ++w) {
      const double t = v < N && w < N ? frames.T(w, v) : (v == w ? 1.0 : 0.0);
      if (t == 0) continue;
      for (std::size_t e = 0; e < du.a.size(); ++e) du.a[e] += geo.dHu[w].a[e] * t;
      for (std::size_t e = 0; e < dp.a.size(); ++e) dp.a[e] += geo.dHp[w].a[e] * t;
    }
    s.dHu[v] = timesRight(times(frames.R, du), frames.T);
    s.dHp[v] = times(frames.R, dp);
  }
  // Each cable's own part, in its frame, as the hull over pieces of its force box.
  for (int i = 0; i < n; ++i) {
    const int cx = dof + 2 * i;
    const double area = sys.robot().cables[i].area();
    const Interval w = weightPerLength(sys.robot(), i, P);
    const double Q[2][2] = {{frames.Q[i](0, 0), frames.Q[i](0, 1)},
                            {frames.Q[i](1, 0), frames.Q[i](1, 1)}};
    const Interval f = 1.0 / (P.E[i] * area);
    CableHessiansInFrame h{};
    bool first = true;
    auto add = [&](const Interval& Fx, const Interval& Fz) {
      const CableHessiansInFrame hp = cableHessiansInFrame(Fx, Fz, P.L0[i], f, w, Q);
      for (int o = 0; o < 2; ++o)
        for (int m = 0; m < kFrameLocals; ++m)
          for (int q = 0; q < kFrameLocals; ++q)
            h[o][m][q] = first ? hp[o][m][q] : hull(h[o][m][q], hp[o][m][q]);
      first = false;
    };
    // Pieces along the cable's own axes: the tube is long along the chord and thin across it,
    // so a grid in (a, n) follows it where one in (Fx, Fz) would not (nitrile: 16 cells instead
    // of 24 for the cover, at fewer pieces).
    const double Fx0 = shape.center[cx] * Fs, Fz0 = shape.center[cx + 1] * Fs;
    const Interval A = shape.offsets[cx] * Fs, Nn = shape.offsets[cx + 1] * Fs;
    const double size = std::hypot(Fx0, Fz0);
    const double wa = A.width() / size, wn = Nn.width() / size, wmax = std::max(wa, wn);
    const int most = wmax < kNarrowBox ? 1 : wmax < kWideBox ? 3 : kWidePieces;
    auto count = [&](double width) {
      return std::max(1, static_cast<int>(std::ceil(most * width / wmax)));
    };
    const int pa = count(wa), pn = count(wn);
    for (int a = 0; a < pa; ++a)
      for (int b = 0; b < pn; ++b) {
        const Interval ai = piece(A, a, pa), ni = piece(Nn, b, pn);
        add(Fx0 + Q[0][0] * ai + Q[0][1] * ni, Fz0 + Q[1][0] * ai + Q[1][1] * ni);
      }
    // The locals' variables and scales: the rotated forces (scaled unknowns), L0, the
    // compliance (the tube's 1/E over the area) and the weight (the density's offset times g).
    const int density = densityColumn(P, i);
    const int locals = w.isPoint() ? 4 : kFrameLocals;
    const int column[kFrameLocals] = {cx, cx + 1, i, n + i, density};
    const Interval scale[kFrameLocals] = {Interval(Fs), Interval(Fs), Interval(1.0),
                                          1.0 / Interval(area), Interval(sys.robot().gravity)};
    for (int o = 0; o < 2; ++o) {
      const int r = 2 * i + o;
      const double rs = sys.rowScale(r);
      for (int m = 0; m < locals; ++m) {
        const int global = m < 2 ? column[m] : N + column[m];
        if (fixed(global)) continue;
        for (int q = 0; q < 2; ++q) s.dHu[global](r, cx + q) += h[o][q][m] * (Fs * scale[m] / rs);
        for (int q = 2; q < locals; ++q)
          s.dHp[global](r, column[q]) += h[o][q][m] * (scale[q] * scale[m] / rs);
      }
    }
  }
  return s;
}

IntervalMatrix times(const Eigen::MatrixXd& C, const IntervalMatrix& A) {
  IntervalMatrix R(static_cast<int>(C.rows()), A.cols);
  for (int j = 0; j < A.cols; ++j)
    for (int l = 0; l < A.rows; ++l) {
      const Interval& a = A(l, j);
      if (a.lo == 0 && a.hi == 0) continue;
      for (int i = 0; i < R.rows; ++i) R(i, j) += C(i, l) * a;
    }
  return R;
}

IntervalMatrix contractionEnclosure(const SquareSystem& sys, const IntervalVector& U,
                                    const IntervalParameters& P, const Eigen::MatrixXd& C) {
  const int n = sys.cableCount(), N = sys.size(), np = parameterColumns(P), V = N + np;
  const SecondDerivatives s = secondDerivatives(sys, U, P);
  const IntervalParameters Pc = pointParameters(midpoint(P));
  IntervalVector Uc(N);
  for (int j = 0; j < N; ++j) Uc[j] = Interval(U[j].mid());
  // Offsets V_v - v~_v in the units of v (scaled unknowns, physical parameters).
  std::vector<Interval> offset(V);
  for (int j = 0; j < N; ++j) offset[j] = U[j] - Uc[j];
  for (int i = 0; i < n; ++i) {
    offset[N + i] = P.L0[i] - Pc.L0[i];
    offset[N + n + i] = P.E[i] - Pc.E[i];
  }
  for (int k = 0; k < offsetCount(P); ++k) offset[N + 2 * n + k] = offsetAt(P, k) - offsetAt(Pc, k);
  // I - C H_u(u~, p~), then the first-order change, C applied before enclosing.
  const IntervalMatrix Jc = jacobianEnclosure(sys, Uc, Pc);
  IntervalMatrix M = times(C, Jc);
  for (int r = 0; r < N; ++r)
    for (int c = 0; c < N; ++c) M(r, c) = Interval(r == c ? 1.0 : 0.0) - M(r, c);
  for (int v = 0; v < V; ++v) {
    if (offset[v].lo == 0 && offset[v].hi == 0) continue;
    const IntervalMatrix CD = times(C, s.dHu[v]);
    for (std::size_t e = 0; e < M.a.size(); ++e) M.a[e] -= CD.a[e] * offset[v];
  }
  return M;
}

IntervalVector preconditionedResidual(const SquareSystem& system, const Eigen::VectorXd& uTilde,
                                      const IntervalParameters& P, const Eigen::MatrixXd& C) {
  const int N = system.size(), n = system.cableCount();
  const IntervalVector Ut = pointBox(uTilde);
  // Direct: C times the enclosure of H over P.
  const IntervalVector H = residualEnclosure(system, Ut, P);
  IntervalVector direct(N);
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j) direct[i] += C(i, j) * H[j];
  // Centered in p: C H(u~, p~) + [C H_p(u~, P)] (P - p~).
  const IntervalParameters Pc = pointParameters(midpoint(P));
  const IntervalVector Hc = residualEnclosure(system, Ut, Pc);
  IntervalMatrix Hp;
  jacobianEnclosure(system, Ut, P, &Hp);
  const IntervalMatrix CHp = times(C, Hp);
  IntervalVector centered(N);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) centered[i] += C(i, j) * Hc[j];
    for (int q = 0; q < n; ++q) {
      centered[i] += CHp(i, q) * (P.L0[q] - Pc.L0[q]);
      centered[i] += CHp(i, n + q) * (P.E[q] - Pc.E[q]);
    }
    for (int k = 0; k < offsetCount(P); ++k)
      centered[i] += CHp(i, 2 * n + k) * (offsetAt(P, k) - offsetAt(Pc, k));
  }
  IntervalVector r(N);
  for (int i = 0; i < N; ++i) r[i] = intersect(direct[i], centered[i]);
  return r;
}

}  // namespace cdpr
