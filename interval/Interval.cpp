#include "interval/Interval.hpp"

#include <mpfr.h>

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

Interval asinh(const Interval& x) {
  return {directed(mpfr_asinh, x.lo, MPFR_RNDD), directed(mpfr_asinh, x.hi, MPFR_RNDU)};
}

Interval sin(const Interval& x) {
  if (!x.isFinite() || x.width() >= 2 * M_PI) return {-1.0, 1.0};
  double lo = std::min(directed(mpfr_sin, x.lo, MPFR_RNDD), directed(mpfr_sin, x.hi, MPFR_RNDD));
  double hi = std::max(directed(mpfr_sin, x.lo, MPFR_RNDU), directed(mpfr_sin, x.hi, MPFR_RNDU));
  if (mayContainPeriodic(x.lo, x.hi, M_PI / 2)) hi = 1.0;
  if (mayContainPeriodic(x.lo, x.hi, -M_PI / 2)) lo = -1.0;
  return {std::max(lo, -1.0), std::min(hi, 1.0)};
}

Interval cos(const Interval& x) {
  if (!x.isFinite() || x.width() >= 2 * M_PI) return {-1.0, 1.0};
  double lo = std::min(directed(mpfr_cos, x.lo, MPFR_RNDD), directed(mpfr_cos, x.hi, MPFR_RNDD));
  double hi = std::max(directed(mpfr_cos, x.lo, MPFR_RNDU), directed(mpfr_cos, x.hi, MPFR_RNDU));
  if (mayContainPeriodic(x.lo, x.hi, 0.0)) hi = 1.0;
  if (mayContainPeriodic(x.lo, x.hi, M_PI)) lo = -1.0;
  return {std::max(lo, -1.0), std::min(hi, 1.0)};
}

std::ostream& operator<<(std::ostream& o, const Interval& x) {
  return o << "[" << x.lo << ", " << x.hi << "]";
}

}  // namespace cdpr
