// Interval arithmetic encloses the exact results: checked against MPFR at 200 bits on random
// intervals, at their endpoints and inside, over the whole double range (subnormals included).
#include <gtest/gtest.h>
#include <mpfr.h>

#include <functional>
#include <random>

#include "interval/Interval.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {
namespace {

class Mpfr {
 public:
  Mpfr() { mpfr_init2(x_, 200); }
  ~Mpfr() { mpfr_clear(x_); }
  mpfr_ptr get() { return x_; }

 private:
  mpfr_t x_;
};

// Doubles of every magnitude: random sign, mantissa and binary exponent, subnormals included,
// and the special values at the edges of the range.
class DoubleSource {
 public:
  explicit DoubleSource(unsigned seed) : rng_(seed) {}
  double any() {
    std::uniform_int_distribution<int> pick(0, 19);
    const int k = pick(rng_);
    static const double edges[] = {0.0,
                                   1.0,
                                   std::numeric_limits<double>::min(),
                                   std::numeric_limits<double>::denorm_min(),
                                   std::numeric_limits<double>::max(),
                                   std::numeric_limits<double>::epsilon()};
    const double sign = coin_(rng_) ? 1.0 : -1.0;
    if (k < 3) return sign * edges[std::uniform_int_distribution<int>(0, 5)(rng_)];
    return sign *
           std::ldexp(mantissa_(rng_), std::uniform_int_distribution<int>(-1074, 1023)(rng_));
  }
  double moderate(double scale) {
    return std::uniform_real_distribution<double>(-scale, scale)(rng_);
  }
  // A point of [a.lo, a.hi]: the endpoints, or inside.
  double pointOf(const Interval& a) {
    const int k = std::uniform_int_distribution<int>(0, 3)(rng_);
    if (k == 0 || !a.isFinite()) return a.lo;
    if (k == 1) return a.hi;
    const double t = std::uniform_real_distribution<double>(0, 1)(rng_);
    return std::clamp(a.lo + t * (a.hi - a.lo), a.lo, a.hi);
  }
  Interval interval(const std::function<double()>& draw) {
    double a = draw(), b = coin_(rng_) ? a : draw();
    if (a > b) std::swap(a, b);
    return {a, b};
  }

 private:
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> mantissa_{0.5, 1.0};
  std::bernoulli_distribution coin_;
};

::testing::AssertionResult encloses(const Interval& r, mpfr_ptr exact) {
  if (mpfr_nan_p(exact)) return ::testing::AssertionSuccess();  // outside the domain
  if (mpfr_cmp_d(exact, r.lo) >= 0 && mpfr_cmp_d(exact, r.hi) <= 0)
    return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << r << " misses " << mpfr_get_d(exact, MPFR_RNDN);
}

using Binary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

void checkBinary(Interval (*op)(const Interval&, const Interval&), Binary exact, unsigned seed) {
  DoubleSource src(seed);
  Mpfr x, y, z;
  for (int trial = 0; trial < 20000; ++trial) {
    const Interval a = src.interval([&] { return src.any(); });
    const Interval b = src.interval([&] { return src.any(); });
    const Interval r = op(a, b);
    for (int k = 0; k < 4; ++k) {
      mpfr_set_d(x.get(), src.pointOf(a), MPFR_RNDN);
      mpfr_set_d(y.get(), src.pointOf(b), MPFR_RNDN);
      exact(z.get(), x.get(), y.get(), MPFR_RNDN);
      ASSERT_TRUE(encloses(r, z.get())) << a << " op " << b;
    }
  }
}

TEST(Interval, AdditionEnclosesTheExactSum) {
  checkBinary([](const Interval& a, const Interval& b) { return a + b; }, mpfr_add, 1);
}
TEST(Interval, SubtractionEnclosesTheExactDifference) {
  checkBinary([](const Interval& a, const Interval& b) { return a - b; }, mpfr_sub, 2);
}
TEST(Interval, MultiplicationEnclosesTheExactProduct) {
  checkBinary([](const Interval& a, const Interval& b) { return a * b; }, mpfr_mul, 3);
}
TEST(Interval, DivisionEnclosesTheExactQuotient) {
  checkBinary([](const Interval& a, const Interval& b) { return a / b; }, mpfr_div, 4);
}

using Unary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);

void checkUnary(Interval (*op)(const Interval&), Unary exact,
                const std::function<double(DoubleSource&)>& draw, unsigned seed) {
  DoubleSource src(seed);
  Mpfr x, z;
  for (int trial = 0; trial < 20000; ++trial) {
    const Interval a = src.interval([&] { return draw(src); });
    const Interval r = op(a);
    for (int k = 0; k < 4; ++k) {
      mpfr_set_d(x.get(), src.pointOf(a), MPFR_RNDN);
      exact(z.get(), x.get(), MPFR_RNDN);
      ASSERT_TRUE(encloses(r, z.get())) << "at " << mpfr_get_d(x.get(), MPFR_RNDN) << " of " << a;
    }
  }
}

TEST(Interval, SquareRootEnclosesTheExactRoot) {
  checkUnary([](const Interval& a) { return sqrt(a); }, mpfr_sqrt,
             [](DoubleSource& s) { return std::abs(s.any()); }, 5);
}
TEST(Interval, AsinhEnclosesTheExactValue) {
  checkUnary([](const Interval& a) { return asinh(a); }, mpfr_asinh,
             [](DoubleSource& s) { return s.any(); }, 6);
  checkUnary([](const Interval& a) { return asinh(a); }, mpfr_asinh,
             [](DoubleSource& s) { return s.moderate(20); }, 7);
  // Nearly points (relative widths 2^-52 to 2^-34), whose upper end is taken from the lower one:
  // still enclosing, and not wider than the argument's width beyond the endpoints' roundings.
  DoubleSource src(17);
  std::mt19937 rng(18);
  Mpfr x, z;
  for (int trial = 0; trial < 20000; ++trial) {
    const double lo = trial % 2 ? src.any() : src.moderate(20);
    const double hi =
        lo + std::abs(lo) * std::ldexp(1.0, -std::uniform_int_distribution<int>(34, 52)(rng));
    if (!std::isfinite(hi) || !(hi > lo)) continue;
    const Interval a(lo, hi), r = asinh(a);
    for (int k = 0; k < 4; ++k) {
      mpfr_set_d(x.get(), src.pointOf(a), MPFR_RNDN);
      mpfr_asinh(z.get(), x.get(), MPFR_RNDN);
      ASSERT_TRUE(encloses(r, z.get())) << "at " << mpfr_get_d(x.get(), MPFR_RNDN) << " of " << a;
    }
    EXPECT_LE(r.width(), 2 * (hi - lo) +
                             4 * std::numeric_limits<double>::epsilon() * std::abs(r.hi) +
                             4 * std::numeric_limits<double>::denorm_min())
        << a;
  }
}
TEST(Interval, SineAndCosineEncloseTheExactValues) {
  for (double scale : {1.0, 10.0, 1e6}) {
    checkUnary([](const Interval& a) { return sin(a); }, mpfr_sin,
               [scale](DoubleSource& s) { return s.moderate(scale); }, 8);
    checkUnary([](const Interval& a) { return cos(a); }, mpfr_cos,
               [scale](DoubleSource& s) { return s.moderate(scale); }, 9);
  }
  checkUnary([](const Interval& a) { return sin(a); }, mpfr_sin,
             [](DoubleSource& s) { return s.any(); }, 10);
  checkUnary([](const Interval& a) { return cos(a); }, mpfr_cos,
             [](DoubleSource& s) { return s.any(); }, 11);
}
TEST(Interval, SineAndCosineTogetherEncloseBothWithinAnUlpAtAPoint) {
  for (double scale : {1.0, 10.0, 1e6}) {
    checkUnary([](const Interval& a) { return sinCos(a).sin; }, mpfr_sin,
               [scale](DoubleSource& s) { return s.moderate(scale); }, 13);
    checkUnary([](const Interval& a) { return sinCos(a).cos; }, mpfr_cos,
               [scale](DoubleSource& s) { return s.moderate(scale); }, 14);
  }
  checkUnary([](const Interval& a) { return sinCos(a).sin; }, mpfr_sin,
             [](DoubleSource& s) { return s.any(); }, 15);
  // One evaluation per endpoint still gives the tightest bounds: a point's are one ulp apart
  // (the exact value is irrational) or equal (sin 0, cos 0).
  for (double x : {0.3, -2.5, 1e-5, 7.0, 1e6}) {
    const SinCos<Interval> sc = sinCos(Interval(x));
    EXPECT_EQ(sc.sin.hi, std::nextafter(sc.sin.lo, 2.0)) << x;
    EXPECT_EQ(sc.cos.hi, std::nextafter(sc.cos.lo, 2.0)) << x;
  }
  const SinCos<Interval> zero = sinCos(Interval(0.0));
  EXPECT_EQ(zero.sin.lo, 0.0);
  EXPECT_EQ(zero.sin.hi, 0.0);
  EXPECT_EQ(zero.cos.lo, 1.0);
  EXPECT_EQ(zero.cos.hi, 1.0);
}

TEST(Interval, SquareEnclosesAndIsTighterThanAProduct) {
  checkUnary([](const Interval& a) { return sqr(a); },
             [](mpfr_ptr r, mpfr_srcptr x, mpfr_rnd_t rnd) { return mpfr_sqr(r, x, rnd); },
             [](DoubleSource& s) { return s.any(); }, 12);
  const Interval x(-1.0, 2.0);
  EXPECT_EQ(sqr(x).lo, 0.0);
  EXPECT_LT((x * x).lo, 0.0);
}

TEST(Interval, AsinhQuotientSeriesEnclosesTheExactValueWithItsTruncationError) {
  // asinh(s) / s by its series (intervals use it up to |s| < 0.5, zero included), against MPFR.
  DoubleSource src(13);
  Mpfr x, z, q;
  for (int trial = 0; trial < 20000; ++trial) {
    const Interval a = src.interval([&] { return src.moderate(trial % 2 ? 0.49 : 0.12); });
    const Interval r = asinhOverArgument(a);
    for (int k = 0; k < 4; ++k) {
      const double p = src.pointOf(a);
      if (p == 0) {
        EXPECT_TRUE(r.contains(1.0));
        continue;
      }
      mpfr_set_d(x.get(), p, MPFR_RNDN);
      mpfr_asinh(z.get(), x.get(), MPFR_RNDN);
      mpfr_div(q.get(), z.get(), x.get(), MPFR_RNDN);
      ASSERT_TRUE(encloses(r, q.get())) << "at " << p << " of " << a;
    }
  }
}

TEST(Interval, PointResultsAreTight) {
  // A point operand gives a result at most two ulps wide.
  const Interval a(0.1), b(3.0);
  for (const Interval& r : {a + b, a * b, a / b, sqrt(a), asinh(a), sin(a), cos(a)})
    EXPECT_LE(r.hi, std::nextafter(std::nextafter(r.lo, 1e300), 1e300)) << r;
  EXPECT_EQ(sin(Interval(-1.0, 2.0)).hi, 1.0);  // contains pi/2
  EXPECT_EQ(cos(Interval(3.0, 3.2)).lo, -1.0);  // contains pi
}

TEST(Interval, ASumThatCancelsIsExactlyZero) {
  // x + y rounds to 0 only when it is 0: no outward step there, elsewhere one.
  const double tiny = std::numeric_limits<double>::denorm_min();
  for (double x : {0.3, -7.25e200, 3.5e-310, tiny}) {
    const Interval d = Interval(x) - x, s = Interval(-x) + Interval(x);
    EXPECT_TRUE(d.lo == 0 && d.hi == 0) << x << " " << d;
    EXPECT_TRUE(s.lo == 0 && s.hi == 0) << x << " " << s;
  }
  const Interval near = Interval(1.0 + std::numeric_limits<double>::epsilon()) - 1.0;
  EXPECT_LT(near.lo, std::numeric_limits<double>::epsilon());
  EXPECT_GT(near.hi, std::numeric_limits<double>::epsilon());
  const Interval side(0.25, 0.75);
  const Interval centred = side - side.mid();
  EXPECT_EQ(centred.lo, std::nextafter(-0.25, -1.0));
  EXPECT_EQ(centred.hi, std::nextafter(0.25, 1.0));
}

TEST(Interval, OutwardRoundingStepsOneUlpLikeNextafter) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (double x : {0.0, -0.0, 1.0, -1.0, std::numeric_limits<double>::denorm_min(),
                   -std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::min(),
                   -std::numeric_limits<double>::min(), std::numeric_limits<double>::max(),
                   -std::numeric_limits<double>::max(), inf, -inf, 3.5e-310, -7.25e200}) {
    EXPECT_EQ(roundUp(x), std::nextafter(x, inf)) << x;
    EXPECT_EQ(roundDown(x), std::nextafter(x, -inf)) << x;
  }
}

TEST(Interval, DivisionByAnIntervalWithZeroIsTheWholeLine) {
  const Interval r = Interval(1.0) / Interval(-1.0, 1.0);
  EXPECT_EQ(r.lo, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(r.hi, std::numeric_limits<double>::infinity());
}

}  // namespace
}  // namespace cdpr
