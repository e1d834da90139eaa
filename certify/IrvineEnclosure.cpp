#include "certify/IrvineEnclosure.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "interval/Taylor.hpp"

namespace cdpr {

namespace {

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

// What the mean forms need of one function g of the slope: its range and that of g' over the
// mid slopes C, g'' and g''' over C, g'''' and g''''' over the hull S of all slopes.
struct SlopeFunction {
  Interval range, slopeRange, second, third, fourth, fifth;
};

// A range over C by monotonicity when the next derivative has a proven sign on C (the ends
// evaluated as points), else the mean-value form, intersected with the direct evaluation.
Interval monotoneRange(const Interval& direct, const Interval& derivative, const Interval& C,
                       const Interval& atLo, const Interval& atHi, const Interval& atMid) {
  if (C.isPoint()) return direct;
  if (derivative.lo >= 0) return {atLo.lo, atHi.hi};
  if (derivative.hi <= 0) return {atHi.lo, atLo.hi};
  return intersect(direct, atMid + derivative * (C - C.mid()));
}

// The Taylor series of a function of the slope where the forms need them: over the mid slopes C
// (to order 3), over the hull S of all slopes (order 5), at C's ends and middle (order 1).
struct SlopeSeries {
  Taylor<3> overC;
  Taylor<5> overS;
  Taylor<1> lo, hi, mid;
};

template <typename G>
SlopeSeries seriesOf(G g, const Interval& C, const Interval& S) {
  return {g(Taylor<3>::variable(C)), g(Taylor<5>::variable(S)),
          g(Taylor<1>::variable(Interval(C.lo))), g(Taylor<1>::variable(Interval(C.hi))),
          g(Taylor<1>::variable(Interval(C.mid())))};
}

// The series of a product: a polynomial factor times a shared, costlier base.
SlopeSeries operator*(const SlopeSeries& a, const SlopeSeries& b) {
  return {a.overC * b.overC, a.overS * b.overS, a.lo * b.lo, a.hi * b.hi, a.mid * b.mid};
}

SlopeFunction slopeFunction(const SlopeSeries& t, const Interval& C) {
  SlopeFunction f;
  f.second = t.overC.derivative(2);
  f.third = t.overC.derivative(3);
  f.range = monotoneRange(t.overC.c[0], t.overC.c[1], C, t.lo.c[0], t.hi.c[0], t.mid.c[0]);
  f.slopeRange = monotoneRange(t.overC.c[1], f.second, C, t.lo.c[1], t.hi.c[1], t.mid.c[1]);
  f.fourth = t.overS.derivative(4);
  f.fifth = t.overS.derivative(5);
  return f;
}

template <typename G>
SlopeFunction slopeFunction(G g, const Interval& C, const Interval& S) {
  return slopeFunction(seriesOf(g, C, S), C);
}

// The mean of g over [c - h/2, c + h/2], for every c in C and h in H (H >= 0):
//   g(c) + g''(c) h^2/24 + R, R in g''''(S) h^4/1920;
// its derivative in c is the same form for g', and in h it is (trapezoid - mean) / h:
//   g''(c) h/12 + h^3 (g''''(xi1)/384 - g''''(xi2)/1920).
Interval meanValue(const SlopeFunction& f, const Interval& H) {
  const Interval h2 = sqr(H);
  return f.range + f.second * h2 / 24.0 + f.fourth * sqr(h2) / 1920.0;
}
Interval meanSlopeDerivative(const SlopeFunction& f, const Interval& H) {
  const Interval h2 = sqr(H);
  return f.slopeRange + f.third * h2 / 24.0 + f.fifth * sqr(h2) / 1920.0;
}
Interval meanSpanDerivative(const SlopeFunction& f, const Interval& H) {
  return f.second * H / 12.0 + H * sqr(H) * (f.fourth / 384.0 - f.fourth / 1920.0);
}

Interval slopesHull(const Interval& C, const Interval& H) { return hull(C - 0.5 * H, C + 0.5 * H); }

// The forms above for intervals, and for first-order duals of the box's arguments (chained with
// the duals' derivatives).
template <typename G>
Interval mean(G g, const Interval& C, const Interval& H) {
  return meanValue(slopeFunction(g, C, slopesHull(C, H)), H);
}
template <int K>
Dual<Interval, K> meanOf(const SlopeFunction& f, const Dual<Interval, K>& C,
                         const Dual<Interval, K>& H) {
  Dual<Interval, K> r(meanValue(f, H.v));
  const Interval dc = meanSlopeDerivative(f, H.v), dh = meanSpanDerivative(f, H.v);
  for (int k = 0; k < K; ++k) r.d[k] = dc * C.d[k] + dh * H.d[k];
  return r;
}
template <typename G, int K>
Dual<Interval, K> mean(G g, const Dual<Interval, K>& C, const Dual<Interval, K>& H) {
  return meanOf(slopeFunction(g, C.v, slopesHull(C.v, H.v)), C, H);
}

// The mean forms' remainders grow with the slope span h as g''''(S) h^3 over the whole slope hull
// S, so a cable whose tangent turns far along its length (a sagging one: h = w L0 / Fx near 1) is
// enclosed ~50 times too wide. The mean over [c - h/2, c + h/2] is the average of the means over
// m equal spans, centres c + (2j + 1 - m) h / (2m) and span h / m, each with its own narrow hull:
// spans of at most kSlopeSpan (nitrile at x = -0.3 m: Hessians 50 times tighter, and 127 tubes
// where 4096 did not cover the box), at most kMostSpans of them (a cable close to slack, h in
// the tens, is cut coarser, never into unboundedly many).
constexpr double kSlopeSpan = 0.3;
constexpr int kMostSpans = 16;
int spanCount(const Interval& H) {
  if (!(H.hi > kSlopeSpan)) return 1;
  return static_cast<int>(std::ceil(std::min(H.hi / kSlopeSpan, double{kMostSpans})));
}
template <typename T>
T spanCentre(const T& C, const T& H, int j, int spans) {
  return spans == 1 ? C : C + H * (2.0 * j + 1 - spans) / (2.0 * spans);  // rounded outward
}
// The mean over the slopes in spans; meanOver(j, Cj, Hj) is span j's mean.
template <typename T, typename MeanOfSpan>
T meanInSpans(const T& C, const T& H, MeanOfSpan meanOver) {
  const int spans = spanCount(baseScalar(H));
  if (spans == 1) return meanOver(0, C, H);
  const T Hj = H / spans;
  T sum = meanOver(0, spanCentre(C, H, 0, spans), Hj);
  for (int j = 1; j < spans; ++j) sum = sum + meanOver(j, spanCentre(C, H, j, spans), Hj);
  return sum / spans;
}
template <typename G, typename T>
T spanMean(G g, const T& C, const T& H) {
  return meanInSpans(C, H, [&](int, const T& Cj, const T& Hj) { return mean(g, Cj, Hj); });
}
template <typename G>
Interval range(G g, const Interval& B) {
  return slopeFunction(g, B, B).range;
}
template <typename G, int K>
Dual<Interval, K> range(G g, const Dual<Interval, K>& B) {
  const SlopeFunction f = slopeFunction(g, B.v, B.v);
  return chain(B, f.range, f.slopeRange);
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
  gx[0] = L0 * compliance +
          k * spanMean([](const auto& s) { return slopeSquaredOverHypotCubed(s); }, C, H);
  gx[1] = -(k * spanMean([](const auto& s) { return slopeOverHypotCubed(s); }, C, H));
  gz[0] = gx[1];
  gz[1] = L0 * compliance + k * spanMean([](const auto& s) { return invHypotCubed(s); }, C, H);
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

namespace {

// The mean of a series over the slopes, for intervals (value) or first-order duals (chained).
Interval meanOfSeries(const SlopeSeries& t, const Interval& C, const Interval& H) {
  return meanValue(slopeFunction(t, C), H);
}
template <int K>
Dual<Interval, K> meanOfSeries(const SlopeSeries& t, const Dual<Interval, K>& C,
                               const Dual<Interval, K>& H) {
  return meanOf(slopeFunction(t, C.v), C, H);
}

// The derivatives of the two rotated outputs Q^T (x, z) with respect to (a, n, L0, f), from the
// mean forms with the rotated integrands. For intervals fx, fz are the force box; for duals they
// carry the rotation in their derivatives (so that the duals' derivatives are the Hessians).
// ratio encloses Fz / Fx, on which every slope depends; rotated the forces (a, n) = Q^T (Fx, Fz).
template <typename T>
std::array<std::array<T, 4>, 2> rotatedGradientForms(const T& fx, const T& fz, const T& ratio,
                                                     const std::array<T, 2>& rotated, const T& l0,
                                                     const T& f, double w, const double Q[2][2],
                                                     bool parameterRates = true) {
  // Every quantity both from the ratio and the rotated forces and from the axis forces, and the
  // two enclosures intersected: neither is always the tighter.
  const T wL0 = w * l0;
  const T H = wL0 / fx;
  const T C = intersect(ratio - 0.5 * H, (fz - 0.5 * wL0) / fx);
  const T B = intersect(ratio - H, (fz - wL0) / fx);
  const T k = l0 / fx;
  // Q^T (s, -1): the rotated direction of the cable's flexibility at slope s.
  const double a1 = Q[0][0], a2 = Q[1][0], n1 = Q[0][1], n2 = Q[1][1];
  const Interval qaa = sqr(Interval(a1)) + sqr(Interval(a2));
  const Interval qan = Interval(a1) * n1 + Interval(a2) * n2;
  const Interval qnn = sqr(Interval(n1)) + sqr(Interval(n2));
  // The three flexibility integrands share (1 + s^2)^-3/2: its series once, times each factor.
  // Per span of the slopes: its mid slopes, its hull and the shared factor's series there.
  const int spans = spanCount(baseScalar(H));
  std::array<Interval, kMostSpans> Cv, S;  // on the stack: this runs for every tube piece
  std::array<SlopeSeries, kMostSpans> base;
  for (int j = 0; j < spans; ++j) {
    Cv[j] = baseScalar(spanCentre(C, H, j, spans));
    S[j] = slopesHull(Cv[j], baseScalar(H) / spans);
    base[j] = seriesOf([](const auto& s) { return invHypotCubed(s); }, Cv[j], S[j]);
  }
  auto flexibility = [&](auto factor) {
    return meanInSpans(C, H, [&](int j, const T& Cj, const T& Hj) {
      return meanOfSeries(seriesOf(factor, Cv[j], S[j]) * base[j], Cj, Hj);
    });
  };
  std::array<std::array<T, 4>, 2> g;
  g[0][0] = l0 * f * T(qaa) + k * flexibility([=](const auto& s) {
                                const auto wa = a1 * s - a2;
                                return wa * wa;
                              });
  g[0][1] = l0 * f * T(qan) +
            k * flexibility([=](const auto& s) { return (a1 * s - a2) * (n1 * s - n2); });
  g[1][0] = g[0][1];
  g[1][1] = l0 * f * T(qnn) + k * flexibility([=](const auto& s) {
                                const auto wn = n1 * s - n2;
                                return wn * wn;
                              });
  if (!parameterRates) {
    for (int p = 0; p < 2; ++p) g[p][2] = g[p][3] = T(Interval::entire());
    return g;
  }
  const double q1[2] = {a1, n1}, q2[2] = {a2, n2};
  for (int p = 0; p < 2; ++p) {
    const double c1 = q1[p], c2 = q2[p];
    // c1 Fx + c2 Fz is the rotated force itself: taken as given, not recombined from the axes.
    const T force = intersect(rotated[p], c1 * fx + c2 * fz);
    g[p][2] = (force - c2 * wL0) * f +
              range([=](const auto& s) { return (c1 + c2 * s) * invHypot(s); }, B);
    g[p][3] = l0 * (force - (0.5 * c2) * wL0);  // linear in the compliance
  }
  return g;
}

}  // namespace

RotatedForceBox rotatedForceBox(const Interval& a, const Interval& n, const double Q[2][2],
                                const Interval& direction) {
  RotatedForceBox box{Q[0][0] * a + Q[0][1] * n, Q[1][0] * a + Q[1][1] * n, Interval(), a, n};
  box.ratio = box.Fz / box.Fx;
  // Fz / Fx = (q10 + q11 t) / (q00 + q01 t) for t = n / a: a Moebius map of t, monotone where its
  // denominator keeps a sign, so that a force box long along the chord (a wide, n narrow) keeps
  // its direction narrow.
  if (!certainlyPositive(a)) return box;
  const Interval t = intersect(n / a, direction);
  if (!certainlyPositive(Q[0][0] + Q[0][1] * t)) return box;
  auto at = [&](double x) {
    return (Q[1][0] + Q[1][1] * Interval(x)) / (Q[0][0] + Q[0][1] * Interval(x));
  };
  const bool increasing = Q[0][0] * Q[1][1] - Q[0][1] * Q[1][0] > 0;
  const Interval lo = at(increasing ? t.lo : t.hi), hi = at(increasing ? t.hi : t.lo);
  box.ratio = intersect(box.ratio, Interval(lo.lo, hi.hi));
  return box;
}

RotatedForceBox axisForceBox(const Interval& Fx, const Interval& Fz, const double Q[2][2]) {
  return {Fx, Fz, Fz / Fx, Q[0][0] * Fx + Q[1][0] * Fz, Q[0][1] * Fx + Q[1][1] * Fz};
}

RotatedGradient rotatedIrvineGradient(const RotatedForceBox& F, const Interval& L0,
                                      const Interval& compliance, double w, const double Q[2][2],
                                      bool parameterRates) {
  RotatedGradient g;
  if (!certainlyPositive(F.Fx)) {
    for (auto& row : g) row.fill(Interval::entire());
    return g;
  }
  return rotatedGradientForms(F.Fx, F.Fz, F.ratio, {F.a, F.n}, L0, compliance, w, Q,
                              parameterRates);
}

RotatedHessians rotatedIrvineHessians(const RotatedForceBox& F, const Interval& L0,
                                      const Interval& compliance, double w, const double Q[2][2]) {
  const Interval &Fx = F.Fx, &Fz = F.Fz;
  RotatedHessians h;
  if (!certainlyPositive(Fx)) {
    for (auto& o : h)
      for (auto& row : o) row.fill(Interval::entire());
    return h;
  }
  using D = Dual<Interval, 4>;
  D fx(Fx), fz(Fz);
  fx.d = {Interval(Q[0][0]), Interval(Q[0][1]), Interval(0.0), Interval(0.0)};
  fz.d = {Interval(Q[1][0]), Interval(Q[1][1]), Interval(0.0), Interval(0.0)};
  // d(Fz/Fx)/d(a, n) = det(Q) (-n, a) / Fx^2: the quotient rule's two nearly equal products
  // written as one small one (n is small in the chord frame).
  D ratio = fz / fx;
  ratio.v = intersect(ratio.v, F.ratio);
  const double det = Q[0][0] * Q[1][1] - Q[0][1] * Q[1][0];
  const Interval Fx2 = sqr(Fx);
  ratio.d[0] = intersect(ratio.d[0], -(det * F.n) / Fx2);
  ratio.d[1] = intersect(ratio.d[1], (det * F.a) / Fx2);
  const std::array<D, 2> rotated{D(F.a), D(F.n)};
  std::array<D, 2> seeded = rotated;
  seeded[0].d[0] = Interval(1.0);
  seeded[1].d[1] = Interval(1.0);
  const auto g = rotatedGradientForms(fx, fz, ratio, seeded, D::variable(L0, 2),
                                      D::variable(compliance, 3), w, Q);
  for (int p = 0; p < 2; ++p)
    for (int m = 0; m < 4; ++m)
      for (int n = 0; n < 4; ++n) h[p][m][n] = g[p][m].d[n];
  return h;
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
