#include "certify/CenteredJacobian.hpp"

#include "model/CableTerms.hpp"
#include "model/Dual.hpp"

namespace cdpr {

namespace {

template <int Dof>
IntervalMatrix centered(const SquareSystem& sys, const IntervalVector& U, const ParameterBox& P) {
  // Local variables of one cable, physical units: pose, Fx, Fz, L0, E.
  constexpr int K = Dof + 4;
  using D1 = Dual<Interval, K>;
  using D2 = Dual<D1, K>;
  const Robot& robot = sys.robot();
  const int n = sys.cableCount(), N = sys.size();
  const double Fs = sys.scaling().force;

  // The centre, as point intervals, and the box.
  const ParameterBox Pc = ParameterBox::point(P.mid());
  IntervalVector Uc(N);
  for (int j = 0; j < N; ++j) Uc[j] = Interval(U[j].mid());
  IntervalMatrix J = jacobianEnclosure(sys, Uc, Pc);

  auto seed = [](const Interval& x, int k) {
    D2 r(D1::variable(x, k));
    r.d[k] = D1(1.0);
    return r;
  };
  // Physical boxes of the local variables and their offsets from the centre.
  Interval poseBox[Dof], poseOffset[Dof];
  for (int j = 0; j < Dof; ++j) {
    poseBox[j] = U[j] * sys.columnScale(j);
    poseOffset[j] = poseBox[j] - Uc[j] * sys.columnScale(j);
  }
  D2 pose[Dof];
  for (int j = 0; j < Dof; ++j) pose[j] = seed(poseBox[j], j);
  const auto placement = placePlatform<Dof>(robot, pose);

  for (int i = 0; i < n; ++i) {
    const int cx = Dof + 2 * i, cz = cx + 1;
    Interval box[K], offset[K];
    for (int j = 0; j < Dof; ++j) {
      box[j] = poseBox[j];
      offset[j] = poseOffset[j];
    }
    box[Dof] = U[cx] * Fs;
    box[Dof + 1] = U[cz] * Fs;
    box[Dof + 2] = P.L0[i];
    box[Dof + 3] = P.E[i];
    offset[Dof] = box[Dof] - Uc[cx] * Fs;
    offset[Dof + 1] = box[Dof + 1] - Uc[cz] * Fs;
    offset[Dof + 2] = box[Dof + 2] - Pc.L0[i];
    offset[Dof + 3] = box[Dof + 3] - Pc.E[i];
    const D2 Fx = seed(box[Dof], Dof), Fz = seed(box[Dof + 1], Dof + 1);
    const D2 L0 = seed(box[Dof + 2], Dof + 2), E = seed(box[Dof + 3], Dof + 3);
    const auto t = cableTerms<Dof, D2>(robot, i, placement, Fx, Fz, L0, E * robot.cables[i].area());

    // Column of each local unknown (parameters have none) and its scale.
    int column[Dof + 2];
    double scale[Dof + 2];
    for (int j = 0; j < Dof; ++j) {
      column[j] = j;
      scale[j] = sys.columnScale(j);
    }
    column[Dof] = cx;
    column[Dof + 1] = cz;
    scale[Dof] = scale[Dof + 1] = Fs;

    auto widen = [&](int r, const D2& y) {
      const double rs = sys.rowScale(r);
      for (int c = 0; c < Dof + 2; ++c) {
        Interval change(0.0);
        for (int v = 0; v < K; ++v) change += y.d[c].d[v] * offset[v];
        J(r, column[c]) += change * scale[c] / rs;
      }
    };
    widen(2 * i, t.residualX);
    widen(2 * i + 1, t.residualZ);
    for (int k = 0; k < Dof; ++k) widen(2 * n + k, t.wrench[k]);
  }
  return J;
}

}  // namespace

IntervalMatrix centeredJacobianEnclosure(const SquareSystem& system, const IntervalVector& U,
                                         const ParameterBox& P) {
  return system.dof() == 3 ? centered<3>(system, U, P) : centered<6>(system, U, P);
}

}  // namespace cdpr
