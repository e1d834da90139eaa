#include "interval/Interval.hpp"

#include <mpfr.h>

#include <array>

namespace cdpr {

namespace {

// One MPFR number per thread at double precision: a directed-rounding evaluation at 53 bits,
// then a conversion to double in the same direction, bounds the exact value.
struct Mpfr53 {
  mpfr_t x;
  Mpfr53() { mpfr_init2(x, 53); }
  // MPFR caches constants (pi, for sin and cos) per thread and keeps them until told: the last
  // number of a thread to go releases its thread's cache, so that worker threads leak nothing.
  ~Mpfr53() {
    mpfr_clear(x);
    mpfr_free_cache2(MPFR_FREE_LOCAL_CACHE);
  }
};

using MpfrFunction = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

double directed(MpfrFunction f, double value, mpfr_rnd_t direction) {
  thread_local Mpfr53 in, out;
  mpfr_set_d(in.x, value, MPFR_RNDN);  // exact: 53 bits hold a double
  f(out.x, in.x, direction);
  return mpfr_get_d(out.x, direction);
}

// Bounds of f(value) from one evaluation rounded down: an inexact result (a ternary value other
// than 0) has the exact one strictly between it and the next double up. That holds where the
// result is a normal double; for arguments below 1e-300, whose sine or asinh may be subnormal
// (losing bits in the conversion), both roundings are made.
struct Bounds {
  double lo, hi;
};
bool mayUnderflow(double value) { return value != 0 && std::abs(value) < 1e-300; }
Bounds boundsOf(mpfr_srcptr result, int ternary) {
  const double down = mpfr_get_d(result, MPFR_RNDD);
  return {down, ternary == 0 ? down : roundUp(down)};
}
Bounds directedBoth(MpfrFunction f, double value) {
  if (mayUnderflow(value)) return {directed(f, value, MPFR_RNDD), directed(f, value, MPFR_RNDU)};
  thread_local Mpfr53 in, out;
  mpfr_set_d(in.x, value, MPFR_RNDN);
  const int ternary = f(out.x, in.x, MPFR_RNDD);
  return boundsOf(out.x, ternary);
}

// Whether [lo, hi] may contain a point c + 2 k pi for some integer k. Errs towards yes, which
// only widens the result.
bool mayContainPeriodic(double lo, double hi, double c) {
  constexpr double twoPi = 2 * M_PI;
  const double a = (lo - c) / twoPi, b = (hi - c) / twoPi;
  const double slack = 1e-9 * (1.0 + std::max(std::abs(a), std::abs(b)));
  return std::floor(b + slack) >= std::ceil(a - slack);
}

}  // namespace

Interval operator/(const Interval& a, const Interval& b) {
  if (b.contains(0.0)) return Interval::entire();
  if (a.lo == 0 && a.hi == 0) return Interval(0.0);
  // By the signs: two quotients, as for the product (b has one sign).
  double lo, hi;
  if (b.lo > 0) {
    lo = a.lo / (a.lo >= 0 ? b.hi : b.lo);
    hi = a.hi / (a.hi <= 0 ? b.hi : b.lo);
  } else {
    lo = a.hi / (a.hi <= 0 ? b.lo : b.hi);
    hi = a.lo / (a.lo >= 0 ? b.lo : b.hi);
  }
  if (std::isnan(lo) || std::isnan(hi)) return Interval::entire();
  return {roundDown(lo), roundUp(hi)};
}

Interval sqrt(const Interval& x) {
  if (x.hi < 0)
    return {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  const double lo = x.lo <= 0 ? 0.0 : std::max(0.0, roundDown(std::sqrt(x.lo)));
  return {lo, roundUp(std::sqrt(x.hi))};
}

Interval sqr(const Interval& x) {
  const double m = x.magnitude();
  const double n = x.contains(0.0) ? 0.0 : std::min(std::abs(x.lo), std::abs(x.hi));
  return {n == 0 ? 0.0 : std::max(0.0, roundDown(n * n)), roundUp(m * m)};
}

Interval abs(const Interval& x) {
  if (x.lo >= 0) return x;
  if (x.hi <= 0) return -x;
  return {0.0, x.magnitude()};
}

// Below this width relative to the argument, asinh's upper end comes from its lower one, asinh'
// being at most 1: one MPFR call instead of two, the result wider by less than the width itself
// (the corner proofs' nearly point arguments).
constexpr double kNarrowArgument = 1e-10;

Interval asinh(const Interval& x) {
  const Bounds low = directedBoth(mpfr_asinh, x.lo);
  if (x.hi == x.lo) return {low.lo, low.hi};
  if (x.hi - x.lo <= kNarrowArgument * std::abs(x.lo) && std::isfinite(low.hi))
    return {low.lo, roundUp(low.hi + roundUp(x.hi - x.lo))};
  return {low.lo, directedBoth(mpfr_asinh, x.hi).hi};
}

namespace {

// sin or cos over x from their bounds at its endpoints, widened to 1 where x may hold a maximum
// (at top + 2 k pi) and to -1 where it may hold a minimum (at top + pi + 2 k pi).
Interval periodic(const Interval& x, Bounds a, Bounds b, double top) {
  double lo = std::min(a.lo, b.lo), hi = std::max(a.hi, b.hi);
  if (mayContainPeriodic(x.lo, x.hi, top)) hi = 1.0;
  if (mayContainPeriodic(x.lo, x.hi, top - M_PI)) lo = -1.0;
  return {std::max(lo, -1.0), std::min(hi, 1.0)};
}

}  // namespace

Interval sin(const Interval& x) {
  if (!x.isFinite() || x.width() >= 2 * M_PI) return {-1.0, 1.0};
  return periodic(x, directedBoth(mpfr_sin, x.lo), directedBoth(mpfr_sin, x.hi), M_PI / 2);
}

Interval cos(const Interval& x) {
  if (!x.isFinite() || x.width() >= 2 * M_PI) return {-1.0, 1.0};
  return periodic(x, directedBoth(mpfr_cos, x.lo), directedBoth(mpfr_cos, x.hi), 0.0);
}

SinCos<Interval> sinCos(const Interval& x) {
  if (!x.isFinite() || x.width() >= 2 * M_PI) return {{-1.0, 1.0}, {-1.0, 1.0}};
  if (mayUnderflow(x.lo) || mayUnderflow(x.hi)) return {sin(x), cos(x)};
  // mpfr_sin_cos's ternary value is 0 only when both are exact: else both are taken as inexact,
  // which only widens.
  thread_local Mpfr53 in, s, c;
  std::array<Bounds, 2> sines, cosines;
  for (int k = 0; k < 2; ++k) {
    mpfr_set_d(in.x, k == 0 ? x.lo : x.hi, MPFR_RNDN);
    const int ternary = mpfr_sin_cos(s.x, c.x, in.x, MPFR_RNDD);
    sines[k] = boundsOf(s.x, ternary);
    cosines[k] = boundsOf(c.x, ternary);
  }
  return {periodic(x, sines[0], sines[1], M_PI / 2), periodic(x, cosines[0], cosines[1], 0.0)};
}

std::ostream& operator<<(std::ostream& o, const Interval& x) {
  return o << "[" << x.lo << ", " << x.hi << "]";
}

}  // namespace cdpr
