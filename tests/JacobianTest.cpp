// Derivatives of the square systems against central finite differences, and the Lipschitz
// estimate and the Kantorovich test against what they claim.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <random>

#include "TestData.hpp"
#include "kinematics/Kantorovich.hpp"
#include "model/InverseKinematicsSystem.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {
namespace {

// Central differences of f: R^n -> R^m at x, step h_j = step * max(1, |x_j|).
template <typename F>
Eigen::MatrixXd finiteDifferences(const F& f, const Eigen::VectorXd& x, double step) {
  Eigen::VectorXd fp, fm;
  Eigen::MatrixXd J;
  for (int j = 0; j < x.size(); ++j) {
    const double h = step * std::max(1.0, std::abs(x[j]));
    Eigen::VectorXd xp = x, xm = x;
    xp[j] += h;
    xm[j] -= h;
    f(xp, fp);
    f(xm, fm);
    if (j == 0) J.resize(fp.size(), x.size());
    J.col(j) = (fp - fm) / (2 * h);
  }
  return J;
}

void expectClose(const Eigen::MatrixXd& exact, const Eigen::MatrixXd& approx, double rel) {
  ASSERT_EQ(exact.rows(), approx.rows());
  ASSERT_EQ(exact.cols(), approx.cols());
  const double scale = std::max(1.0, exact.cwiseAbs().maxCoeff());
  EXPECT_LT((exact - approx).cwiseAbs().maxCoeff(), rel * scale)
      << "exact\n"
      << exact << "\nfinite differences\n"
      << approx;
}

// A configuration off the solution, so that every term of the Jacobian matters.
Eigen::VectorXd perturbed(const SquareSystem& system, const NominalSolution& nominal) {
  Eigen::VectorXd u = system.toScaled(nominal.configuration);
  for (int j = 0; j < u.size(); ++j) u[j] += 0.01 * std::sin(1.0 + j);
  return u;
}

class SquareSystemDerivatives : public ::testing::TestWithParam<const char*> {};

TEST_P(SquareSystemDerivatives, JacobiansMatchFiniteDifferences) {
  const ExtremaProblem problem = test::problemOf(GetParam());
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  const CableParameters& p = problem.nominal.parameters;
  const Eigen::VectorXd u = perturbed(system, problem.nominal);
  Eigen::VectorXd H;
  Eigen::MatrixXd Hu, Hp;
  system.linearize(u, p, H, Hu, &Hp);

  Eigen::VectorXd H2;
  system.residual(u, p, H2);
  EXPECT_LT((H - H2).cwiseAbs().maxCoeff(), 1e-15 * std::max(1.0, H.cwiseAbs().maxCoeff()));

  expectClose(
      Hu,
      finiteDifferences(
          [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) { system.residual(x, p, r); }, u, 1e-6),
      1e-7);

  // L0 columns against finite differences.
  const int n = system.cableCount();
  const Eigen::VectorXd L0 = Eigen::Map<const Eigen::VectorXd>(p.L0.data(), n);
  const Eigen::MatrixXd HpL0 = finiteDifferences(
      [&](const Eigen::VectorXd& x, Eigen::VectorXd& r) {
        CableParameters pp = p;
        pp.L0.assign(x.data(), x.data() + n);
        system.residual(u, pp, r);
      },
      L0, 1e-6);
  for (int j = 0; j < n; ++j) {
    const double scale = Hp.col(j).cwiseAbs().maxCoeff();
    EXPECT_LT((Hp.col(j) - HpL0.col(j)).cwiseAbs().maxCoeff(), 1e-7 * scale) << "L0 column " << j;
  }
  // E columns exactly: x_r and z_r are linear in the compliance c = 1/EA, with slopes L0 Fx and
  // (Fz - w L0 / 2) L0, and dc/dE = -1 / (E^2 A0). Only cable i's two rows depend on E_i.
  const Configuration conf = system.fromScaled(u);
  for (int i = 0; i < n; ++i) {
    const double A0 = problem.robot.cables[i].area(), E = p.E[i],
                 w = problem.robot.weightPerLength(i);
    const double dc = -1.0 / (E * E * A0) / problem.nominal.scaling.length;
    Eigen::VectorXd expected = Eigen::VectorXd::Zero(system.size());
    expected[2 * i] = p.L0[i] * conf.forces(i, 0) * dc;
    expected[2 * i + 1] = (conf.forces(i, 1) - 0.5 * w * p.L0[i]) * p.L0[i] * dc;
    EXPECT_LT((Hp.col(n + i) - expected).cwiseAbs().maxCoeff(),
              1e-12 * expected.cwiseAbs().maxCoeff())
        << "E column " << i;
  }
}

// A frame of the Kantorovich norm: identity, or rotated force blocks with unequal weights.
NormFrame frameOf(const SquareSystem& system, bool rotated) {
  NormFrame T;
  T.poseWeights = Eigen::VectorXd::Ones(system.dof());
  for (int c = 0; c < system.cableCount(); ++c) {
    Eigen::Matrix2d B = Eigen::Matrix2d::Identity();
    if (rotated) {
      const double a = 0.3 + c, w1 = 0.5, w2 = 0.01;
      B << std::cos(a) * w1, -std::sin(a) * w2, std::sin(a) * w1, std::cos(a) * w2;
    }
    T.forceBlocks.push_back(B);
  }
  if (rotated) T.poseWeights *= 0.02;
  return T;
}

Eigen::MatrixXd denseFrame(const NormFrame& T) {
  const int dof = static_cast<int>(T.poseWeights.size());
  const int n = static_cast<int>(T.forceBlocks.size());
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(dof + 2 * n, dof + 2 * n);
  D.topLeftCorner(dof, dof) = T.poseWeights.asDiagonal();
  for (int c = 0; c < n; ++c) D.block<2, 2>(dof + 2 * c, dof + 2 * c) = T.forceBlocks[c];
  return D;
}

TEST_P(SquareSystemDerivatives, LipschitzEstimateBoundsTheChangeOfTheNewtonMatrix) {
  const ExtremaProblem problem = test::problemOf(GetParam());
  const SquareSystem system(problem.robot, problem.nominal.scaling);
  const CableParameters& p = problem.nominal.parameters;
  const Eigen::VectorXd u = system.toScaled(problem.nominal.configuration);
  Eigen::VectorXd H;
  Eigen::MatrixXd J0, J1;
  system.linearize(u, p, H, J0);
  const Eigen::MatrixXd M = J0.inverse();
  const ContractedHessians hessians = contractHessians(system.cableHessians(u, p), M);

  for (bool rotated : {false, true}) {
    const NormFrame T = frameOf(system, rotated);
    const Eigen::MatrixXd Td = denseFrame(T);
    const Eigen::MatrixXd Mw = T.toFrame(M);
    EXPECT_LT((Mw - Td.inverse() * M).cwiseAbs().maxCoeff(), 1e-9 * Mw.cwiseAbs().maxCoeff());
    const double omega = newtonLipschitzEstimate(hessians, T);
    // In w = T^-1 du: |Mw (J(u + e T d) - J(u)) T| / e for sign vectors d (|d| = 1) is never
    // above omega, and the largest of them is not far below it (the bound is not vacuous).
    std::mt19937 rng(7);
    std::bernoulli_distribution coin;
    double largest = 0;
    const double e = 1e-6;
    for (int trial = 0; trial < 200; ++trial) {
      Eigen::VectorXd d(u.size());
      for (int j = 0; j < d.size(); ++j) d[j] = coin(rng) ? 1.0 : -1.0;
      system.linearize(u + e * Td * d, p, H, J1);
      const double change = (Mw * (J1 - J0) * Td).cwiseAbs().rowwise().sum().maxCoeff() / e;
      EXPECT_LE(change, omega * (1 + 1e-4)) << (rotated ? "rotated" : "identity");
      largest = std::max(largest, change);
    }
    EXPECT_GT(largest, omega / 30) << "omega " << omega << (rotated ? " rotated" : " identity");
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, SquareSystemDerivatives,
                         ::testing::Values("paper-nitrile-1kg", "paper-aramid-1kg",
                                           "cogiro8-dyneema-E"));

TEST(InverseKinematicsSystem, JacobianMatchesFiniteDifferences) {
  for (const char* name : {"paper-nylon-1kg", "cogiro8-dyneema-E"}) {
    const CaseDefinition c = loadCase(test::dataPath(std::string("cases/") + name + ".json"));
    const ExtremaProblem problem = buildProblem(c);
    std::vector<double> E;
    for (const auto& cable : c.robot.cables) E.push_back(cable.youngModulus);
    const InverseKinematicsSystem ik(c.robot, c.pose, c.closure, E, problem.nominal.scaling);
    const int n = c.robot.cableCount();
    Eigen::VectorXd v(3 * n);
    for (int i = 0; i < n; ++i) {
      v[2 * i] = problem.nominal.configuration.forces(i, 0) / problem.nominal.scaling.force * 1.1;
      v[2 * i + 1] = problem.nominal.configuration.forces(i, 1) / problem.nominal.scaling.force;
      v[2 * n + i] = problem.nominal.parameters.L0[i] / problem.nominal.scaling.length * 0.99;
    }
    Eigen::VectorXd H;
    Eigen::MatrixXd J;
    ik.linearize(v, H, J);
    expectClose(
        J,
        finiteDifferences([&](const Eigen::VectorXd& x, Eigen::VectorXd& r) { ik.residual(x, r); },
                          v, 1e-6),
        1e-7);
  }
}

TEST(Kantorovich, IsSharpForAQuadratic) {
  // H(u) = u^2 - 2 from u0 = 1.5: H' = 3, omega = |H'^-1 H''| = 2/3, eta = 0.25/3. The
  // Kantorovich radius equals the distance to sqrt(2) exactly for a quadratic.
  Eigen::MatrixXd inverse(1, 1);
  inverse << 1.0 / 3.0;
  Eigen::VectorXd H(1);
  H << 0.25;
  const KantorovichTest t = kantorovichTest(inverse, H, 2.0 / 3.0);  // T = 1: Mw = H'^-1
  EXPECT_TRUE(t.passed());
  EXPECT_NEAR(t.h, 0.25 / 3.0 * 2.0 / 3.0, 1e-15);
  EXPECT_NEAR(t.existenceRadius(), 1.5 - std::sqrt(2.0), 1e-14);
  EXPECT_NEAR(t.uniquenessRadius(), 1.5 + std::sqrt(2.0), 1e-14);  // the other root, -sqrt(2)
}

TEST(Kantorovich, RefusesAStartTooFarAway) {
  // From u0 = 0.2: H = -1.96, H' = 0.4: h = |H'^-1 H''| |H'^-1 H| = 5 * 12.25 > 1/2.
  Eigen::MatrixXd inverse(1, 1);
  inverse << 1.0 / 0.4;
  Eigen::VectorXd H(1);
  H << 0.04 - 2.0;
  EXPECT_FALSE(kantorovichTest(inverse, H, 2.0 / 0.4).passed());
}

}  // namespace
}  // namespace cdpr
