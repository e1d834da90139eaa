// The tube proof encloses the robot's branch over parameter boxes, and its sensitivities.
#include <gtest/gtest.h>

#include <random>

#include "TestData.hpp"
#include "certify/BranchTube.hpp"
#include "kinematics/Continuation.hpp"

namespace cdpr {
namespace {

struct TubeCase {
  const char* name;
  double relativeWidth;  // E in [(1 - r) E, E] for every cable
};

class BranchTubes : public ::testing::TestWithParam<TubeCase> {};

TEST_P(BranchTubes, EnclosesTheBranchAndItsSensitivities) {
  const ExtremaProblem p = test::problemOf(GetParam().name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  IntervalParameters P = pointParameters(p.nominal.parameters);
  for (auto& E : P.E) E = Interval((1 - GetParam().relativeWidth) * E.lo, E.lo);
  const Eigen::VectorXd uMid = continueBranch(system, u0, p.nominal.parameters, midpoint(P));
  const auto tube = proveTube(system, P, uMid);
  ASSERT_TRUE(tube.has_value());
  const auto Y = sensitivityEnclosure(*tube, P);
  ASSERT_TRUE(Y.has_value());

  // Random parameters of the box, reached by the (estimated) continuation from the nominal:
  // the solution lies in the tube's slice, and the sensitivity, by central differences, in Y.
  std::mt19937 rng(3);
  const int n = system.cableCount(), N = system.size();
  for (int s = 0; s < 10; ++s) {
    CableParameters q = p.nominal.parameters;
    for (int i = 0; i < n; ++i)
      q.E[i] = P.E[i].lo + std::uniform_real_distribution<double>(0, 1)(rng) * P.E[i].width();
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, q);
    const IntervalVector slice = tube->enclosure(pointParameters(q));
    for (int j = 0; j < N; ++j) EXPECT_TRUE(slice[j].contains(u[j])) << s << " " << j;
    for (int i = 0; i < n; ++i) {
      const double h = 1e-4 * P.E[i].width();
      CableParameters a = q, b = q;
      a.E[i] -= h;
      b.E[i] += h;
      const Eigen::VectorXd du =
          (continueBranch(system, u, q, b) - continueBranch(system, u, q, a));
      for (int j = 0; j < system.dof(); ++j) {
        const Interval& y = (*Y)(j, n + i);
        const double fd = du[j] / (2 * h), slack = 1e-6 * y.magnitude();
        EXPECT_LE(y.lo - slack, fd) << s << " " << i << " " << j;
        EXPECT_GE(y.hi + slack, fd) << s << " " << i << " " << j;
      }
    }
  }
  // Proven signs: every pose coordinate of these cases is monotone in every E_i on the box.
  for (int j = 0; j < system.dof(); ++j)
    for (int i = 0; i < n; ++i) {
      const Interval& y = (*Y)(j, n + i);
      EXPECT_TRUE(y.lo > 0 || y.hi < 0) << j << " " << i << " " << y;
    }

  // A tube over a sub-box, around its own solution, follows the same branch.
  IntervalParameters Q = P;
  for (auto& E : Q.E) E = Interval(E.mid(), E.hi);
  const Eigen::VectorXd uQ = continueBranch(system, uMid, midpoint(P), midpoint(Q));
  const auto inner = proveTube(system, Q, uQ);
  ASSERT_TRUE(inner.has_value());
  EXPECT_TRUE(followsBranch(*inner, *tube));
  // The remainder shrinks with the box: it is of second order.
  for (int j = 0; j < system.dof(); ++j)
    EXPECT_LT(inner->W[j].width(), 0.5 * tube->W[j].width()) << j;
}

INSTANTIATE_TEST_SUITE_P(Cases, BranchTubes,
                         ::testing::Values(TubeCase{"paper-nitrile-1kg", 0.02},
                                           TubeCase{"paper-aramid-1kg", 0.05}),
                         [](const auto& info) {
                           return std::string(info.param.name).substr(6, 6);
                         });

TEST(BranchTube, AtAPointEnclosesTheSolutionAndItsSensitivityWithoutSecondDerivatives) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const CableParameters& q = p.nominal.parameters;
  const Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
  const IntervalParameters P = pointParameters(q);
  const auto tube = proveTube(system, P, u);
  ASSERT_TRUE(tube.has_value());
  EXPECT_EQ(tube->enclosures, 0);
  const IntervalVector U = tube->enclosure(P);
  for (int j = 0; j < system.size(); ++j) {
    EXPECT_TRUE(U[j].contains(u[j])) << j;
    EXPECT_LT(U[j].width(), 1e-9 * (1 + std::abs(u[j]))) << j;
  }
  // du/dE by central differences of the branch, inside the tube's enclosure of it.
  const auto Y = sensitivityEnclosure(*tube, P);
  ASSERT_TRUE(Y.has_value());
  const int n = system.cableCount();
  for (int i = 0; i < n; ++i) {
    const double h = 1e-5 * q.E[i];
    CableParameters a = q, b = q;
    a.E[i] -= h;
    b.E[i] += h;
    const Eigen::VectorXd du = continueBranch(system, u, q, b) - continueBranch(system, u, q, a);
    for (int j = 0; j < system.dof(); ++j) {
      const Interval& y = (*Y)(j, n + i);
      const double fd = du[j] / (2 * h), slack = 1e-6 * y.magnitude();
      EXPECT_LE(y.lo - slack, fd) << i << " " << j;
      EXPECT_GE(y.hi + slack, fd) << i << " " << j;
      EXPECT_LT(y.width(), 1e-6 * y.magnitude()) << i << " " << j;
    }
  }
}

TEST(BranchTube, HasNoOffsetAlongTheParametersItsBoxHoldsAtAPoint) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  const int n = system.cableCount();
  IntervalParameters moduli = pointParameters(p.nominal.parameters), lengths = moduli;
  for (auto& E : moduli.E) E = Interval(0.98 * E.lo, E.lo);
  for (auto& L0 : lengths.L0) L0 = Interval(L0.lo - 1e-4, L0.lo + 1e-4);
  for (const IntervalParameters* P : {&moduli, &lengths}) {
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, midpoint(*P));
    const auto tube = proveTube(system, *P, u);
    ASSERT_TRUE(tube.has_value());
    const std::vector<Interval> d = tube->offsets(*P);
    for (int k = 0; k < 2 * n; ++k) {
      const bool fixed = k < n ? P->L0[k].isPoint() : P->E[k - n].isPoint();
      EXPECT_EQ(fixed, exactlyZero(d[k])) << k << " " << d[k];
    }
  }
  // A vertex of the moduli's box is a point whose compliance is not the centre's.
  IntervalParameters vertex = moduli;
  for (auto& E : vertex.E) E = Interval(E.lo);
  const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, midpoint(moduli));
  const auto tube = proveTube(system, moduli, u);
  ASSERT_TRUE(tube.has_value());
  const std::vector<Interval> d = tube->offsets(vertex);
  for (int i = 0; i < n; ++i) EXPECT_GT(d[n + i].lo, 0) << i;
}

TEST(BranchTube, RefusesABoxWhereTheLowerCablesMayGoSlack) {
  // The lower cables of the stiff robot up to 20 cm longer: no proof (a tube would have to hold
  // Fx <= 0), never a claim.
  const ExtremaProblem p = test::problemOf("paper-aramid-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  IntervalParameters P = pointParameters(p.nominal.parameters);
  for (int i : {2, 3}) P.L0[i] = Interval(P.L0[i].lo, P.L0[i].lo + 0.2);
  EXPECT_FALSE(proveTube(system, P, u0).has_value());
}

}  // namespace
}  // namespace cdpr
