// The robot's geometry as uncertain parameters (winch points, attachments, the centre of mass, the
// cables' linear densities): the branch against exact facts of rigid motions, the gradients the
// optimisers use against finite differences, and certified bounds against vertices and random
// points of the box.
#include <gtest/gtest.h>

#include <random>

#include "BoxChecks.hpp"
#include "TestData.hpp"
#include "kinematics/Continuation.hpp"
#include "kinematics/DirectKinematics.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

// Every coordinate of every point of the kind (winches, attachments: one per cable; the centre of
// mass: one) within +-d of the robot's own [m].
std::vector<BoxCoordinate> pointsWithin(const Robot& robot, ParameterKind kind, double d) {
  const std::vector<int> axes =
      robot.kind == RobotKind::Planar ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
  const int points = kind == ParameterKind::CenterOfMass ? 1 : robot.cableCount();
  std::vector<BoxCoordinate> box;
  for (int i = 0; i < points; ++i)
    for (int k : axes) {
      const double v = kind == ParameterKind::Winches       ? robot.winches[i][k]
                       : kind == ParameterKind::Attachments ? robot.attachments[i][k]
                                                            : robot.centerOfMass[k];
      box.push_back({kind, i, v - d, v + d, v, k});
    }
  return box;
}

// Every cable's linear density within the relative range [lo, hi] of its own [kg/m].
std::vector<BoxCoordinate> densitiesWithin(const Robot& robot, double lo, double hi) {
  std::vector<BoxCoordinate> box;
  for (int i = 0; i < robot.cableCount(); ++i) {
    const double mu = robot.cables[i].linearDensity;
    box.push_back({ParameterKind::LinearDensity, i, (1 + lo) * mu, (1 + hi) * mu, mu});
  }
  return box;
}

ExtremaProblem withBox(const std::string& caseName, std::vector<BoxCoordinate> coordinates) {
  ExtremaProblem p = test::problemOf(caseName);
  p.box = ParameterBox(std::move(coordinates), p.robot.cableCount(), p.robot.dof());
  return p;
}

// The branch's pose at a point of the box.
Eigen::VectorXd poseAt(const ExtremaProblem& p, const Eigen::VectorXd& point) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters,
                     p.box.at(p.nominal.parameters, point));
  return system.fromScaled(u).pose;
}

// The box's point with every coordinate of the listed kinds moved from its nominal by the
// component's entry of shift [m].
Eigen::VectorXd shiftedBy(const ParameterBox& box, const Eigen::Vector3d& shift) {
  Eigen::VectorXd x = box.nominalPoint();
  for (int j = 0; j < box.size(); ++j) x[j] += shift[box[j].component];
  return x;
}

TEST(GeometryParameters, MovingEveryWinchByOneVectorMovesThePlatformByIt) {
  for (const char* name : {"paper-nitrile-1kg", "cogiro8-dyneema-L0-1mm"}) {
    const ExtremaProblem probe = test::problemOf(name);
    const ExtremaProblem p = withBox(name, pointsWithin(probe.robot, ParameterKind::Winches, 0.01));
    const bool planar = p.robot.kind == RobotKind::Planar;
    const Eigen::Vector3d shift(0.004, planar ? 0.0 : -0.003, 0.006);
    const Eigen::VectorXd pose = poseAt(p, shiftedBy(p.box, shift));
    Eigen::VectorXd expected = p.nominal.configuration.pose;
    expected[0] += shift[0];
    if (planar) {
      expected[1] += shift[2];
    } else {
      expected[1] += shift[1];
      expected[2] += shift[2];
    }
    EXPECT_LT((pose - expected).lpNorm<Eigen::Infinity>(), 1e-11) << name;
  }
}

TEST(GeometryParameters, MovingTheAttachmentsAndTheCentreOfMassTogetherRelabelsThePlatform) {
  // The same platform with its frame's origin moved by -shift: the pose's position moves by
  // -R shift, the orientation and the forces stay (R = I at the nominal pose).
  const ExtremaProblem probe = test::problemOf("paper-nitrile-1kg");
  std::vector<BoxCoordinate> box = pointsWithin(probe.robot, ParameterKind::Attachments, 0.01);
  for (const BoxCoordinate& q : pointsWithin(probe.robot, ParameterKind::CenterOfMass, 0.01))
    box.push_back(q);
  const ExtremaProblem p = withBox("paper-nitrile-1kg", box);
  const Eigen::Vector3d shift(0.005, 0.0, -0.007);
  const Eigen::VectorXd pose = poseAt(p, shiftedBy(p.box, shift));
  const Eigen::VectorXd& n = p.nominal.configuration.pose;
  EXPECT_NEAR(pose[0], n[0] - shift[0], 1e-11);
  EXPECT_NEAR(pose[1], n[1] - shift[2], 1e-11);
  EXPECT_NEAR(pose[2], n[2], 1e-11);
}

TEST(GeometryParameters, TheCentreOfMassAloneMovesTheSymmetricPlatformOnlyWhereItsWeightTurnsIt) {
  // Sideways, the weight's moment about the attachments turns the platform (theta) and shifts
  // it; vertically nothing changes at first order: the vertex answer's z range is second order.
  const ExtremaProblem probe = test::problemOf("paper-nitrile-1kg");
  const ExtremaProblem p =
      withBox("paper-nitrile-1kg", pointsWithin(probe.robot, ParameterKind::CenterOfMass, 0.001));
  const ExtremaResult r = enumerateVertices(p, {});
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_GT(r.extrema[2].max.value, 1e-5);
  EXPECT_NEAR(r.extrema[2].min.value, -r.extrema[2].max.value, 1e-12);
  EXPECT_LT(r.extrema[1].max.value - r.extrema[1].min.value, 1e-3 * r.extrema[2].max.value);
}

// The robot with its geometry moved to a point of the box, built as a plain robot (no geometry
// parameters): the independent route to the pose at that point.
Robot movedRobot(const ExtremaProblem& p, const Eigen::VectorXd& point) {
  Robot r = p.robot;
  for (int j = 0; j < p.box.size(); ++j) {
    const BoxCoordinate& q = p.box[j];
    const double offset = point[j] - q.nominal;
    switch (q.kind) {
      case ParameterKind::Winches:
        r.winches[q.cable][q.component] += offset;
        break;
      case ParameterKind::Attachments:
        r.attachments[q.cable][q.component] += offset;
        break;
      case ParameterKind::CenterOfMass:
        r.centerOfMass[q.component] += offset;
        break;
      case ParameterKind::LinearDensity:
        r.cables[q.cable].linearDensity += offset;
        break;
      default:
        ADD_FAILURE() << "not a geometry coordinate";
    }
  }
  return r;
}

TEST(GeometryParameters, VertexExtremaMatchRobotsBuiltWithEachVertexGeometry) {
  // Every vertex by damped Newton on a robot file's worth of moved points, from the nominal
  // configuration (the moves are small: the nominal lies in the branch's basin).
  const ExtremaProblem probe = test::problemOf("paper-nitrile-1kg");
  const std::vector<std::vector<BoxCoordinate>> boxes{
      pointsWithin(probe.robot, ParameterKind::Winches, 0.001),
      pointsWithin(probe.robot, ParameterKind::Attachments, 0.001),
      pointsWithin(probe.robot, ParameterKind::CenterOfMass, 0.002),
      densitiesWithin(probe.robot, -0.05, 0.05)};
  for (const auto& box : boxes) {
    const ExtremaProblem p = withBox("paper-nitrile-1kg", box);
    const ExtremaResult r = enumerateVertices(p, {});
    ASSERT_TRUE(r.ok) << r.message;
    const int dof = p.robot.dof();
    Eigen::VectorXd lowest = Eigen::VectorXd::Constant(dof, 1e9), highest = -lowest;
    for (long v = 0; v < (1L << p.box.size()); ++v) {
      std::vector<int> signs;
      for (int j = 0; j < p.box.size(); ++j) signs.push_back((v >> j) & 1 ? 1 : -1);
      const Robot moved = movedRobot(p, p.box.vertex(signs));
      const SquareSystem system(moved, p.nominal.scaling);
      Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
      const NewtonReport report = solveDirectKinematics(system, p.nominal.parameters, u);
      ASSERT_TRUE(report.converged) << parameterKey(box[0].kind) << " vertex " << v;
      const Eigen::VectorXd error = system.fromScaled(u).pose - p.nominal.configuration.pose;
      lowest = lowest.cwiseMin(error);
      highest = highest.cwiseMax(error);
    }
    for (int k = 0; k < dof; ++k) {
      EXPECT_NEAR(r.extrema[k].min.value, lowest[k], 1e-12) << parameterKey(box[0].kind) << k;
      EXPECT_NEAR(r.extrema[k].max.value, highest[k], 1e-12) << parameterKey(box[0].kind) << k;
    }
  }
}

TEST(GeometryParameters, GradientsInTheGeometryMatchFiniteDifferences) {
  const ExtremaProblem probe = test::problemOf("paper-nitrile-1kg");
  std::vector<BoxCoordinate> box;
  // Two coordinates of each kind: winch 1 (x, z), attachment 3 (x, z), the centre of mass (x,
  // z), the densities of cables 2 and 4.
  const auto winches = pointsWithin(probe.robot, ParameterKind::Winches, 0.002);
  const auto attachments = pointsWithin(probe.robot, ParameterKind::Attachments, 0.002);
  const auto centre = pointsWithin(probe.robot, ParameterKind::CenterOfMass, 0.002);
  const auto densities = densitiesWithin(probe.robot, -0.05, 0.05);
  box = {winches[0], winches[1], attachments[4], attachments[5],
         centre[0],  centre[1],  densities[1],   densities[3]};
  const ExtremaProblem p = withBox("paper-nitrile-1kg", box);
  Eigen::VectorXd at = p.box.nominalPoint();
  std::mt19937 rng(11);
  for (int j = 0; j < at.size(); ++j)
    at[j] += std::uniform_real_distribution<double>(-0.4, 0.4)(rng) * p.box[j].width();
  test::expectGradientsMatchDifferences(p, at, 1e-4);
}

// Certified bounds at most alpha wide that hold the best vertex and random points of the box.
void expectCertifiedBoundsHold(const ExtremaProblem& p, bool tensions) {
  CertifyOptions options;
  options.alpha = 1e-6;
  options.tensionAlpha = 1e-6;
  const Certification c = test::certify(p, options, true, tensions);
  const ExtremaResult vertices = enumerateVertices(p, {});
  ASSERT_TRUE(vertices.ok) << vertices.message;
  const SquareSystem system(p.robot, p.nominal.scaling);
  std::mt19937 rng(5);
  std::vector<Eigen::VectorXd> points;
  for (int s = 0; s < 20; ++s) points.push_back(test::randomPointOf(p.box, rng));
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, options.alpha) << e.quantity.name;
    if (e.quantity.kind == QuantityKind::PoseError) {
      const CoordinateExtrema& v = vertices.extrema[e.quantity.index];
      if (e.maximize)
        EXPECT_GE(e.search.upper, v.max.value) << e.quantity.name;
      else
        EXPECT_LE(e.search.lower, v.min.value) << e.quantity.name;
    }
    for (const Eigen::VectorXd& x : points) {
      const CableParameters q = p.box.at(p.nominal.parameters, x);
      const Eigen::VectorXd u =
          continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
      const double v = quantityAt(system, e.quantity, u, q, p.nominal.configuration.pose);
      if (e.maximize)
        EXPECT_LE(v, e.search.upper) << e.quantity.name;
      else
        EXPECT_GE(v, e.search.lower) << e.quantity.name;
    }
  }
}

TEST(GeometryParameters, CertifiedBoundsHoldForEachKindAlone) {
  const ExtremaProblem probe = test::problemOf("paper-nitrile-1kg");
  expectCertifiedBoundsHold(
      withBox("paper-nitrile-1kg", pointsWithin(probe.robot, ParameterKind::Winches, 0.001)),
      false);
  expectCertifiedBoundsHold(
      withBox("paper-nitrile-1kg", pointsWithin(probe.robot, ParameterKind::Attachments, 0.001)),
      false);
  expectCertifiedBoundsHold(
      withBox("paper-nitrile-1kg", pointsWithin(probe.robot, ParameterKind::CenterOfMass, 0.005)),
      false);
  // The tension at A carries the cable's weight itself: the density's own column.
  expectCertifiedBoundsHold(withBox("paper-nitrile-1kg", densitiesWithin(probe.robot, -0.05, 0.05)),
                            true);
}

TEST(GeometryParameters, CertifiedBoundsHoldForWinchesWithLengths) {
  // What a winch's survey and its encoder leave: both within +-0.5 mm (12 coordinates).
  ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  std::vector<BoxCoordinate> box;
  for (const BoxCoordinate& q : pointsWithin(p.robot, ParameterKind::Winches, 0.0005))
    box.push_back(q);
  for (int i = 0; i < p.robot.cableCount(); ++i) {
    const double L0 = p.nominal.parameters.L0[i];
    box.push_back({ParameterKind::L0, i, L0 - 0.0005, L0 + 0.0005, L0});
  }
  p.box = ParameterBox(box, p.robot.cableCount(), p.robot.dof());
  expectCertifiedBoundsHold(p, false);
}

}  // namespace
}  // namespace cdpr
