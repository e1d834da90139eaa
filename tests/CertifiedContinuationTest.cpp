// Continuation with proven steps: the branch it encloses is the one the estimated continuation
// follows, and its enclosure holds that solution.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "certify/CertifiedContinuation.hpp"
#include "kinematics/Continuation.hpp"

namespace cdpr {
namespace {

void expectEnclosedMove(const char* name, const std::vector<double>& factors) {
  const ExtremaProblem p = test::problemOf(name);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  CableParameters target = p.nominal.parameters;
  for (std::size_t i = 0; i < factors.size(); ++i) target.E[i] *= factors[i];
  const CertifiedPath path = certifiedContinuation(system, u0, p.nominal.parameters, target);
  const Eigen::VectorXd estimated = continueBranch(system, u0, p.nominal.parameters, target);
  EXPECT_GT(path.steps, 0);
  for (int j = 0; j < u0.size(); ++j) {
    EXPECT_TRUE(path.end[j].contains(estimated[j])) << name << " unknown " << j;
    EXPECT_TRUE(path.end[j].contains(path.endPoint[j])) << name << " unknown " << j;
  }
  // The pose is known to well below the extremal errors it will be compared with.
  for (int j = 0; j < system.dof(); ++j) EXPECT_LT(path.end[j].width(), 1e-9) << name << " " << j;
}

TEST(CertifiedContinuation, EnclosesAGrayCodeMoveOfTheNitrileCase) {
  expectEnclosedMove("paper-nitrile-1kg", {0.8, 1.0, 1.0, 1.0});
}

TEST(CertifiedContinuation, EnclosesTheAllSoftCornerOfTheAramidCase) {
  expectEnclosedMove("paper-aramid-1kg", {0.8, 0.8, 0.8, 0.8});
}

}  // namespace
}  // namespace cdpr
