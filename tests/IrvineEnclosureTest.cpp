// The tight interval forms of the Irvine cable enclose its values and first and second
// derivatives over boxes, and are tighter than the term-by-term interval evaluation.
#include <gtest/gtest.h>

#include <random>

#include "certify/IrvineEnclosure.hpp"
#include "interval/Interval.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {
namespace {

using D1 = Dual<double, 4>;
using D2 = Dual<D1, 4>;

// Value, gradient and Hessian of x and z at a point, in double (nested duals, exact formula).
struct PointJet {
  double x, z, gx[4], gz[4], hx[4][4], hz[4][4];
};
PointJet pointJet(const double a[4], double w) {
  D2 v[4];
  for (int m = 0; m < 4; ++m) {
    v[m] = D2(D1::variable(a[m], m));
    v[m].d[m] = D1(1.0);
  }
  const auto e = irvineEndPoint(v[0], v[1], v[2], v[3], D2(w));
  PointJet j;
  j.x = e.x.v.v;
  j.z = e.z.v.v;
  for (int m = 0; m < 4; ++m) {
    j.gx[m] = e.x.v.d[m];
    j.gz[m] = e.z.v.d[m];
    for (int n = 0; n < 4; ++n) {
      j.hx[m][n] = e.x.d[m].d[n];
      j.hz[m][n] = e.z.d[m].d[n];
    }
  }
  return j;
}

::testing::AssertionResult nearlyContains(const Interval& box, double x, const char* what) {
  const double slack = 1e-12 * (box.magnitude() + 1e-300);
  if (box.lo - slack <= x && x <= box.hi + slack) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << what << ": " << box << " misses " << x;
}

TEST(IrvineEnclosure, EnclosesValuesAndDerivativesOverBoxes) {
  std::mt19937 rng(5);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  int checked = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double w = trial % 4 == 0 ? 0.0 : uniform(0.05, 3.0);
    const double rel = std::pow(10.0, uniform(-6, -1.3));  // up to 5 % wide
    const double c[4] = {uniform(1, 100), uniform(-100, 100), uniform(0.5, 3),
                         std::pow(10.0, uniform(2, 7))};
    Interval box[4];
    for (int m = 0; m < 4; ++m)
      box[m] = Interval(c[m] - rel * std::abs(c[m]), c[m] + rel * std::abs(c[m]));
    const IrvineSecondOrder e = encloseIrvineSecondOrder(box[0], box[1], box[2], box[3], w);
    for (int s = 0; s < 20; ++s) {
      double a[4];
      for (int m = 0; m < 4; ++m)  // corners included: every fifth sample
        a[m] = s % 5 == 0 ? (rng() & 1 ? box[m].lo : box[m].hi) : uniform(box[m].lo, box[m].hi);
      const PointJet j = pointJet(a, w);
      ASSERT_TRUE(nearlyContains(e.first.x.value, j.x, "x"));
      ASSERT_TRUE(nearlyContains(e.first.z.value, j.z, "z"));
      for (int m = 0; m < 4; ++m) {
        ASSERT_TRUE(nearlyContains(e.first.x.gradient[m], j.gx[m], "dx"));
        ASSERT_TRUE(nearlyContains(e.first.z.gradient[m], j.gz[m], "dz"));
        for (int n = 0; n < 4; ++n) {
          ASSERT_TRUE(nearlyContains(e.hessianX[m][n], j.hx[m][n], "d2x")) << m << n;
          ASSERT_TRUE(nearlyContains(e.hessianZ[m][n], j.hz[m][n], "d2z")) << m << n;
        }
      }
      ++checked;
    }
  }
  EXPECT_EQ(checked, 8000);
}

TEST(IrvineEnclosure, IsTighterThanTheTermByTermEvaluation) {
  // Cable 1 of the nitrile example on a box 5 % wide in Fx, 2 % in Fz, 5 % in EA: the sampled
  // range of every first derivative, against the two enclosures.
  const double w = 0.2219 * 9.81, EA = 5e6 * M_PI * 0.003 * 0.003;
  const Interval Fx(11.117 * 0.975, 11.117 * 1.025), Fz(-20.2, -19.8), L0(1.39388),
      A(EA * 0.95, EA);
  const IrvineBoxEnclosure tight = encloseIrvineOverBox(Fx, Fz, L0, A, w);
  using DI = Dual<Interval, 4>;
  const auto naive = irvineEndPoint(DI::variable(Fx, 0), DI::variable(Fz, 1), DI::variable(L0, 2),
                                    DI::variable(A, 3), DI(w));
  for (int m : {0, 1, 3}) {  // L0 is a point here
    double lo = 1e300, hi = -1e300;
    for (int i = 0; i <= 8; ++i)
      for (int k = 0; k <= 8; ++k)
        for (int l = 0; l <= 8; ++l) {
          const double a[4] = {Fx.lo + i * Fx.width() / 8, Fz.lo + k * Fz.width() / 8, L0.lo,
                               A.lo + l * A.width() / 8};
          const double g = pointJet(a, w).gx[m];
          lo = std::min(lo, g);
          hi = std::max(hi, g);
        }
    const double sampled = hi - lo;
    EXPECT_LT(tight.x.gradient[m].width(), 4.0 * sampled) << m;
    EXPECT_LT(tight.x.gradient[m].width(), naive.x.d[m].width()) << m;
  }
}

}  // namespace
}  // namespace cdpr
