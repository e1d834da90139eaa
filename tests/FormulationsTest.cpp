// The two descriptions of one extremum that the optimisation backends use, against independent
// computations: the reduced space (BranchEvaluator: q(p) on the branch, gradient by the implicit
// function theorem) against model.md's values and central differences of itself; the full space
// (FullSpaceProblem) against central differences of its own objective and constraints.
#include <gtest/gtest.h>

#include <random>

#include "TestData.hpp"
#include "solvers/formulations/BranchEvaluator.hpp"
#include "solvers/formulations/FullSpaceProblem.hpp"

namespace cdpr {
namespace {

TEST(BranchEvaluator, ValuesOnTheBranchAndTheirGradient) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  Evaluations counts;
  BranchEvaluator x(p, poseQuantities(p.robot)[0], counts);
  EXPECT_NEAR(x.value(p.box.nominalPoint()), 0.0, 1e-13);
  // model.md section 5: min dx = -0.0303122 at the vertex (1, -1, -1, 1).
  const Eigen::VectorXd corner = p.box.vertex({1, -1, -1, 1});
  EXPECT_NEAR(x.value(corner), -0.0303122, 1e-7);
  EXPECT_EQ(counts.branch, 2);

  const Eigen::Vector4d inside(4.3e6, 4.6e6, 4.9e6, 4.1e6);
  Eigen::VectorXd g;
  x.value(inside, &g);
  EXPECT_EQ(counts.gradient, 1);
  for (int j = 0; j < 4; ++j) {
    const double h = 1e3;  // Pa, in a box 1e6 wide
    Eigen::VectorXd up = inside, down = inside;
    up[j] += h;
    down[j] -= h;
    const double fd = (x.value(up) - x.value(down)) / (2 * h);
    EXPECT_NEAR(g[j], fd, 1e-6 * std::abs(fd) + 1e-15) << "E of cable " << j + 1;
  }
}

// Central differences of f: R^n -> R^m at x, column-major m x n.
template <typename F>
Eigen::MatrixXd centralDifferences(F f, const std::vector<double>& x, int m, double h) {
  Eigen::MatrixXd D(m, x.size());
  for (std::size_t j = 0; j < x.size(); ++j) {
    std::vector<double> up = x, down = x;
    up[j] += h;
    down[j] -= h;
    D.col(static_cast<int>(j)) = (f(up) - f(down)) / (2 * h);
  }
  return D;
}

class FullSpace : public ::testing::TestWithParam<const char*> {};

// The tension at A depends on L0 directly, so every block is exercised; a pose error over a region
// is measured from the reference's own unknowns; over an IK family every length moves with the
// closure value.
void expectDerivativesAgreeWithCentralDifferences(const ExtremaProblem& p,
                                                  const Quantity& quantity) {
  SCOPED_TRACE(quantity.name);
  ExtremumQuery q;
  q.problem = &p;
  q.quantity = quantity;
  q.maximize = true;
  q.start = p.box.nominalPoint();
  ExtremumSolution counts;
  FullSpaceProblem f(q, counts);
  const int n = f.variables(), m = f.constraints();
  ASSERT_EQ(n, m + p.box.size());

  std::vector<double> lower, upper;
  f.bounds(lower, upper);
  std::vector<double> x = f.start();
  for (int j = m; j < n; ++j) {
    EXPECT_EQ(lower[j], 0.0);
    EXPECT_EQ(upper[j], 1.0);
  }
  // The start is the branch at the query's point: feasible.
  std::vector<double> g(m);
  f.constraintValues(x.data(), g.data());
  EXPECT_LT(Eigen::Map<Eigen::VectorXd>(g.data(), m).lpNorm<Eigen::Infinity>(), 1e-10);
  // A maximum is minimised as -q: the objective is minus the tension there, and the error is zero
  // at the box's nominal point.
  const double value = -f.objective(x.data(), nullptr);
  if (quantity.kind == QuantityKind::PoseError)
    EXPECT_NEAR(value, 0.0, 1e-12);
  else
    EXPECT_GT(value, 0.0);
  // Move off the constraint manifold a little, where every derivative is generic.
  std::mt19937 rng(3);
  for (int j = 0; j < n; ++j)
    x[j] += std::uniform_real_distribution<double>(-1e-3, 1e-3)(rng) * (j < m ? 1.0 : 0.1);

  const double h = 1e-6;
  std::vector<double> grad(n);
  f.objective(x.data(), grad.data());
  const Eigen::MatrixXd dobj = centralDifferences(
      [&](const std::vector<double>& y) {
        return Eigen::VectorXd::Constant(1, f.objective(y.data(), nullptr));
      },
      x, 1, h);
  for (int j = 0; j < n; ++j) EXPECT_NEAR(grad[j], dobj(0, j), 1e-6 * (1 + std::abs(grad[j])));

  std::vector<double> jac(static_cast<std::size_t>(m) * n);
  f.constraintJacobian(x.data(), jac.data());
  const Eigen::MatrixXd dcon = centralDifferences(
      [&](const std::vector<double>& y) {
        Eigen::VectorXd c(m);
        f.constraintValues(y.data(), c.data());
        return c;
      },
      x, m, h);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j)
      EXPECT_NEAR(jac[i * n + j], dcon(i, j), 1e-6 * (1 + std::abs(dcon(i, j))))
          << "row " << i << " column " << j;

  // Every call was counted by the formulation itself.
  EXPECT_GT(counts.evaluations.objective, 0);
  EXPECT_GT(counts.evaluations.jacobian, 0);
  EXPECT_EQ(counts.evaluations.branch, p.box.hasLengthRegion() ? 2 : 1);
  // Over an IK family the Hessian is not assembled (Ipopt then approximates it).
  EXPECT_EQ(f.exactHessian(), p.box.family() == nullptr);
  if (!f.exactHessian()) return;

  // The Lagrangian's Hessian against differences of its gradient sigma grad f + J^T lambda.
  Eigen::VectorXd lambda(m);
  for (int i = 0; i < m; ++i) lambda[i] = std::uniform_real_distribution<double>(-1, 1)(rng);
  const double sigma = 0.7;
  const Eigen::MatrixXd H = f.lagrangianHessian(x.data(), sigma, lambda.data());
  const Eigen::MatrixXd dH = centralDifferences(
      [&](const std::vector<double>& y) {
        std::vector<double> gy(n), jy(static_cast<std::size_t>(m) * n);
        f.objective(y.data(), gy.data(), false);
        f.constraintJacobian(y.data(), jy.data());
        const Eigen::Map<const Eigen::Matrix<double, -1, -1, Eigen::RowMajor>> J(jy.data(), m, n);
        return Eigen::VectorXd(sigma * Eigen::Map<Eigen::VectorXd>(gy.data(), n) +
                               J.transpose() * lambda);
      },
      x, n, 1e-5);
  EXPECT_LT((H - dH).cwiseAbs().maxCoeff(), 1e-5 * (1 + H.cwiseAbs().maxCoeff()));
  EXPECT_LT((H - H.transpose()).cwiseAbs().maxCoeff(), 1e-12 * (1 + H.cwiseAbs().maxCoeff()));
  EXPECT_EQ(counts.evaluations.hessian, 1);
}

TEST_P(FullSpace, DerivativesAgreeWithCentralDifferences) {
  const ExtremaProblem p = test::problemOf(GetParam());
  expectDerivativesAgreeWithCentralDifferences(p, tensionQuantities(p.robot)[2]);  // tension_A_2
  expectDerivativesAgreeWithCentralDifferences(p, poseQuantities(p.robot)[2]);     // theta
}

INSTANTIATE_TEST_SUITE_P(Cases, FullSpace,
                         ::testing::Values("paper-nitrile-1kg", "paper-nitrile-L0-0.01-1kg",
                                           "paper-nitrile-geometry", "paper-nitrile-region-L0",
                                           "paper-nitrile-ik-family"));

}  // namespace
}  // namespace cdpr
