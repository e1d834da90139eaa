// Krawczyk proves and encloses known solutions, and refuses boxes without one.
#include <gtest/gtest.h>

#include <random>

#include "TestData.hpp"
#include "certify/Krawczyk.hpp"
#include "kinematics/Continuation.hpp"

namespace cdpr {
namespace {

TEST(Krawczyk, ProvesAndEnclosesTheNominalSolution) {
  for (const char* name : {"paper-nitrile-1kg", "paper-aramid-1kg", "cogiro8-dyneema-E"}) {
    const ExtremaProblem p = test::problemOf(name);
    const SquareSystem system(p.robot, p.nominal.scaling);
    const Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
    const IntervalParameters P = pointParameters(p.nominal.parameters);
    IntervalVector U(u.size());
    for (int j = 0; j < u.size(); ++j) U[j] = Interval(u[j] - 1e-6, u[j] + 1e-6);
    const KrawczykResult r = krawczykTest(system, U, P);
    ASSERT_TRUE(r.proven()) << name;
    for (int j = 0; j < u.size(); ++j) {
      EXPECT_TRUE(r.enclosure[j].contains(u[j])) << name << " " << j;
      EXPECT_LT(r.enclosure[j].width(), 0.5 * U[j].width()) << name << " " << j;  // contracts
    }
    // Applied to its own enclosure, Krawczyk tightens it to rounding level: the pose to 1e-12,
    // the forces of stiff cables (nearly undetermined by lengths) to 1e-10, scaled.
    const auto tight = encloseSolutions(system, u, P);
    ASSERT_TRUE(tight.has_value()) << name;
    for (int j = 0; j < u.size(); ++j) {
      EXPECT_TRUE(tight->enclosure[j].contains(u[j])) << name << " " << j;
      EXPECT_LT(tight->enclosure[j].width(), j < system.dof() ? 1e-12 : 1e-10) << name << " " << j;
    }
  }
}

TEST(Krawczyk, RefusesABoxWithoutASolution) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
  const IntervalParameters P = pointParameters(p.nominal.parameters);
  // The same small box, moved 1 cm off the solution in x.
  IntervalVector U(u.size());
  for (int j = 0; j < u.size(); ++j) U[j] = Interval(u[j] - 1e-6, u[j] + 1e-6);
  const double shift = 0.01 / p.nominal.scaling.length;
  U[0] = Interval(u[0] + shift - 1e-6, u[0] + shift + 1e-6);
  const KrawczykResult r = krawczykTest(system, U, P);
  EXPECT_EQ(r.outcome, KrawczykResult::Outcome::NoSolution);
}

TEST(Krawczyk, EnclosesTheBranchOverAParameterBox) {
  // Nitrile, every E in [4.975e6, 5e6]: one proven box holds the robot's solution for all of
  // them. (A box hull of the branch closes up to about 1.5 % here; BranchTube, which follows the
  // branch's tangent, goes further.)
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  IntervalParameters P = pointParameters(p.nominal.parameters);
  for (auto& E : P.E) E = Interval(4.975e6, 5e6);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  const Eigen::VectorXd uMid = continueBranch(system, u0, p.nominal.parameters, midpoint(P));
  const auto r = encloseSolutions(system, uMid, P);
  ASSERT_TRUE(r.has_value());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> E(4.975e6, 5e6);
  for (int k = 0; k < 30; ++k) {
    CableParameters q = p.nominal.parameters;
    for (auto& e : q.E) e = E(rng);
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, q);
    for (int j = 0; j < u.size(); ++j) EXPECT_TRUE(r->enclosure[j].contains(u[j])) << j;
  }
}

}  // namespace
}  // namespace cdpr
