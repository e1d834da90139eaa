// The second-order jet (model/SecondOrderJet.hpp) against a dual of duals: the same value, first
// and second derivatives in doubles, and in intervals an enclosure of the nested duals' second
// derivatives at points of the box.
#include <gtest/gtest.h>

#include <random>

#include "interval/Interval.hpp"
#include "model/SecondOrderJet.hpp"

namespace cdpr {
namespace {

constexpr int kVariables = 4;

// Every operation the jet defines, on four variables.
template <typename T>
T composite(const std::array<T, kVariables>& x) {
  using std::sqrt;
  const SinCos<T> t = sinCos(x[2]);
  const T r = sqrt(x[0] * x[0] + x[1] * x[1]);
  return x[0] * x[1] / (x[3] + 2.0) + r * t.cos - 3.0 * t.sin / r + (1.0 - x[3]) * 0.5 -
         2.0 / (x[0] + x[3] * x[1] + 4.0);
}

using Jet = SecondOrderJet<double, kVariables>;
using Nested = Dual<Dual<double, kVariables>, kVariables>;

Nested nestedVariable(double x, int k) {
  Nested r(Dual<double, kVariables>::variable(x, k));
  r.d[k] = Dual<double, kVariables>(1.0);
  return r;
}

TEST(SecondOrderJet, AgreesWithADualOfDualsInDoubles) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(0.5, 1.5);
  for (int trial = 0; trial < 50; ++trial) {
    std::array<double, kVariables> x;
    for (double& v : x) v = unit(rng);
    std::array<Jet, kVariables> jx;
    std::array<Nested, kVariables> nx;
    for (int k = 0; k < kVariables; ++k) {
      jx[k] = Jet(x[k]);
      jx[k].g[k] = 1.0;
      nx[k] = nestedVariable(x[k], k);
    }
    const Jet j = composite(jx);
    const Nested n = composite(nx);
    EXPECT_NEAR(j.v, n.v.v, 1e-13 * (1 + std::abs(n.v.v)));
    for (int a = 0; a < kVariables; ++a) {
      EXPECT_NEAR(j.g[a], n.v.d[a], 1e-12 * (1 + std::abs(n.v.d[a])));
      for (int b = a; b < kVariables; ++b) {
        const double exact = n.d[a].d[b];
        EXPECT_NEAR(j.h[Jet::pair(a, b)], exact, 1e-11 * (1 + std::abs(exact))) << a << b;
      }
    }
  }
}

TEST(SecondOrderJet, InIntervalsEnclosesTheSecondDerivativesOverItsBox) {
  using IntervalJet = SecondOrderJet<Interval, kVariables>;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::array<Interval, kVariables> box{Interval(0.8, 0.9), Interval(1.1, 1.25),
                                             Interval(-0.3, 0.2), Interval(0.4, 0.45)};
  std::array<IntervalJet, kVariables> jx;
  for (int k = 0; k < kVariables; ++k) {
    jx[k] = IntervalJet(box[k]);
    jx[k].g[k] = Interval(1.0);
  }
  const IntervalJet j = composite(jx);
  for (int trial = 0; trial < 200; ++trial) {
    std::array<Nested, kVariables> nx;
    for (int k = 0; k < kVariables; ++k)
      nx[k] = nestedVariable(box[k].lo + unit(rng) * box[k].width(), k);
    const Nested n = composite(nx);
    EXPECT_TRUE(j.v.contains(n.v.v));
    for (int a = 0; a < kVariables; ++a) {
      EXPECT_TRUE(j.g[a].contains(n.v.d[a]));
      for (int b = a; b < kVariables; ++b)
        EXPECT_TRUE(j.h[IntervalJet::pair(a, b)].contains(n.d[a].d[b])) << a << b;
    }
  }
}

}  // namespace
}  // namespace cdpr
