// The model evaluated in intervals encloses its floating-point evaluations.
#include <gtest/gtest.h>

#include <random>

#include "TestData.hpp"
#include "certify/IntervalSystem.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {
namespace {

// Floating-point evaluations carry their own rounding: allow a few ulps of it.
::testing::AssertionResult nearlyContains(const Interval& box, double x) {
  const double slack = 1e-13 * (std::abs(x) + 1e-300);
  if (box.lo - slack <= x && x <= box.hi + slack) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << box << " misses " << x;
}

TEST(IntervalModel, IrvineEndPointEnclosesPointEvaluations) {
  std::mt19937 rng(11);
  auto uniform = [&](double a, double b) {
    return std::uniform_real_distribution<double>(a, b)(rng);
  };
  auto inside = [&](const Interval& x) { return x.lo + uniform(0, 1) * (x.hi - x.lo); };
  for (int trial = 0; trial < 2000; ++trial) {
    const double w0 = trial % 5 == 0 ? 0.0 : uniform(0.01, 3.0);
    const double rel = std::pow(10.0, uniform(-8, -2));
    auto around = [&](double c) { return Interval(c * (1 - rel), c * (1 + rel)); };
    const Interval Fx = around(uniform(0.5, 200)), L0 = around(uniform(0.3, 5));
    const Interval Fz(uniform(-100, 100));
    const Interval Fzb = Fz + Interval(-rel * 50, rel * 50);  // may straddle w L0 / 2 and 0
    const Interval EA = around(std::pow(10.0, uniform(2, 7)));
    const Interval w = w0 == 0 ? Interval(0.0) : around(w0);
    const auto box = irvineEndPoint(Fx, Fzb, L0, EA, w);
    ASSERT_TRUE(box.x.isFinite() && box.z.isFinite());
    for (int k = 0; k < 10; ++k) {
      const double fx = inside(Fx), fz = inside(Fzb), l0 = inside(L0), ea = inside(EA),
                   ww = inside(w);
      const auto p = irvineEndPoint(fx, fz, l0, ea, ww);
      ASSERT_TRUE(nearlyContains(box.x, p.x)) << "x at Fx " << fx << " Fz " << fz;
      ASSERT_TRUE(nearlyContains(box.z, p.z)) << "z at Fx " << fx << " Fz " << fz;
    }
  }
}

TEST(IntervalModel, PointIntervalsGiveTightEnclosures) {
  const auto p = irvineEndPoint(Interval(11.117), Interval(-20.0), Interval(1.39388),
                                Interval(141.37), Interval(2.1768));
  EXPECT_LT(p.x.width(), 1e-14);
  EXPECT_LT(p.z.width(), 1e-14);
  const auto q = irvineEndPoint(11.117, -20.0, 1.39388, 141.37, 2.1768);
  EXPECT_TRUE(p.x.contains(q.x) || nearlyContains(p.x, q.x));
}

TEST(IntervalModel, JacobianEnclosureContainsPointJacobians) {
  for (const char* name : {"paper-nitrile-1kg", "cogiro8-dyneema-E"}) {
    const ExtremaProblem p = test::problemOf(name);
    const SquareSystem system(p.robot, p.nominal.scaling);
    const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
    IntervalVector U(u0.size());
    for (int j = 0; j < u0.size(); ++j) U[j] = Interval(u0[j] - 1e-4, u0[j] + 1e-4);
    IntervalParameters P = pointParameters(p.nominal.parameters);
    for (auto& E : P.E) E = Interval(0.8 * E.lo, E.hi);
    IntervalMatrix Hp;
    const IntervalMatrix Hu = jacobianEnclosure(system, U, P, &Hp);
    const IntervalVector H = residualEnclosure(system, U, P);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> t(0, 1);
    for (int k = 0; k < 50; ++k) {
      Eigen::VectorXd u(u0.size());
      for (int j = 0; j < u.size(); ++j) u[j] = U[j].lo + t(rng) * U[j].width();
      CableParameters q = p.nominal.parameters;
      for (std::size_t i = 0; i < q.E.size(); ++i) q.E[i] = P.E[i].lo + t(rng) * P.E[i].width();
      Eigen::VectorXd h;
      Eigen::MatrixXd J, Jp;
      system.linearize(u, q, h, J, &Jp);
      for (int r = 0; r < J.rows(); ++r) {
        ASSERT_TRUE(nearlyContains(H[r], h[r])) << name << " row " << r;
        for (int c = 0; c < J.cols(); ++c)
          ASSERT_TRUE(nearlyContains(Hu(r, c), J(r, c))) << r << "," << c;
        for (int c = 0; c < Jp.cols(); ++c)
          ASSERT_TRUE(nearlyContains(Hp(r, c), Jp(r, c))) << r << "," << c;
      }
    }
  }
}

}  // namespace
}  // namespace cdpr
