// The Irvine elastic sagging cable (model.md section 2), templated on the scalar type.
//
// Frame: the vertical plane of the cable, origin at the winch point A. x is horizontal, pointing
// from A towards the platform point B; z is vertical, up positive. (Fx, Fz) [N] is the force that
// the platform applies to the cable at B. L0 [m] is the unstretched length, EA [N] the axial
// stiffness (may be +infinity: inextensible), w [N/m] the weight per metre (may be 0: massless).
//
// The printed equations contain differences that cancel catastrophically when w L0 is small
// against the tension; they are rewritten here so that w = 0 and EA = infinity evaluate exactly:
//   (Fx / w) [asinh(a) - asinh(b)] = L0 * (asinh(a) - asinh(b)) / (a - b),  a - b = w L0 / Fx
//   (T_B - T_A) / w = L0 (2 Fz - w L0) / (T_A + T_B)
#pragma once

#include <cmath>
#include <type_traits>

#include "model/Dual.hpp"

namespace cdpr {

template <typename T>
struct CableEndPoint {
  T x;  // horizontal distance from A to B [m]
  T z;  // height of B above A [m]
};

// asinh(s) / s, exact at s = 0, by its Taylor series where |s| is below asinhSeriesRadius(s)
// (0.1 in floating point; 0.5 for intervals, whose direct evaluation would cancel in the
// derivatives and lose the enclosure's tightness), else as asinh(s) / s. The series also keeps
// floating-point derivatives accurate near 0, where the chain rule applied to asinh(s) / s cancels.
template <typename T>
T asinhOverArgument(const T& s) {
  using std::asinh;
  const auto base = baseScalar(s);
  const double m = magnitudeBound(base);
  if (m < asinhSeriesRadius(base)) {
    // Coefficients (-1)^n (2n)! / (4^n (n!)^2 (2n+1)), n = 0..20; 9 terms below |s| = 0.1, 21
    // up to 0.5. For |s| < 1 the series and its first two derivatives alternate with decreasing
    // terms: each error is below the first term left out, plus the rounding of the coefficients
    // (bounded generously).
    static constexpr double c[] = {1.0 / 1.0,
                                   -1.0 / 6.0,
                                   3.0 / 40.0,
                                   -5.0 / 112.0,
                                   35.0 / 1152.0,
                                   -63.0 / 2816.0,
                                   231.0 / 13312.0,
                                   -143.0 / 10240.0,
                                   6435.0 / 557056.0,
                                   -12155.0 / 1245184.0,
                                   46189.0 / 5505024.0,
                                   -88179.0 / 12058624.0,
                                   676039.0 / 104857600.0,
                                   -1300075.0 / 226492416.0,
                                   5014575.0 / 973078528.0,
                                   -9694845.0 / 2080374784.0,
                                   100180065.0 / 23622320128.0,
                                   -116680311.0 / 30064771072.0,
                                   2268783825.0 / 635655159808.0,
                                   -1472719325.0 / 446676598784.0,
                                   34461632205.0 / 11269994184704.0};
    const int terms = m < 0.1 ? 9 : 21;
    // |c_9| = 0.0097616095291..., |c_21| = 0.0028461784011089..., rounded up.
    const double next = terms == 9 ? 0.0097616095292 : 0.00284617840111;
    const T s2 = s * s;
    T r = T(c[terms - 1]);
    for (int k = terms - 2; k >= 0; --k) r = r * s2 + c[k];
    if (!enclosesErrors(base)) return r;  // in floating point the error is below rounding
    const int p = 2 * terms;              // the power of s in the first term left out
    const double mp2 = std::pow(m, p - 2);
    return withTruncationError(r, s, next * mp2 * m * m + 1e-15, p * next * mp2 * m + 1e-14,
                               p * (p - 1) * next * mp2 + 1e-13);
  }
  return asinh(s) / s;
}

// (asinh(a) - asinh(b)) / span, where span = a - b >= 0 is supplied exactly by the caller.
// Uses asinh(a) - asinh(b) = asinh(a sqrt(1 + b^2) - b sqrt(1 + a^2)); when a and b share a sign
// the argument is rewritten as (a - b)(a + b) / (a sqrt(1 + b^2) + b sqrt(1 + a^2)) so that nothing
// cancels.
template <typename T>
T asinhDifferenceQuotient(const T& a, const T& b, const T& span) {
  using std::sqrt;
  const T ra = sqrt(1.0 + a * a), rb = sqrt(1.0 + b * b);
  T s, q;  // s = asinh-difference argument, q = s / span
  const auto ab = baseScalar(a), bb = baseScalar(b);
  if ((certainlyPositive(ab) && certainlyPositive(bb)) ||
      (certainlyNegative(ab) && certainlyNegative(bb))) {
    q = (a + b) / (a * rb + b * ra);
    s = span * q;
  } else {
    if (exactlyZero(baseScalar(span))) return T(1.0);  // a = b = 0: the limit is asinh'(0) = 1
    s = a * rb - b * ra;                               // no cancellation where a >= 0 >= b
    q = s / span;
  }
  return q * asinhOverArgument(s);
}

// Height of B above A alone (irvineEndPoint's z, without the arc's asinh terms):
// z_r = Fz L0/EA - w L0^2/(2 EA) + (T_B - T_A)/w, factored: it vanishes exactly at Fz = w L0/2.
template <typename T>
T irvineHeight(const T& Fx, const T& Fz, const T& L0, const T& EA, const T& w) {
  using std::sqrt;
  const T wL0 = w * L0;
  const T tensionB = sqrt(Fx * Fx + Fz * Fz);
  const T tensionA = sqrt(Fx * Fx + (Fz - wL0) * (Fz - wL0));
  return (Fz - 0.5 * wL0) * L0 * (1.0 / EA + 2.0 / (tensionA + tensionB));
}

// Position of B relative to A, in the cable plane, for the force (Fx, Fz) applied at B.
// Requires Fx > 0 (cables only pull); the caller guarantees it.
template <typename T>
CableEndPoint<T> irvineEndPoint(const T& Fx, const T& Fz, const T& L0, const T& EA, const T& w) {
  const T wL0 = w * L0;
  const T a = Fz / Fx;
  const T b = (Fz - wL0) / Fx;
  const T span = wL0 / Fx;
  const T compliance = 1.0 / EA;  // 0 for an inextensible cable
  CableEndPoint<T> p;
  p.x = L0 * (Fx * compliance + asinhDifferenceQuotient(a, b, span));
  p.z = irvineHeight(Fx, Fz, L0, EA, w);
  return p;
}

// Tension at the platform end B [N].
template <typename T>
T tensionAtPlatform(const T& Fx, const T& Fz) {
  using std::sqrt;
  return sqrt(Fx * Fx + Fz * Fz);
}

// Tension at the winch end A [N]: the cable's weight w L0 is carried between the two ends.
template <typename T>
T tensionAtWinch(const T& Fx, const T& Fz, const T& L0, const T& w) {
  using std::sqrt;
  const T fzA = Fz - w * L0;
  return sqrt(Fx * Fx + fzA * fzA);
}

}  // namespace cdpr

namespace cdpr {

// The Irvine end point as the robot equations use it. For second-order duals it is evaluated in
// its own two variables (Fx, Fz) and composed by the chain rule: the Irvine functions are the
// costly part of the model and depend on two of the robot's local variables only.
// Interval scalars have overloads of their own (certify/IrvineEnclosure.hpp, seen through
// certify/IntervalSystem.hpp); a translation unit that missed them fails here rather than
// compiling a second, looser definition of the interval model.
template <typename T>
CableEndPoint<T> cableEndPoint(const T& Fx, const T& Fz, const T& L0, const T& EA, const T& w) {
  static_assert(
      std::is_same_v<decltype(baseScalar(Fx)), double>,
      "interval cables need certify/IrvineEnclosure.hpp: include certify/IntervalSystem.hpp");
  return irvineEndPoint(Fx, Fz, L0, EA, w);
}

template <int K>
CableEndPoint<Dual<Dual<double, K>, K>> cableEndPoint(const Dual<Dual<double, K>, K>& Fx,
                                                      const Dual<Dual<double, K>, K>& Fz,
                                                      const Dual<Dual<double, K>, K>& L0,
                                                      const Dual<Dual<double, K>, K>& EA,
                                                      const Dual<Dual<double, K>, K>& w) {
  using D = Dual<Dual<double, K>, K>;
  using E = Dual<Dual<double, 2>, 2>;
  auto constant = [](const D& x) {
    for (int j = 0; j < K; ++j)
      for (int k = 0; k < K; ++k)
        if (x.d[j].d[k] != 0 || x.v.d[k] != 0 || x.d[j].v != 0) return false;
    return true;
  };
  if (!constant(L0) || !constant(EA) || !constant(w)) return irvineEndPoint(Fx, Fz, L0, EA, w);
  auto seed = [](double x, int k) {
    E r(Dual<double, 2>::variable(x, k));
    r.d[k] = Dual<double, 2>(1.0);
    return r;
  };
  const auto f = irvineEndPoint(seed(Fx.v.v, 0), seed(Fz.v.v, 1), E(L0.v.v), E(EA.v.v), E(w.v.v));
  auto compose = [&](const E& y) {
    const std::array<double, 2> grad{y.v.d[0], y.v.d[1]};
    const std::array<std::array<double, 2>, 2> hess{
        {{y.d[0].d[0], y.d[0].d[1]}, {y.d[1].d[0], y.d[1].d[1]}}};
    return composeSecondOrder<double, K, 2>(y.v.v, grad, hess, {&Fx, &Fz});
  };
  return {compose(f.x), compose(f.z)};
}

}  // namespace cdpr
