// Inverse and direct kinematics and continuation on the example robot (model.md section 5).
#include <gtest/gtest.h>

#include <cmath>

#include "TestData.hpp"
#include "kinematics/Continuation.hpp"
#include "kinematics/DirectKinematics.hpp"
#include "kinematics/InverseKinematics.hpp"
#include "model/IrvineCable.hpp"

namespace cdpr {
namespace {

struct IkRow {
  const char* material;
  double L0_1, L0_3, Fx_1, Fx_3;
  friend std::ostream& operator<<(std::ostream& o, const IkRow& r) { return o << r.material; }
};

// model.md section 5, mass 1 kg, closure Fz_1 = -20 N.
constexpr IkRow kIkTable[] = {
    {"nitrile", 1.393880437, 1.152156067, 11.11711595, 9.870404926},
    {"nylon", 1.632502467, 1.290704179, 11.24414929, 9.755945322},
    {"aramid", 1.632771468, 1.290850169, 11.24429123, 9.755823835},
};

class InverseKinematicsTable : public ::testing::TestWithParam<IkRow> {};

TEST_P(InverseKinematicsTable, MatchesTheSpecification) {
  const IkRow& row = GetParam();
  const NominalSolution s = test::problemOf(std::string("paper-") + row.material + "-1kg").nominal;
  const auto& F = s.configuration.forces;
  const auto& L0 = s.parameters.L0;
  EXPECT_NEAR(L0[0], row.L0_1, 2e-9);
  EXPECT_NEAR(L0[1], row.L0_1, 2e-9);  // symmetry
  EXPECT_NEAR(L0[2], row.L0_3, 2e-9);
  EXPECT_NEAR(L0[3], row.L0_3, 2e-9);
  EXPECT_NEAR(F(0, 0), row.Fx_1, 2e-8);
  EXPECT_NEAR(F(2, 0), row.Fx_3, 2e-8);
  EXPECT_NEAR(F(0, 1), -20.0, 1e-10);  // the closure
  // Statics: 2 Fz_1 + 2 Fz_3 + m g = 0 upwards, so Fz_3 = (40 - 9.81) / 2.
  EXPECT_NEAR(F(2, 1), 15.095, 1e-9);
  EXPECT_NEAR(F(3, 1), 15.095, 1e-9);
  for (int i = 0; i < 4; ++i) EXPECT_GT(F(i, 0), 0);
  EXPECT_LT(s.report.residual, 1e-13);
  // The pose is the one asked for: IK does not move the platform.
  EXPECT_EQ(s.configuration.pose, Eigen::Vector3d(0, -0.2, 0));
}

INSTANTIATE_TEST_SUITE_P(Materials, InverseKinematicsTable, ::testing::ValuesIn(kIkTable),
                         [](const auto& info) { return std::string(info.param.material); });

TEST(InverseKinematics, IdealCablesGiveTheRigidLengths) {
  // mu = 0 and E -> infinity: the unstretched lengths are the straight distances A_i B_i.
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nylon-1kg.json"));
  for (auto& cable : c.robot.cables) {
    cable.linearDensity = 0;
    cable.youngModulus = std::numeric_limits<double>::infinity();
  }
  const NominalSolution s = solveInverseKinematics(c.robot, c.pose, c.closure);
  EXPECT_NEAR(s.parameters.L0[0], 1.63248277, 5e-9);
  EXPECT_NEAR(s.parameters.L0[1], 1.63248277, 5e-9);
  EXPECT_NEAR(s.parameters.L0[2], 1.29034879, 5e-9);
  EXPECT_NEAR(s.parameters.L0[3], 1.29034879, 5e-9);
}

TEST(InverseKinematics, EveryClosureKindReproducesTheSameSolution) {
  const CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  const NominalSolution ref = solveInverseKinematics(c.robot, c.pose, c.closure);
  const double Fx = ref.configuration.forces(0, 0), Fz = ref.configuration.forces(0, 1);
  const double L0 = ref.parameters.L0[0], w = c.robot.weightPerLength(0);
  const std::vector<ClosureCondition> closures{
      {0, ClosureKind::Fx, Fx},
      {0, ClosureKind::L0, L0},
      {0, ClosureKind::TensionA, tensionAtWinch(Fx, Fz, L0, w)},
      {0, ClosureKind::TensionB, tensionAtPlatform(Fx, Fz)},
      {2, ClosureKind::Fz, ref.configuration.forces(2, 1)},
  };
  for (const auto& closure : closures) {
    const NominalSolution s = solveInverseKinematics(c.robot, c.pose, {closure});
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(s.parameters.L0[i], ref.parameters.L0[i], 1e-10) << closureKey(closure.kind);
      EXPECT_NEAR(s.configuration.forces(i, 0), ref.configuration.forces(i, 0), 1e-8);
      EXPECT_NEAR(s.configuration.forces(i, 1), ref.configuration.forces(i, 1), 1e-8);
    }
  }
}

TEST(InverseKinematics, RefusesIllPosedClosures) {
  const CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  EXPECT_THROW(solveInverseKinematics(c.robot, c.pose, {}), ModelError);
  // Fz_1 = +20 N would make the upper cable push the platform.
  try {
    solveInverseKinematics(c.robot, c.pose, {{0, ClosureKind::Fz, 20.0}});
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("non-positive tension"), std::string::npos) << e.what();
  }
}

TEST(InverseKinematics, RefusesAPlatformItsCablesOutweigh) {
  // 50 g on the example's heavy cables (3.5 N each), closure Fz_1 = -1 N: a lower cable would
  // need to push. The rigid start, which hangs half of each cable's weight on the platform as the
  // sagging model does, says so before Newton is tried.
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nylon-1kg.json"));
  c.robot.mass = 0.05;
  try {
    solveInverseKinematics(c.robot, c.pose, {{0, ClosureKind::Fz, -1.0}});
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("non-positive tension in cable 3"), std::string::npos)
        << e.what();
  }
}

TEST(InverseKinematics, VerticalCableIsAnErrorNotANaN) {
  const CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  Eigen::VectorXd pose(3);
  pose << -0.75, -0.2, 0.0;  // B_1 right below A_1
  try {
    solveInverseKinematics(c.robot, pose, c.closure);
    FAIL() << "expected a ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("vertical"), std::string::npos) << e.what();
  }
}

TEST(DirectKinematics, ReturnsToTheNominalPoseFromAPerturbedStart) {
  const ExtremaProblem p = test::problemOf("paper-nylon-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  Configuration start = p.nominal.configuration;
  start.pose += Eigen::Vector3d(0.01, -0.02, 0.03);
  start.forces *= 1.2;
  Eigen::VectorXd u = system.toScaled(start);
  const NewtonReport r = solveDirectKinematics(system, p.nominal.parameters, u);
  ASSERT_TRUE(r.converged) << r.message;
  const Configuration c = system.fromScaled(u);
  EXPECT_LT((c.pose - p.nominal.configuration.pose).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_LT((c.forces - p.nominal.configuration.forces).cwiseAbs().maxCoeff(), 1e-7);
}

TEST(DirectKinematics, RefusesAStartWithPushingCables) {
  // model.md's first trap: from lower-cable tensions of the wrong sign, Newton would converge
  // to a spurious solution with Fx_3 = Fx_4 = -10.45 N. Such a start is refused.
  const ExtremaProblem p = test::problemOf("paper-nylon-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  Configuration start = p.nominal.configuration;
  start.forces(2, 0) = start.forces(3, 0) = -10.45;
  Eigen::VectorXd u = system.toScaled(start);
  const NewtonReport r = solveDirectKinematics(system, p.nominal.parameters, u);
  EXPECT_FALSE(r.converged);
  EXPECT_NE(r.message.find("push"), std::string::npos) << r.message;
}

TEST(Kinematics, BehaveFromGramsToTonnes) {
  // Forces from about 1 N to 1e5 N (platform of 0.05 kg to 5 t; closure and cable weight scaled
  // with the mass, else light platforms have no solution: their cables outweigh them) and
  // stiffnesses EA from 1e2 N to 1e7 N: IK converges, and one certified continuation
  // (E_1 to 0.8 E_1) keeps the residual at rounding level.
  for (double mass : {0.05, 1.0, 100.0, 5000.0})
    for (double EA : {1e2, 1e4, 1e7}) {
      CaseDefinition c = loadCase(test::dataPath("cases/paper-nylon-1kg.json"));
      c.robot.mass = mass;
      for (auto& cable : c.robot.cables) {
        cable.youngModulus = EA / cable.area();
        cable.linearDensity *= mass;
      }
      c.closure = {{0, ClosureKind::Fz, -20.0 * mass}};
      const NominalSolution s = solveInverseKinematics(c.robot, c.pose, c.closure);
      EXPECT_LT(s.report.residual, 1e-13) << mass << " kg, EA " << EA;
      const SquareSystem system(c.robot, s.scaling);
      CableParameters soft = s.parameters;
      soft.E[0] *= 0.8;
      const Eigen::VectorXd u =
          continueBranch(system, system.toScaled(s.configuration), s.parameters, soft);
      Eigen::VectorXd H;
      system.residual(u, soft, H);
      EXPECT_LT(H.cwiseAbs().maxCoeff(), 1e-12) << mass << " kg, EA " << EA;
    }
}

TEST(InverseKinematics, ExternalWrenchActsLikeTheWeight) {
  // A massless platform loaded by (0, -m g) at its centre of mass hangs as a platform of mass m.
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  const NominalSolution ref = solveInverseKinematics(c.robot, c.pose, c.closure);
  c.robot.externalForce = {0, 0, -c.robot.mass * c.robot.gravity};
  c.robot.mass = 0;
  const NominalSolution s = solveInverseKinematics(c.robot, c.pose, c.closure);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(s.parameters.L0[i], ref.parameters.L0[i], 1e-12);
  // An external moment about y turns the balance: the cable forces change.
  c.robot.externalMoment = {0, 0.5, 0};
  const NominalSolution m = solveInverseKinematics(c.robot, c.pose, c.closure);
  EXPECT_GT(std::abs(m.parameters.L0[0] - m.parameters.L0[1]), 1e-3);
}

TEST(Continuation, ThereAndBackIsTheIdentityAndMatchesADirectSolve) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  CableParameters target = p.nominal.parameters;
  target.E = {4.1e6, 4.5e6, 4.9e6, 5e6};
  target.L0[2] += 0.01;
  ContinuationStats stats;
  const Eigen::VectorXd u1 = continueBranch(system, u0, p.nominal.parameters, target, {}, &stats);
  const Eigen::VectorXd back = continueBranch(system, u1, target, p.nominal.parameters);
  EXPECT_LT((back - u0).cwiseAbs().maxCoeff(), 1e-11);
  EXPECT_GT(stats.acceptedSteps, 0);
  EXPECT_LE(stats.largestH, 0.5);
  // Newton straight from the nominal solution at the target finds the same (nearby) solution.
  Eigen::VectorXd direct = u0;
  ASSERT_TRUE(solveDirectKinematics(system, target, direct).converged);
  EXPECT_LT((direct - u1).cwiseAbs().maxCoeff(), 1e-11);
  Eigen::VectorXd H;
  system.residual(u1, target, H);
  EXPECT_LT(H.cwiseAbs().maxCoeff(), 1e-12);
}

TEST(Continuation, WithoutKantorovichStepsReachesTheSameSolution) {
  // The cover's short moves from a box's centre to a piece's: the corrector alone accepts the
  // steps, and the solution is the one the tested continuation reaches (CoGiRo, every L0 moved
  // by a quarter of the +-2 mm box, and the paper's nitrile robot).
  for (const std::string name : {"cogiro8-dyneema-L0-2mm", "paper-nitrile-1kg"}) {
    const ExtremaProblem p = test::problemOf(name);
    const SquareSystem system(p.robot, p.nominal.scaling);
    const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
    CableParameters target = p.nominal.parameters;
    for (std::size_t i = 0; i < target.L0.size(); ++i) target.L0[i] += (i % 2 ? 5e-4 : -5e-4);
    ContinuationOptions untested;
    untested.kantorovichSteps = false;
    ContinuationStats stats;
    const Eigen::VectorXd tested = continueBranch(system, u0, p.nominal.parameters, target);
    const Eigen::VectorXd u =
        continueBranch(system, u0, p.nominal.parameters, target, untested, &stats);
    EXPECT_LT((u - tested).cwiseAbs().maxCoeff(), 1e-11) << name;
    EXPECT_GT(stats.acceptedSteps, 0) << name;
    EXPECT_EQ(stats.largestH, 0.0) << name;  // no test was made
    Eigen::VectorXd H;
    system.residual(u, target, H);
    EXPECT_LT(H.cwiseAbs().maxCoeff(), 1e-12) << name;
  }
}

TEST(Continuation, ReportsASlackCableAsABranchLost) {
  // Stiff massless cables: the other three cables hold the platform nearly still, so a lower
  // cable 5 cm longer than its chord is slack, and no solution with Fx > 0 exists there.
  CaseDefinition c = loadCase(test::dataPath("cases/paper-aramid-1kg.json"));
  for (auto& cable : c.robot.cables) cable.linearDensity = 0;
  const ExtremaProblem p = buildProblem(c);
  const SquareSystem system(p.robot, p.nominal.scaling);
  CableParameters target = p.nominal.parameters;
  target.L0[2] += 0.05;
  ContinuationOptions options;
  options.minimumStep = 1e-5;
  try {
    continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, target,
                   options);
    FAIL() << "expected BranchLost";
  } catch (const BranchLost& e) {
    EXPECT_NE(std::string(e.what()).find("cable 3"), std::string::npos) << e.what();
  }
}

TEST(InverseKinematics, TheClosureFamilyIsFollowedNotColdStarted) {
  // model.md section 6: nitrile, 1 kg, Fz_1 = -14 N, where a cold start of another
  // implementation landed on a spurious solution with a lower cable hanging 15 m long. The
  // continuation from Fz_1 = -20 N stays on the family, and back again it returns the nominal
  // solution of the table.
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const Eigen::VectorXd pose = p.nominal.configuration.pose;
  std::vector<ClosureCondition> closure{{0, ClosureKind::Fz, -20.0}};
  const NominalSolution moved = continueClosure(p.robot, p.nominal, closure, 0, -14.0);
  EXPECT_NEAR(moved.configuration.forces(0, 1), -14.0, 1e-10);
  for (int i = 0; i < 4; ++i) {
    EXPECT_GT(moved.configuration.forces(i, 0), 1.0) << i;
    EXPECT_LT(moved.parameters.L0[i], 1.7) << i;  // no cable hangs: the chords are 1.63 and 1.29
  }
  // Statics: 2 Fz_1 + 2 Fz_3 = m g, the lengths those of a less tensioned, longer robot.
  EXPECT_NEAR(moved.configuration.forces(2, 1), (28.0 - 9.81) / 2, 1e-9);
  EXPECT_GT(moved.parameters.L0[0], kIkTable[0].L0_1);
  EXPECT_EQ(moved.configuration.pose, pose);
  // This project's cold start (from the rigid model's tensions) finds the same solution there.
  const NominalSolution cold = solveInverseKinematics(p.robot, pose, {{0, ClosureKind::Fz, -14.0}});
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(cold.parameters.L0[i], moved.parameters.L0[i], 1e-9);
  // Back to Fz_1 = -20 N: the table's solution.
  closure[0].value = -14.0;
  const NominalSolution back = continueClosure(p.robot, moved, closure, 0, -20.0);
  EXPECT_NEAR(back.parameters.L0[0], kIkTable[0].L0_1, 2e-9);
  EXPECT_NEAR(back.parameters.L0[2], kIkTable[0].L0_3, 2e-9);
  EXPECT_NEAR(back.configuration.forces(2, 0), kIkTable[0].Fx_3, 2e-8);
}

TEST(InverseKinematics, TheClosureFamilyEndsWhereACableGoesSlack) {
  // Fz_1 towards 0: the upper cables stop holding the platform, the family ends with a message.
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  try {
    continueClosure(p.robot, p.nominal, {{0, ClosureKind::Fz, -20.0}}, 0, 5.0);
    FAIL() << "the family does not reach Fz_1 = +5 N";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("IK family"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cdpr
