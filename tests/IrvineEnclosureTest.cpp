// The tight interval forms of the Irvine cable enclose its values and first and second
// derivatives over boxes, and are tighter than the term-by-term interval evaluation.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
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

::testing::AssertionResult nearlyContains(const Interval& box, double x, const char* what,
                                          double floor = 1e-300) {
  const double slack = 1e-12 * box.magnitude() + floor;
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

// Hessians of the rotated outputs Q^T (x, z) in (a, n, L0, f), (Fx, Fz) = Q (a, n), EA = 1 / f, at
// a point (nested duals of the exact formula).
using RotatedPointHessians = std::array<std::array<std::array<double, 4>, 4>, 2>;
RotatedPointHessians rotatedPointHessians(const double v[4], double w, const double Q[2][2]) {
  D2 x[4];
  for (int m = 0; m < 4; ++m) {
    x[m] = D2(D1::variable(v[m], m));
    x[m].d[m] = D1(1.0);
  }
  const auto e = irvineEndPoint(x[0] * Q[0][0] + x[1] * Q[0][1], x[0] * Q[1][0] + x[1] * Q[1][1],
                                x[2], 1.0 / x[3], D2(w));
  RotatedPointHessians h;
  for (int o = 0; o < 2; ++o) {
    const D2 y = e.x * Q[0][o] + e.z * Q[1][o];
    for (int m = 0; m < 4; ++m)
      for (int q = 0; q < 4; ++q) h[o][m][q] = y.d[m].d[q];
  }
  return h;
}

TEST(IrvineEnclosure, RotatedHessiansEncloseSaggingAndTautCables) {
  // Slope spans h = w L0 / Fx from 1e-3 (taut) to 3 (the cable's tangent turning by 70 degrees
  // and more): the forms cut the slopes in spans, whose centres and widths must stay enclosures.
  std::mt19937 rng(11);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const double w = uniform(0.1, 3.0), L0 = uniform(0.5, 2.5);
    const double Fx = w * L0 / std::pow(10.0, uniform(-3, 0.5)), Fz = uniform(-2, 2) * Fx;
    const double angle = std::atan2(Fz, Fx) + uniform(-0.3, 0.3);
    const double Q[2][2] = {{std::cos(angle), -std::sin(angle)},
                            {std::sin(angle), std::cos(angle)}};
    const double a = Q[0][0] * Fx + Q[1][0] * Fz, n = Q[0][1] * Fx + Q[1][1] * Fz;
    const double f = 1.0 / std::pow(10.0, uniform(2, 7));
    const double rel = std::pow(10.0, uniform(-6, -1.5));
    const double c[4] = {a, n, L0, f};
    double spread[4] = {rel * std::abs(a), rel * std::abs(a), rel * L0, rel * f};
    Interval box[4];
    for (int m = 0; m < 4; ++m) box[m] = Interval(c[m] - spread[m], c[m] + spread[m]);
    const RotatedForceBox F = rotatedForceBox(box[0], box[1], Q);
    if (!certainlyPositive(F.Fx)) continue;
    const RotatedHessians h = rotatedIrvineHessians(F, box[2], box[3], w, Q);
    for (int s = 0; s < 10; ++s) {
      double v[4];
      for (int m = 0; m < 4; ++m)
        v[m] = s % 5 == 0 ? (rng() & 1 ? box[m].lo : box[m].hi) : uniform(box[m].lo, box[m].hi);
      const RotatedPointHessians p = rotatedPointHessians(v, w, Q);
      for (int o = 0; o < 2; ++o) {
        // The point reference rounds the enclosure's exact zeros (d a / d n) to 1e-16; d2/df2 is
        // left out: the cable is linear in its compliance, the reference's 1 / (1 / f) is not.
        for (int m = 0; m < 4; ++m)
          for (int q = 0; q < 4; ++q) {
            if (m == 3 && q == 3) continue;
            ASSERT_TRUE(nearlyContains(h[o][m][q], p[o][m][q], "rotated d2", 1e-13))
                << "trial " << trial << " output " << o << " " << m << q;
          }
      }
      ++checked;
    }
  }
  EXPECT_GT(checked, 2500);
}

TEST(IrvineEnclosure, RotatedHessiansOfASaggingCableStayTight) {
  // Cable 3 of the nitrile robot at x = -0.3, z = -0.2 (E 1 % below nominal): 4.0 N across a
  // 1.43 m cable of 2.18 N/m, its tangent turning from slope 0.64 to 1.41, through the
  // perpendicular of its chord (slope -1). The force box of one tube piece, in the chord frame.
  const double w = 0.2219 * 9.81, L0 = 1.434619521928689;
  const double EA = 5e6 * 0.99 * M_PI * 0.003 * 0.003;
  const double angle = std::atan2(-1.0, 1.0);
  const double Q[2][2] = {{std::cos(angle), -std::sin(angle)}, {std::sin(angle), std::cos(angle)}};
  const double Fx = 4.03182, Fz = 5.68758;
  const double a = Q[0][0] * Fx + Q[1][0] * Fz, n = Q[0][1] * Fx + Q[1][1] * Fz;
  const Interval A(a - 0.006, a + 0.006), N(n - 0.003, n + 0.003);
  const RotatedHessians h =
      rotatedIrvineHessians(rotatedForceBox(A, N, Q), Interval(L0), Interval(1.0 / EA), w, Q);
  // The entries in the forces and the length, sampled over the box.
  for (int o = 0; o < 2; ++o) {
    double lo[2][3], hi[2][3], largest = 0;
    for (int m = 0; m < 2; ++m)
      for (int q = 0; q < 3; ++q) {
        lo[m][q] = 1e300;
        hi[m][q] = -1e300;
        for (int i = 0; i <= 6; ++i)
          for (int k = 0; k <= 6; ++k) {
            const double v[4] = {A.lo + i * A.width() / 6, N.lo + k * N.width() / 6, L0, 1.0 / EA};
            const double x = rotatedPointHessians(v, w, Q)[o][m][q];
            lo[m][q] = std::min(lo[m][q], x);
            hi[m][q] = std::max(hi[m][q], x);
            largest = std::max(largest, std::abs(x));
          }
      }
    // One slope span over the whole turn gave entries 10 to 40 times the largest one ([-24.8,
    // 17.5] about -2.99); in spans of the slopes each is within a fifth of it.
    for (int m = 0; m < 2; ++m)
      for (int q = 0; q < 3; ++q)
        EXPECT_LT(h[o][m][q].width(), 0.2 * largest)
            << "output " << o << " d2/d" << m << "d" << q << ": " << h[o][m][q] << " sampled ["
            << lo[m][q] << ", " << hi[m][q] << "]";
  }
}

}  // namespace
}  // namespace cdpr
