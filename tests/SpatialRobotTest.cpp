// The 8-cable spatial robot (CoGiRo geometry): IK then DK returns the pose.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "kinematics/Continuation.hpp"
#include "kinematics/DirectKinematics.hpp"
#include "kinematics/InverseKinematics.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {
namespace {

class SpatialPoses : public ::testing::TestWithParam<std::array<double, 6>> {};

TEST_P(SpatialPoses, InverseThenDirectKinematicsReturnsThePose) {
  const CaseDefinition c = loadCase(test::dataPath("cases/cogiro8-dyneema-E.json"));
  const auto& q = GetParam();
  const Eigen::VectorXd pose = Eigen::Map<const Eigen::VectorXd>(q.data(), 6);
  const NominalSolution s = solveInverseKinematics(c.robot, pose, c.closure);
  for (int i = 0; i < 8; ++i) EXPECT_GT(s.configuration.forces(i, 0), 0);
  // The closure holds: 400 N at the platform end of cables 1 and 2.
  for (int i = 0; i < 2; ++i)
    EXPECT_NEAR(tensionAtPlatform(s.configuration.forces(i, 0), s.configuration.forces(i, 1)),
                400.0, 1e-9);

  // DK with the IK lengths, from a start 5 cm and 0.02 rad away with 10 % wrong forces.
  const SquareSystem system(c.robot, s.scaling);
  Configuration start = s.configuration;
  for (int j = 0; j < 6; ++j) start.pose[j] += (j < 3 ? 0.05 : 0.02) * (j % 2 ? -1 : 1);
  start.forces *= 1.1;
  Eigen::VectorXd u = system.toScaled(start);
  const NewtonReport r = solveDirectKinematics(system, s.parameters, u);
  ASSERT_TRUE(r.converged) << r.message;
  const Configuration back = system.fromScaled(u);
  EXPECT_LT((back.pose - pose).cwiseAbs().maxCoeff(), 1e-10);
  EXPECT_LT((back.forces - s.configuration.forces).cwiseAbs().maxCoeff(), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Poses, SpatialPoses,
                         ::testing::Values(std::array<double, 6>{0, 0, 2, 0, 0, 0},
                                           std::array<double, 6>{0.8, -0.5, 2.4, 0.03, -0.02, 0.05},
                                           std::array<double, 6>{-1.5, 1.0, 1.5, -0.04, 0.05,
                                                                 -0.1}));

TEST(SpatialRobot, WeakerCablesLowerThePlatform) {
  // Softer cables stretch more: with every E at 0.8 E the platform hangs lower.
  const ExtremaProblem p = test::problemOf("cogiro8-dyneema-E");
  const SquareSystem system(p.robot, p.nominal.scaling);
  CableParameters soft = p.nominal.parameters;
  for (auto& E : soft.E) E *= 0.8;
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, soft);
  const Configuration c = system.fromScaled(u);
  EXPECT_LT(c.pose[2], p.nominal.configuration.pose[2] - 1e-4);
  // An independent estimate of the size: each cable stretches by 0.25 T L0 / EA more (its
  // compliance grows by 25 %), which a cable rising at sin(elevation) turns into a drop of
  // stretch / sin(elevation); the eight cables share it.
  double drop = 0;
  for (int i = 0; i < 8; ++i) {
    const auto& F = p.nominal.configuration.forces;
    const double T = std::hypot(F(i, 0), F(i, 1));
    const double stretch = 0.25 * T * p.nominal.parameters.L0[i] / p.robot.cables[i].stiffness();
    drop += stretch / (std::abs(F(i, 1)) / T) / 8.0;
  }
  EXPECT_NEAR(p.nominal.configuration.pose[2] - c.pose[2], drop, 0.25 * drop);
}

}  // namespace
}  // namespace cdpr
