// Interval arithmetic that is a proof: every operation returns an interval that contains the
// exact result for every point of its operands.
//
// + - * / and sqrt: IEEE round-to-nearest results widened outward by one nextafter (a correctly
// rounded result is within half an ulp of the exact one). asinh, sin and cos: MPFR with
// directed rounding (Interval.cpp); glibc's functions carry no such guarantee. Requires IEEE
// arithmetic in round-to-nearest: never build with -ffast-math.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>

#include "model/Dual.hpp"

namespace cdpr {

struct Interval {
  double lo = 0, hi = 0;

  Interval() = default;
  Interval(double x) : lo(x), hi(x) {}  // NOLINT(google-explicit-constructor): a point
  Interval(double l, double h) : lo(l), hi(h) {}

  static Interval entire() {
    return {-std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  }
  double mid() const { return lo == hi ? lo : 0.5 * lo + 0.5 * hi; }
  double width() const { return hi - lo; }
  double magnitude() const { return std::max(std::abs(lo), std::abs(hi)); }
  bool contains(double x) const { return lo <= x && x <= hi; }
  bool contains(const Interval& x) const { return lo <= x.lo && x.hi <= hi; }
  // x lies in the interior: what Krawczyk's test asks of its enclosure.
  bool containsInInterior(const Interval& x) const { return lo < x.lo && x.hi < hi; }
  bool isPoint() const { return lo == hi; }
  bool isFinite() const { return std::isfinite(lo) && std::isfinite(hi); }

  Interval& operator+=(const Interval& b);
  Interval& operator-=(const Interval& b);
  Interval& operator*=(const Interval& b);
  Interval& operator/=(const Interval& b);
};

// One ulp outward, as std::nextafter towards -+infinity, by a step of the bit pattern: the
// library call is the single largest cost of interval arithmetic (measured: 41 % of a
// certification), and this is all it does for finite non-zero doubles.
inline double stepBits(double x, bool up) {
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = (x > 0) == up ? bits + 1 : bits - 1;
  std::memcpy(&x, &bits, sizeof bits);
  return x;
}
inline double roundUp(double x) {
  if (!(x < std::numeric_limits<double>::infinity())) return x;  // +infinity or NaN
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  return stepBits(x, true);
}
inline double roundDown(double x) {
  if (!(x > -std::numeric_limits<double>::infinity())) return x;  // -infinity or NaN
  if (x == 0) return -std::numeric_limits<double>::denorm_min();
  return stepBits(x, false);
}

// A sum that comes out 0 is exact (with subnormals, x + y rounds to 0 only when x = -y), so it
// takes no outward step: a point minus itself, a box's side minus its own centre, stays exactly
// 0, which the proofs test for to skip the parameters a box does not vary.
inline double sumDown(double s) { return s == 0 ? 0.0 : roundDown(s); }
inline double sumUp(double s) { return s == 0 ? 0.0 : roundUp(s); }

inline Interval operator+(const Interval& a, const Interval& b) {
  if (b.lo == 0 && b.hi == 0) return a;  // exact
  if (a.lo == 0 && a.hi == 0) return b;
  return {sumDown(a.lo + b.lo), sumUp(a.hi + b.hi)};
}
inline Interval operator-(const Interval& a, const Interval& b) {
  return {sumDown(a.lo - b.hi), sumUp(a.hi - b.lo)};
}
inline Interval operator-(const Interval& a) { return {-a.hi, -a.lo}; }

// A product rounded outward; 0 * infinity (an endpoint of an unbounded interval) counts as
// unbounded, which only widens.
inline double productDown(double a, double b) {
  const double p = a * b;
  return std::isnan(p) ? -std::numeric_limits<double>::infinity() : roundDown(p);
}
inline double productUp(double a, double b) {
  const double p = a * b;
  return std::isnan(p) ? std::numeric_limits<double>::infinity() : roundUp(p);
}

// By the signs of the operands, so that two products suffice but where both straddle zero.
// Zero operands are common in duals (derivatives that vanish) and are answered at once.
inline Interval operator*(const Interval& a, const Interval& b) {
  if ((a.lo == 0 && a.hi == 0) || (b.lo == 0 && b.hi == 0)) return Interval(0.0);
  if (a.lo >= 0) {
    if (b.lo >= 0) return {productDown(a.lo, b.lo), productUp(a.hi, b.hi)};
    if (b.hi <= 0) return {productDown(a.hi, b.lo), productUp(a.lo, b.hi)};
    return {productDown(a.hi, b.lo), productUp(a.hi, b.hi)};
  }
  if (a.hi <= 0) {
    if (b.lo >= 0) return {productDown(a.lo, b.hi), productUp(a.hi, b.lo)};
    if (b.hi <= 0) return {productDown(a.hi, b.hi), productUp(a.lo, b.lo)};
    return {productDown(a.lo, b.hi), productUp(a.lo, b.lo)};
  }
  if (b.lo >= 0) return {productDown(a.lo, b.hi), productUp(a.hi, b.hi)};
  if (b.hi <= 0) return {productDown(a.hi, b.lo), productUp(a.lo, b.lo)};
  return {std::min(productDown(a.lo, b.hi), productDown(a.hi, b.lo)),
          std::max(productUp(a.lo, b.lo), productUp(a.hi, b.hi))};
}
Interval operator/(const Interval& a, const Interval& b);

inline Interval operator+(const Interval& a, double b) { return a + Interval(b); }
inline Interval operator+(double a, const Interval& b) { return Interval(a) + b; }
inline Interval operator-(const Interval& a, double b) { return a - Interval(b); }
inline Interval operator-(double a, const Interval& b) { return Interval(a) - b; }
// A point times an interval: one sign test (the bulk of the certifier's linear algebra).
inline Interval operator*(double a, const Interval& b) {
  if (a == 0 || (b.lo == 0 && b.hi == 0)) return Interval(0.0);
  if (a > 0) return {productDown(a, b.lo), productUp(a, b.hi)};
  return {productDown(a, b.hi), productUp(a, b.lo)};
}
inline Interval operator*(const Interval& a, double b) { return b * a; }
inline Interval operator/(const Interval& a, double b) { return a / Interval(b); }
inline Interval operator/(double a, const Interval& b) { return Interval(a) / b; }

inline Interval& Interval::operator+=(const Interval& b) { return *this = *this + b; }
inline Interval& Interval::operator-=(const Interval& b) { return *this = *this - b; }
inline Interval& Interval::operator*=(const Interval& b) { return *this = *this * b; }
inline Interval& Interval::operator/=(const Interval& b) { return *this = *this / b; }

Interval sqrt(const Interval& x);  // of the part of x that is >= 0
Interval sqr(const Interval& x);   // x^2, tighter than x * x when x contains 0
Interval abs(const Interval& x);
Interval asinh(const Interval& x);
Interval sin(const Interval& x);
Interval cos(const Interval& x);
// Both at once: one directed evaluation of the pair per endpoint instead of four of each.
SinCos<Interval> sinCos(const Interval& x);

// The smallest interval containing both.
inline Interval hull(const Interval& a, const Interval& b) {
  return {std::min(a.lo, b.lo), std::max(a.hi, b.hi)};
}
// The common part; empty (lo > hi) when they do not meet.
inline Interval intersect(const Interval& a, const Interval& b) {
  return {std::max(a.lo, b.lo), std::min(a.hi, b.hi)};
}

std::ostream& operator<<(std::ostream& o, const Interval& x);

// What the templated model asks of its scalars to choose a formula (model/Dual.hpp): for an
// interval, a property holds only if it holds for every point.
inline double valueOf(const Interval& x) { return x.mid(); }
inline Interval baseScalar(const Interval& x) { return x; }
inline bool certainlyPositive(const Interval& x) { return x.lo > 0; }
inline bool certainlyNegative(const Interval& x) { return x.hi < 0; }
inline bool exactlyZero(const Interval& x) { return x.lo == 0 && x.hi == 0; }
inline double magnitudeBound(const Interval& x) { return x.magnitude(); }

inline double asinhSeriesRadius(const Interval&) { return 0.5; }
inline bool enclosesErrors(const Interval&) { return true; }

// The truncation error e of a series r(s), |e| <= E, |e'| <= Ep, |e''| <= Epp, added to r and
// to its first and second derivatives by the chain rule (e(s)' = e'(s) s', e(s)'' =
// e''(s) s'^2 + e'(s) s'').
inline Interval withTruncationError(const Interval& r, const Interval&, double E, double, double) {
  return r + Interval(-E, E);
}
template <int N>
Dual<Interval, N> withTruncationError(const Dual<Interval, N>& r, const Dual<Interval, N>& s,
                                      double E, double Ep, double) {
  Dual<Interval, N> out = r;
  out.v = r.v + Interval(-E, E);
  for (int k = 0; k < N; ++k) out.d[k] = r.d[k] + Interval(-Ep, Ep) * s.d[k];
  return out;
}
template <int N>
Dual<Dual<Interval, N>, N> withTruncationError(const Dual<Dual<Interval, N>, N>& r,
                                               const Dual<Dual<Interval, N>, N>& s, double E,
                                               double Ep, double Epp) {
  Dual<Dual<Interval, N>, N> out = r;
  out.v = withTruncationError(r.v, s.v, E, Ep, Epp);
  for (int j = 0; j < N; ++j) {
    out.d[j].v = r.d[j].v + Interval(-Ep, Ep) * s.d[j].v;
    for (int k = 0; k < N; ++k)
      out.d[j].d[k] =
          r.d[j].d[k] + Interval(-Epp, Epp) * s.d[j].v * s.v.d[k] + Interval(-Ep, Ep) * s.d[j].d[k];
  }
  return out;
}

}  // namespace cdpr
