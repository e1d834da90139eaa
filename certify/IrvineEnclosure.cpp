#include "certify/IrvineEnclosure.hpp"

#include <type_traits>

namespace cdpr {

namespace {

using D1 = Dual<Interval, 1>;
using D2 = Dual<D1, 1>;
using D3 = Dual<D2, 1>;
using D4 = Dual<D3, 1>;

// s as the variable of nested one-direction duals: derivative k is the k-fold d component.
D2 seed2(const Interval& s) {
  D2 r(D1::variable(s, 0));
  r.d[0] = D1(1.0);
  return r;
}
D4 seed4(const Interval& s) {
  D3 x3(seed2(s));
  x3.d[0] = D2(1.0);
  D4 r(x3);
  r.d[0] = D3(1.0);
  return r;
}

// The elementary functions of the slope s.
template <typename T>
T invHypot(const T& s) {  // (1 + s^2)^-1/2
  return 1.0 / sqrt(1.0 + s * s);
}
template <typename T>
T sine(const T& s) {  // s (1 + s^2)^-1/2
  return s / sqrt(1.0 + s * s);
}
template <typename T>
T invHypotCubed(const T& s) {  // (1 + s^2)^-3/2
  const T q = 1.0 + s * s;
  return 1.0 / (q * sqrt(q));
}
template <typename T>
T slopeOverHypotCubed(const T& s) {  // s (1 + s^2)^-3/2
  return s * invHypotCubed(s);
}
template <typename T>
T slopeSquaredOverHypotCubed(const T& s) {  // s^2 (1 + s^2)^-3/2
  return s * s * invHypotCubed(s);
}

// The range of g over S: by monotonicity when g' has a proven sign on S (g evaluated at the ends),
// else the mean-value form, intersected with the direct evaluation.
template <typename G>
Interval rangeOver(G g, const Interval& S) {
  if (S.isPoint()) return g(S);
  const D1 r = g(D1::variable(S, 0));
  const Interval& slope = r.d[0];
  if (slope.lo >= 0) return {g(Interval(S.lo)).lo, g(Interval(S.hi)).hi};
  if (slope.hi <= 0) return {g(Interval(S.hi)).lo, g(Interval(S.lo)).hi};
  const double m = S.mid();
  return intersect(r.v, g(Interval(m)) + slope * (S - m));
}

// The mean of g over [c - h/2, c + h/2], for every c in C and h in H (H >= 0); S holds all those
// slopes.
template <typename G>
Interval meanOverSpan(G g, const Interval& C, const Interval& H, const Interval& S) {
  const Interval second = g(seed2(C)).d[0].d[0];
  const Interval fourth = g(seed4(S)).d[0].d[0].d[0].d[0];
  const Interval h2 = sqr(H);
  return rangeOver(g, C) + second * h2 / 24.0 + fourth * sqr(h2) / 1920.0;
}

// g' as a function of any scalar, by one more dual level.
template <typename G>
auto derivativeOf(G g) {
  return [g](const auto& s) {
    using S = std::decay_t<decltype(s)>;
    return g(Dual<S, 1>::variable(s, 0)).d[0];
  };
}

// dM/dh of the mean over [c - h/2, c + h/2]: (trapezoid - mean) / h, by the same expansions:
// g''(c) h / 12 + h^3 (g(xi1) / 384 - g(xi2) / 1920).
template <typename G>
Interval meanSpanDerivative(G g, const Interval& C, const Interval& H, const Interval& S) {
  const Interval second = g(seed2(C)).d[0].d[0];
  const Interval fourth = g(seed4(S)).d[0].d[0].d[0].d[0];
  return second * H / 12.0 + H * sqr(H) * (fourth / 384.0 - fourth / 1920.0);
}

// The two enclosures above for first-order duals of the box's arguments: the mean's derivative
// is d/dc M[g] = M[g'] and d/dh M[g] as above, chained with the duals' derivatives.
template <typename G>
Interval mean(G g, const Interval& C, const Interval& H) {
  return meanOverSpan(g, C, H, hull(C - 0.5 * H, C + 0.5 * H));
}
template <typename G, int K>
Dual<Interval, K> mean(G g, const Dual<Interval, K>& C, const Dual<Interval, K>& H) {
  const Interval S = hull(C.v - 0.5 * H.v, C.v + 0.5 * H.v);
  Dual<Interval, K> r(meanOverSpan(g, C.v, H.v, S));
  const Interval dc = meanOverSpan(derivativeOf(g), C.v, H.v, S);
  const Interval dh = meanSpanDerivative(g, C.v, H.v, S);
  for (int k = 0; k < K; ++k) r.d[k] = dc * C.d[k] + dh * H.d[k];
  return r;
}
template <typename G>
Interval range(G g, const Interval& B) {
  return rangeOver(g, B);
}
template <typename G, int K>
Dual<Interval, K> range(G g, const Dual<Interval, K>& B) {
  return chain(B, rangeOver(g, B.v), rangeOver(derivativeOf(g), B.v));
}

// The first derivatives of x and z with respect to (Fx, Fz, L0, EA) in their mean forms (see the
// header), for intervals or for first-order interval duals (which then carry the second
// derivatives).
template <typename T>
void gradientForms(const T& Fx, const T& Fz, const T& L0, const T& EA, double w,
                   std::array<T, 4>& gx, std::array<T, 4>& gz) {
  const T wL0 = w * L0;
  const T H = wL0 / Fx;               // slope span a - b
  const T C = (Fz - 0.5 * wL0) / Fx;  // mid slope
  const T B = (Fz - wL0) / Fx;        // slope at A
  const T compliance = 1.0 / EA;
  const T k = L0 / Fx;
  gx[0] =
      L0 * compliance + k * mean([](const auto& s) { return slopeSquaredOverHypotCubed(s); }, C, H);
  gx[1] = -(k * mean([](const auto& s) { return slopeOverHypotCubed(s); }, C, H));
  gz[0] = gx[1];
  gz[1] = L0 * compliance + k * mean([](const auto& s) { return invHypotCubed(s); }, C, H);
  gx[2] = Fx * compliance + range([](const auto& s) { return invHypot(s); }, B);
  gz[2] = (Fz - wL0) * compliance + range([](const auto& s) { return sine(s); }, B);
  gx[3] = -(Fx * L0 * (compliance * compliance));
  gz[3] = -((Fz - 0.5 * wL0) * L0 * (compliance * compliance));
}

// The exact formula on the box whose arguments of proven monotonicity sit at the ends that
// minimise (sign -1) or maximise (+1) the output; the others stay intervals.
Interval cornerValue(const std::array<Interval, 4>& args, const std::array<Interval, 4>& gradient,
                     double w, bool wantX, int sense) {
  std::array<Interval, 4> corner = args;
  for (int m = 0; m < 4; ++m) {
    const int sign = gradient[m].lo >= 0 ? 1 : gradient[m].hi <= 0 ? -1 : 0;
    if (sign != 0) corner[m] = Interval(sign * sense > 0 ? args[m].hi : args[m].lo);
  }
  const auto e = irvineEndPoint(corner[0], corner[1], corner[2], corner[3], Interval(w));
  return wantX ? e.x : e.z;
}

}  // namespace

namespace {

IrvineBoxEnclosure unbounded() {
  IrvineBoxEnclosure e;
  e.x.value = e.z.value = Interval::entire();
  e.x.gradient.fill(Interval::entire());
  e.z.gradient.fill(Interval::entire());
  return e;
}

// The values, bounded at the corners that the gradients' proven signs select.
void valuesFromGradients(IrvineBoxEnclosure& e, const std::array<Interval, 4>& args, double w) {
  e.x.value = Interval(cornerValue(args, e.x.gradient, w, true, -1).lo,
                       cornerValue(args, e.x.gradient, w, true, +1).hi);
  e.z.value = Interval(cornerValue(args, e.z.gradient, w, false, -1).lo,
                       cornerValue(args, e.z.gradient, w, false, +1).hi);
}

}  // namespace

IrvineBoxEnclosure encloseIrvineOverBox(const Interval& Fx, const Interval& Fz, const Interval& L0,
                                        const Interval& EA, double w) {
  if (!certainlyPositive(Fx)) return unbounded();
  IrvineBoxEnclosure e;
  gradientForms(Fx, Fz, L0, EA, w, e.x.gradient, e.z.gradient);
  valuesFromGradients(e, {Fx, Fz, L0, EA}, w);
  return e;
}

IrvineSecondOrder encloseIrvineSecondOrder(const Interval& Fx, const Interval& Fz,
                                           const Interval& L0, const Interval& EA, double w) {
  IrvineSecondOrder e;
  if (!certainlyPositive(Fx)) {
    e.first = unbounded();
    for (auto& row : e.hessianX) row.fill(Interval::entire());
    for (auto& row : e.hessianZ) row.fill(Interval::entire());
    return e;
  }
  // The gradient forms in first-order duals: their values are the gradients, their derivatives
  // the Hessians.
  using D = Dual<Interval, 4>;
  std::array<D, 4> gx, gz;
  gradientForms(D::variable(Fx, 0), D::variable(Fz, 1), D::variable(L0, 2), D::variable(EA, 3), w,
                gx, gz);
  for (int m = 0; m < 4; ++m) {
    e.first.x.gradient[m] = gx[m].v;
    e.first.z.gradient[m] = gz[m].v;
    for (int n = 0; n < 4; ++n) {
      e.hessianX[m][n] = gx[m].d[n];
      e.hessianZ[m][n] = gz[m].d[n];
    }
  }
  valuesFromGradients(e.first, {Fx, Fz, L0, EA}, w);
  return e;
}

double relativeWidth(const Interval& Fx, const Interval& Fz, const Interval& L0,
                     const Interval& EA) {
  double r = 0;
  for (const Interval* x : {&Fx, &Fz, &L0, &EA})
    if (!x->isPoint()) r = std::max(r, x->width() / x->magnitude());
  return r;
}

CableEndPoint<Interval> cableEndPoint(const Interval& Fx, const Interval& Fz, const Interval& L0,
                                      const Interval& EA, const Interval& w) {
  const double width = relativeWidth(Fx, Fz, L0, EA);
  if (width < kExactFormOnly || !w.isPoint()) return irvineEndPoint(Fx, Fz, L0, EA, w);
  const IrvineBoxEnclosure e = encloseIrvineOverBox(Fx, Fz, L0, EA, w.lo);
  CableEndPoint<Interval> r{e.x.value, e.z.value};
  if (width < kBothForms) {
    const CableEndPoint<Interval> exact = irvineEndPoint(Fx, Fz, L0, EA, w);
    r.x = intersect(r.x, exact.x);
    r.z = intersect(r.z, exact.z);
  }
  return r;
}

}  // namespace cdpr
