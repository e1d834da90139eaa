// A load on the platform as uncertain parameters (its mass, an external wrench): the vertex
// enumeration against physical facts, the gradients the optimisers use against finite
// differences, and certified bounds against vertices and random points of the box.
#include <gtest/gtest.h>

#include <random>

#include "BoxChecks.hpp"
#include "TestData.hpp"
#include "kinematics/Continuation.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

constexpr double kGravity = 9.81;

// The paper's robot (nitrile, 1 kg, symmetric nominal pose) with a box of load coordinates.
ExtremaProblem withLoadBox(std::vector<BoxCoordinate> coordinates) {
  ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  p.box = ParameterBox(std::move(coordinates), p.robot.cableCount(), p.robot.dof());
  return p;
}

Eigen::VectorXd poseAt(const ExtremaProblem& p, const CableParameters& at) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, at);
  return system.fromScaled(u).pose;
}

TEST(PlatformLoad, AMassChangeOnTheSymmetricRobotMovesThePlatformInZOnly) {
  const ExtremaProblem p = withLoadBox({{ParameterKind::PlatformMass, 0, 0.9, 1.1, 1.0}});
  const ExtremaResult r = enumerateVertices(p, {});
  ASSERT_TRUE(r.ok) << r.message;
  for (int k : {0, 2}) {
    EXPECT_LT(std::abs(r.extrema[k].min.value), 1e-12);
    EXPECT_LT(std::abs(r.extrema[k].max.value), 1e-12);
  }
  // Heavier goes down: the lowest z at the upper mass. By about its weight times the platform's
  // vertical compliance, measured apart: the drop under a small downward force (1e-3 N).
  EXPECT_EQ(r.extrema[1].min.vertex, std::vector<int>{1});
  EXPECT_EQ(r.extrema[1].max.vertex, std::vector<int>{-1});
  const ExtremaProblem pushed = withLoadBox({{ParameterKind::ExternalWrench, 1, -1.0, 1.0, 0.0}});
  const double small = 1e-3;
  const Eigen::VectorXd at = Eigen::VectorXd::Constant(1, -small);
  const double compliance = (p.nominal.configuration.pose[1] -
                             poseAt(pushed, pushed.box.at(p.nominal.parameters, at))[1]) /
                            small;
  EXPECT_GT(compliance, 0);
  EXPECT_NEAR(r.extrema[1].min.value, -0.1 * kGravity * compliance,
              0.01 * 0.1 * kGravity * compliance);
  EXPECT_NEAR(r.extrema[1].max.value, 0.1 * kGravity * compliance,
              0.01 * 0.1 * kGravity * compliance);
}

TEST(PlatformLoad, AnExtraMassIsADownwardForceOfItsWeight) {
  // Two different parameters, one equilibrium: 0.1 kg more, or an external Fz = -0.1 g.
  const ExtremaProblem p = withLoadBox({{ParameterKind::PlatformMass, 0, 0.9, 1.1, 1.0},
                                        {ParameterKind::ExternalWrench, 1, -2.0, 2.0, 0.0}});
  const Eigen::VectorXd heavier =
      poseAt(p, p.box.at(p.nominal.parameters, Eigen::Vector2d(1.1, 0)));
  const Eigen::VectorXd pushed =
      poseAt(p, p.box.at(p.nominal.parameters, Eigen::Vector2d(1.0, -0.1 * kGravity)));
  EXPECT_LT((heavier - pushed).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_GT((heavier - p.nominal.configuration.pose).norm(), 1e-3);
}

TEST(PlatformLoad, GradientsInTheLoadMatchFiniteDifferences) {
  const ExtremaProblem p = withLoadBox({{ParameterKind::PlatformMass, 0, 0.9, 1.1, 1.0},
                                        {ParameterKind::ExternalWrench, 0, -1.0, 1.0, 0.0},
                                        {ParameterKind::ExternalWrench, 2, -0.2, 0.2, 0.0}});
  test::expectGradientsMatchDifferences(p, Eigen::Vector3d(1.05, 0.4, -0.1), 1e-6);
}

TEST(PlatformLoad, CertifiedBoundsHoldTheVerticesAndRandomPointsOfALoadBox) {
  // Mass +-10 %, sideways and vertical forces of +-0.5 N, a moment of +-0.05 N m, and every E in
  // [0.8 E, E]: 8 coordinates.
  ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  std::vector<BoxCoordinate> box = p.box.coordinates();
  box.push_back({ParameterKind::PlatformMass, 0, 0.9, 1.1, 1.0});
  box.push_back({ParameterKind::ExternalWrench, 0, -0.5, 0.5, 0.0});
  box.push_back({ParameterKind::ExternalWrench, 1, -0.5, 0.5, 0.0});
  box.push_back({ParameterKind::ExternalWrench, 2, -0.05, 0.05, 0.0});
  p.box = ParameterBox(box, p.robot.cableCount(), p.robot.dof());
  CertifyOptions options;
  options.alpha = 1e-6;
  const Certification c = test::certify(p, options);
  const ExtremaResult vertices = enumerateVertices(p, {});
  ASSERT_TRUE(vertices.ok) << vertices.message;
  std::mt19937 rng(7);
  std::vector<Eigen::VectorXd> samples;
  for (int s = 0; s < 30; ++s)
    samples.push_back(poseAt(p, p.box.at(p.nominal.parameters, test::randomPointOf(p.box, rng))) -
                      p.nominal.configuration.pose);
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, options.alpha);
    const CoordinateExtrema& v = vertices.extrema[e.quantity.index];
    const double vertex = e.maximize ? v.max.value : v.min.value;
    // The global extremum is at least as far out as the best vertex.
    if (e.maximize)
      EXPECT_GE(e.search.upper, vertex) << e.quantity.name;
    else
      EXPECT_LE(e.search.lower, vertex) << e.quantity.name;
    for (const Eigen::VectorXd& error : samples) {
      if (e.maximize)
        EXPECT_LE(error[e.quantity.index], e.search.upper) << e.quantity.name;
      else
        EXPECT_GE(error[e.quantity.index], e.search.lower) << e.quantity.name;
    }
  }
}

}  // namespace
}  // namespace cdpr
