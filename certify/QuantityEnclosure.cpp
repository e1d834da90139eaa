#include "certify/QuantityEnclosure.hpp"

#include "model/CableTerms.hpp"

namespace cdpr {

namespace {

// The cable's forces at B [N] and the vertical force at A, Fz - w L0 [N].
struct CableForces {
  Interval Fx, Fz, FzA;
};

CableForces forcesOf(const SquareSystem& system, int i, const IntervalVector& U,
                     const IntervalParameters& P) {
  const double Fs = system.scaling().force;
  const int cx = system.dof() + 2 * i;
  const Interval Fx = U[cx] * Fs, Fz = U[cx + 1] * Fs;
  return {Fx, Fz, Fz - weightPerLength(system.robot(), i, P) * P.L0[i]};
}

}  // namespace

Interval quantityValue(const SquareSystem& system, const Quantity& q, const IntervalVector& U,
                       const IntervalParameters& P, const Eigen::VectorXd& nominalPose) {
  if (q.kind == QuantityKind::PoseError)
    return U[q.index] * system.columnScale(q.index) - nominalPose[q.index];
  const CableForces f = forcesOf(system, q.index, U, P);
  const Interval& vertical = q.kind == QuantityKind::TensionA ? f.FzA : f.Fz;
  return sqrt(sqr(f.Fx) + sqr(vertical));
}

std::vector<Interval> quantityGradient(const SquareSystem& system, const Quantity& q,
                                       const IntervalVector& U, const IntervalParameters& P,
                                       const IntervalMatrix& Y) {
  const int np = Y.cols;
  std::vector<Interval> g(np);
  if (q.kind == QuantityKind::PoseError) {
    for (int m = 0; m < np; ++m) g[m] = Y(q.index, m) * system.columnScale(q.index);
    return g;
  }
  // T = sqrt(Fx^2 + Fv^2): dT = (Fx dFx + Fv dFv) / T; at A, Fv = Fz - w L0 moves with L0 and
  // with the density (w = mu g) too.
  const int i = q.index, cx = system.dof() + 2 * i;
  const double Fs = system.scaling().force;
  const CableForces f = forcesOf(system, i, U, P);
  const bool atA = q.kind == QuantityKind::TensionA;
  const Interval& vertical = atA ? f.FzA : f.Fz;
  const Interval T = sqrt(sqr(f.Fx) + sqr(vertical));
  const int density = densityColumn(P, i);
  for (int m = 0; m < np; ++m) {
    Interval dVertical = Y(cx + 1, m) * Fs;
    if (atA && m == i) dVertical -= weightPerLength(system.robot(), i, P);
    if (atA && m == density) dVertical -= system.robot().gravity * P.L0[i];
    g[m] = (f.Fx * (Y(cx, m) * Fs) + vertical * dVertical) / T;
  }
  return g;
}

}  // namespace cdpr
