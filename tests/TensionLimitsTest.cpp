// Tension limits against certified enclosures: every verdict, its margin, and which limit a target
// is held against.
#include <gtest/gtest.h>

#include <limits>

#include "problem/TensionLimits.hpp"

namespace cdpr {
namespace {

TEST(TensionLimits, VerdictsOfAMaxAgainstTheUpperLimit) {
  // The global max lies in [lower, upper]; the limit is 25 N.
  EXPECT_EQ(limitVerdict(25, true, true, 25.5, 25.6), LimitVerdict::Broken);
  EXPECT_EQ(limitVerdict(25, true, true, 24.0, 25.0), LimitVerdict::Kept);
  EXPECT_EQ(limitVerdict(25, true, true, 24.9, 25.1), LimitVerdict::Maybe);
  EXPECT_EQ(limitVerdict(25, true, false, 20.0, 21.0), LimitVerdict::Unknown);
  EXPECT_DOUBLE_EQ(limitMargin(25, true, 25.5, 25.75), -0.75);
}

TEST(TensionLimits, VerdictsOfAMinAgainstTheLowerLimit) {
  EXPECT_EQ(limitVerdict(12, false, true, 11.0, 11.5), LimitVerdict::Broken);
  EXPECT_EQ(limitVerdict(12, false, true, 12.0, 13.0), LimitVerdict::Kept);
  EXPECT_EQ(limitVerdict(12, false, true, 11.9, 12.1), LimitVerdict::Maybe);
  EXPECT_DOUBLE_EQ(limitMargin(12, false, 13.5, 14.0), 1.5);
  // The order of concern, which a map's row takes the worst of.
  EXPECT_LT(LimitVerdict::Kept, LimitVerdict::Maybe);
  EXPECT_LT(LimitVerdict::Unknown, LimitVerdict::Broken);
}

TEST(TensionLimits, ATargetIsHeldAgainstItsCablesLimitOnItsSide) {
  Robot robot;
  robot.winches.resize(2);
  robot.cables.resize(2);
  robot.cables[1].tensionMin = 100;
  robot.cables[1].tensionMax = 5000;
  const Quantity tensionOf2{QuantityKind::TensionA, 1, "tension_A_2"};
  EXPECT_EQ(tensionLimitOf(robot, {tensionOf2, false}).value(), 100);
  EXPECT_EQ(tensionLimitOf(robot, {tensionOf2, true}).value(), 5000);
  // Cable 1's file gave none, nor is a pose error held against a limit.
  EXPECT_FALSE(tensionLimitOf(robot, {{QuantityKind::TensionB, 0, "tension_B_1"}, true}));
  EXPECT_FALSE(tensionLimitOf(robot, {{QuantityKind::PoseError, 0, "x"}, true}));
}

}  // namespace
}  // namespace cdpr
