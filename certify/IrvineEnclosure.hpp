// Tight interval enclosures of the Irvine cable over a box of its arguments.
//
// Evaluated term by term, the Irvine functions lose most of their interval's tightness to the
// dependency problem: they are differences of nearly equal terms in which Fx, Fz and L0 appear
// several times. Two rewritings avoid it:
// - the end point is monotone in each argument whose partial derivative has a proven sign (that of
//   Fz always, once the Fz range lies on one side of w L0 / 2; of L0 once it lies on one side of
//   w L0): it is bounded by the exact formula at two corners of the box;
// - every first derivative of the inextensible part is the mean, over the slope s from
//   b = (Fz - w L0) / Fx to a = Fz / Fx, of an elementary function of s, times L0 / Fx:
//     dx/dFx = L0/EA + (L0/Fx) M[s^2 (1+s^2)^-3/2],   dx/dFz = dz/dFx = -(L0/Fx) M[s (1+s^2)^-3/2],
//     dz/dFz = L0/EA + (L0/Fx) M[(1+s^2)^-3/2],
//   and the mean over [c - h/2, c + h/2] (c the mid slope, h = w L0 / Fx) is
//     M[g] = g(c) + g''(c) h^2/24 + R,  R in g''''(S) h^4/1920, S the slopes' hull,
//   with g(c) enclosed by g's monotonicity: no argument appears twice where it matters.
// Units and frame as IrvineCable.hpp.
#pragma once

#include <array>

#include "interval/Interval.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {

// One output of the cable and its derivatives with respect to (Fx, Fz, L0, EA).
struct IrvineJet {
  Interval value;
  std::array<Interval, 4> gradient;
};

struct IrvineBoxEnclosure {
  IrvineJet x, z;
};

// Encloses x, z and their first derivatives for every (Fx, Fz, L0, EA) in the box, w [N/m] a
// point. Fx must be certainly positive; otherwise everything is the whole real line (no claim).
IrvineBoxEnclosure encloseIrvineOverBox(const Interval& Fx, const Interval& Fz, const Interval& L0,
                                        const Interval& EA, double w);

// ... and their second derivatives, hessian[m][n] = d2/(dm dn), same argument order.
struct IrvineSecondOrder {
  IrvineBoxEnclosure first;
  std::array<std::array<Interval, 4>, 4> hessianX, hessianZ;
};
IrvineSecondOrder encloseIrvineSecondOrder(const Interval& Fx, const Interval& Fz,
                                           const Interval& L0, const Interval& EA, double w);

// The cable in a rotated frame: forces (a, n) with (Fx, Fz) = Q (a, n), end point Q^T (x, z).
// Its force box: the axis hull, and Fz / Fx enclosed, on which every slope depends (from the
// rotated box, a force box long along the chord keeps its direction narrow; `direction` an
// enclosure of n / a known besides the box's).
struct RotatedForceBox {
  Interval Fx, Fz, ratio;
  Interval a, n;  // the rotated forces themselves
};
RotatedForceBox rotatedForceBox(const Interval& a, const Interval& n, const double Q[2][2],
                                const Interval& direction = Interval::entire());
// The same from an axis box (Fx, Fz): the rotated forces and the ratio recombined from it.
RotatedForceBox axisForceBox(const Interval& Fx, const Interval& Fz, const double Q[2][2]);

// Hessians of the two rotated outputs with respect to (a, n, L0, f) over the box, f = 1/EA the
// axial compliance [1/N] (in which the cable is linear), [output][m][n], from the mean forms with
// the rotated integrands: the small along-chord flexibility of a stiff cable is then a mean of a
// small function, not a difference of large ones.
using RotatedHessians = std::array<std::array<std::array<Interval, 4>, 4>, 2>;
RotatedHessians rotatedIrvineHessians(const RotatedForceBox& F, const Interval& L0,
                                      const Interval& compliance, double w, const double Q[2][2]);

// The same rotated outputs' first derivatives over the box, [output][argument]: the cable's
// flexibility in its own frame (a stiff cable's small along-chord entry as a mean of a small
// function) and its rates in length and compliance. Without parameterRates those rates are left
// as the whole line: a cable's Krawczyk test needs the flexibility alone, and the length rate's
// slope function is a good part of the cost.
using RotatedGradient = std::array<std::array<Interval, 4>, 2>;
RotatedGradient rotatedIrvineGradient(const RotatedForceBox& F, const Interval& L0,
                                      const Interval& compliance, double w, const double Q[2][2],
                                      bool parameterRates = true);

// The largest width of the box's arguments relative to their magnitude: it chooses the form.
double relativeWidth(const Interval& Fx, const Interval& Fz, const Interval& L0,
                     const Interval& EA);

// Below this relative width the exact formula alone is tightest (its overestimation shrinks with
// the box, the mean form's remainder h^4/1920 g''''(S) does not); above kBothForms only the mean
// form is worth its cost; in between both are evaluated and intersected (each is an enclosure).
constexpr double kExactFormOnly = 1e-7;
constexpr double kBothForms = 1e-3;

// The robot equations' hooks (IrvineCable.hpp's cableEndPoint), chosen by overload resolution
// for interval scalars.
CableEndPoint<Interval> cableEndPoint(const Interval& Fx, const Interval& Fz, const Interval& L0,
                                      const Interval& EA, const Interval& w);

template <int K>
Dual<Interval, K> intersect(const Dual<Interval, K>& a, const Dual<Interval, K>& b) {
  Dual<Interval, K> r(intersect(a.v, b.v));
  for (int k = 0; k < K; ++k) r.d[k] = intersect(a.d[k], b.d[k]);
  return r;
}

template <int K>
CableEndPoint<Dual<Interval, K>> cableEndPoint(const Dual<Interval, K>& Fx,
                                               const Dual<Interval, K>& Fz,
                                               const Dual<Interval, K>& L0,
                                               const Dual<Interval, K>& EA,
                                               const Dual<Interval, K>& w) {
  using D = Dual<Interval, K>;
  bool constantWeight = w.v.isPoint();
  for (int k = 0; k < K; ++k) constantWeight = constantWeight && exactlyZero(w.d[k]);
  const double width = relativeWidth(Fx.v, Fz.v, L0.v, EA.v);
  if (width < kExactFormOnly || !constantWeight) return irvineEndPoint(Fx, Fz, L0, EA, w);
  const IrvineBoxEnclosure e = encloseIrvineOverBox(Fx.v, Fz.v, L0.v, EA.v, w.v.lo);
  auto compose = [&](const IrvineJet& j) {
    D r(j.value);
    for (int k = 0; k < K; ++k)
      r.d[k] = j.gradient[0] * Fx.d[k] + j.gradient[1] * Fz.d[k] + j.gradient[2] * L0.d[k] +
               j.gradient[3] * EA.d[k];
    return r;
  };
  CableEndPoint<D> r{compose(e.x), compose(e.z)};
  if (width < kBothForms) {
    const CableEndPoint<D> exact = irvineEndPoint(Fx, Fz, L0, EA, w);
    r.x = intersect(r.x, exact.x);
    r.z = intersect(r.z, exact.z);
  }
  return r;
}

// Second-order duals (the Hessians of the certifier): value, gradient and Hessian of the cable in
// its four arguments, composed with the arguments' own derivatives by the chain rule.
template <int K>
CableEndPoint<Dual<Dual<Interval, K>, K>> cableEndPoint(const Dual<Dual<Interval, K>, K>& Fx,
                                                        const Dual<Dual<Interval, K>, K>& Fz,
                                                        const Dual<Dual<Interval, K>, K>& L0,
                                                        const Dual<Dual<Interval, K>, K>& EA,
                                                        const Dual<Dual<Interval, K>, K>& w) {
  bool constantWeight = w.v.v.isPoint();
  for (int k = 0; k < K; ++k)
    constantWeight = constantWeight && exactlyZero(w.v.d[k]) && exactlyZero(w.d[k].v);
  const double width = relativeWidth(Fx.v.v, Fz.v.v, L0.v.v, EA.v.v);
  if (width < kExactFormOnly || !constantWeight) return irvineEndPoint(Fx, Fz, L0, EA, w);
  const IrvineSecondOrder e = encloseIrvineSecondOrder(Fx.v.v, Fz.v.v, L0.v.v, EA.v.v, w.v.v.lo);
  auto compose = [&](const IrvineJet& f, const std::array<std::array<Interval, 4>, 4>& hess) {
    return composeSecondOrder<Interval, K, 4>(f.value, f.gradient, hess, {&Fx, &Fz, &L0, &EA});
  };
  return {compose(e.first.x, e.hessianX), compose(e.first.z, e.hessianZ)};
}

}  // namespace cdpr
