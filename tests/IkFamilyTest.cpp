// The IK family of a redundant robot as a region of nominal states (the paper's section VI):
// every IK solution at the case's pose whose closure value lies in a range. Checked against
// computations that use no family code: the robot solved with the family member's rest lengths
// given (no IK) and the same uncertainty box; the IK's own cold start where it is safe; central
// differences of the members; model.md's Table I at Fz_1 = -20 N; certified bounds against
// vertices and random points computed from the lengths by hand.
#include <gtest/gtest.h>

#include <random>

#include "BoxChecks.hpp"
#include "TestData.hpp"
#include "certify/FamilyEnclosure.hpp"
#include "kinematics/Continuation.hpp"
#include "problem/InputError.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

// model.md section 5, E in [4e6, 5e6] with mass 1 kg at Fz_1 = -20 N: min and max of dx, dz,
// dtheta.
const double kTableI[3][2] = {
    {-0.0303122, 0.0303122}, {-0.0284936, 0.0181821}, {-0.0710396, 0.0710396}};

// The case with its closure value fixed at fz, solved by the IK from its cold start.
ExtremaProblem coldStartAt(double fz) {
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  c.closure[0].value = fz;
  return buildProblem(c);
}

// The case with the member's rest lengths given (no IK, no family) and the same uncertainty.
ExtremaProblem withLengths(const std::vector<double>& L0) {
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  c.L0 = L0;
  c.closure.clear();
  return buildProblem(c);
}

// The pose error at a point of a family problem's box, by hand: the member's lengths, the moduli
// of the point, the branch followed from the nominal solution, minus the nominal pose.
Eigen::VectorXd errorByHand(const ExtremaProblem& p, const Eigen::VectorXd& x) {
  CableParameters q = p.nominal.parameters;
  for (int j = 0; j < p.box.size(); ++j) {
    const BoxCoordinate& c = p.box[j];
    if (c.kind == ParameterKind::E) q.E[c.cable] = x[j];
    if (c.kind == ParameterKind::IkClosure) q.L0 = p.box.family()->at({x[j]}).parameters.L0;
  }
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
  return system.fromScaled(u).pose - p.nominal.configuration.pose;
}

TEST(IkFamily, ARangedClosureIsTheLastCoordinateStartedWhereTheCableIsMostTaut) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  ASSERT_EQ(p.box.size(), 5);
  const BoxCoordinate& c = p.box[4];
  EXPECT_EQ(c.kind, ParameterKind::IkClosure);
  EXPECT_TRUE(c.region);
  EXPECT_EQ(c.lower, -20.0);
  EXPECT_EQ(c.upper, -14.0);
  EXPECT_EQ(c.nominal, -20.0);  // the larger force: the IK's cold start is safe there
  EXPECT_EQ(p.nominal.configuration.forces(0, 1), -20.0);
  EXPECT_TRUE(p.box.hasRegion());
  EXPECT_FALSE(p.box.hasLengthRegion());
  EXPECT_EQ(p.box.kinds(), std::vector<ParameterKind>{ParameterKind::E});
}

TEST(IkFamily, MembersAreTheColdStartSolutionsWhereThoseAreSafeAndAvoidTheSpuriousOne) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  for (double fz : {-19.0, -17.5, -16.0}) {
    const NominalSolution member = p.box.family()->at({fz});
    const ExtremaProblem cold = coldStartAt(fz);
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(member.parameters.L0[i], cold.nominal.parameters.L0[i], 1e-10) << fz << " " << i;
      EXPECT_NEAR(member.configuration.forces(i, 0), cold.nominal.configuration.forces(i, 0), 1e-8);
    }
    EXPECT_NEAR(member.configuration.forces(0, 1), fz, 1e-9);
  }
  // At -14 N a cold start finds a cable hanging 15.8 m (model.md section 6); the family does not.
  const NominalSolution end = p.box.family()->at({-14.0});
  for (int i = 0; i < 4; ++i) EXPECT_LT(end.parameters.L0[i], 1.5) << i;
}

TEST(IkFamily, TheSlopeIsTheMembersCentralDifference) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  const ClosureFamily& family = *p.box.family();
  for (double fz : {-19.5, -15.0}) {
    const Eigen::MatrixXd slope = family.slope(family.at({fz}));
    const double h = 1e-4;
    const auto up = family.at({fz + h}).parameters.L0, down = family.at({fz - h}).parameters.L0;
    for (int i = 0; i < 4; ++i) {
      const double fd = (up[i] - down[i]) / (2 * h);
      EXPECT_NEAR(slope(i, 0), fd, 1e-7 * (1 + std::abs(fd))) << fz << " " << i;
    }
    // Every cable lengthens as the pretension falls.
    for (int i = 0; i < 4; ++i) EXPECT_GT(slope(i, 0), 0.0) << i;
  }
}

TEST(IkFamily, TheEnclosureHoldsEveryMemberAndItsSlope) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  const ClosureFamily& family = *p.box.family();
  const auto e = encloseFamily(family, {Interval(-17.0, -16.0)});
  ASSERT_TRUE(e.has_value());
  for (double fz = -17.0; fz <= -16.0; fz += 0.125) {
    const NominalSolution m = family.at({fz});
    const Eigen::MatrixXd slope = family.slope(m);
    for (int i = 0; i < 4; ++i) {
      EXPECT_TRUE(e->lengths[i].contains(m.parameters.L0[i])) << fz << " " << i;
      EXPECT_TRUE(e->slope[i].contains(slope(i, 0))) << fz << " " << i;
    }
  }
  // Tight: at most a few times the members' own spread.
  const double spread = family.at({-16.0}).parameters.L0[2] - family.at({-17.0}).parameters.L0[2];
  EXPECT_LT(e->lengths[2].width(), 1.5 * spread);
}

TEST(IkFamily, TheSlopesEnclosureNarrowsWithTheBox) {
  // The slope over a box is centred on the member at its middle: its width falls with the box
  // (a first-order form in the closure value), and it holds the members' slopes at both ends.
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  const ClosureFamily& family = *p.box.family();
  std::vector<double> widths;
  for (double h : {1.0, 0.1, 0.01}) {
    const auto e = encloseFamily(family, {Interval(-17.0, -17.0 + h)});
    ASSERT_TRUE(e.has_value());
    for (double fz : {-17.0, -17.0 + h / 2, -17.0 + h}) {
      const Eigen::MatrixXd slope = family.slope(family.at({fz}));
      for (int i = 0; i < 4; ++i) EXPECT_TRUE(e->slope[i].contains(slope(i, 0))) << h << " " << i;
    }
    double w = 0;
    for (int i = 0; i < 4; ++i) w = std::max(w, e->slope[i].width() / e->slope[i].magnitude());
    widths.push_back(w);
  }
  // Measured: 4.1 %, 5.1 % and 0.065 % (over V alone: 39 %, 49 % and 6.1 %).
  EXPECT_LT(widths[2], 0.05 * widths[0]);
  EXPECT_LT(widths[2], 5e-3);
}

TEST(IkFamily, VertexExtremaAreThoseOfTheRobotBuiltAtEachEndOfTheFamily) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  const ExtremaResult family = enumerateVertices(p, {});
  ASSERT_TRUE(family.ok) << family.message;
  EXPECT_EQ(family.evaluations, 32);
  // The same box at each end, with the member's lengths given: no family, no closure.
  std::vector<ExtremaResult> ends;
  for (double fz : {-20.0, -14.0}) {
    const ExtremaResult r =
        enumerateVertices(withLengths(p.box.family()->at({fz}).parameters.L0), {});
    ASSERT_TRUE(r.ok) << r.message;
    ends.push_back(r);
  }
  for (int k = 0; k < 3; ++k) {
    const double lo = std::min(ends[0].extrema[k].min.value, ends[1].extrema[k].min.value);
    const double hi = std::max(ends[0].extrema[k].max.value, ends[1].extrema[k].max.value);
    EXPECT_NEAR(family.extrema[k].min.value, lo, 1e-11) << k;
    EXPECT_NEAR(family.extrema[k].max.value, hi, 1e-11) << k;
    // More pretension, larger errors: the worst is Table I's, at -20 N.
    EXPECT_NEAR(family.extrema[k].min.value, kTableI[k][0], 5e-8) << k;
    EXPECT_NEAR(family.extrema[k].max.value, kTableI[k][1], 5e-8) << k;
    EXPECT_EQ(family.extrema[k].max.point[4], -20.0);
    EXPECT_LT(std::abs(ends[1].extrema[k].max.value), 0.9 * std::abs(kTableI[k][1])) << k;
  }
}

TEST(IkFamily, GradientsAlongTheFamilyMatchFiniteDifferences) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family");
  std::mt19937 rng(29);
  test::expectGradientsMatchDifferences(p, test::randomPointOf(p.box, rng), 1e-4);
}

TEST(IkFamily, CertifiedBoundsHoldTheVerticesAndRandomPoints) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-ik-family-1N");
  CertifyOptions options;
  options.alpha = 1e-6;
  const Certification c = test::certify(p, options);
  const ExtremaResult vertices = enumerateVertices(p, {});
  ASSERT_TRUE(vertices.ok) << vertices.message;
  std::mt19937 rng(31);
  std::vector<Eigen::VectorXd> errors;
  for (int s = 0; s < 10; ++s) errors.push_back(errorByHand(p, test::randomPointOf(p.box, rng)));
  test::expectCertifiedHoldVerticesAndSamples(c, vertices, errors, options.alpha,
                                              "paper-nitrile-ik-family-1N");
}

TEST(IkFamily, AFamilyWithoutUncertaintyMovesNothing) {
  ExtremaProblem p = test::problemOf("paper-nitrile-ik-family-1N");
  std::vector<BoxCoordinate> region;
  for (const BoxCoordinate& c : p.box.coordinates())
    if (c.region) region.push_back(c);
  p.box = ParameterBox(region, p.robot.cableCount(), p.robot.dof(),
                       test::problemOf("paper-nitrile-ik-family-1N").box.sharedFamily());
  // Every member holds the platform at the nominal pose.
  const ExtremaResult v = enumerateVertices(p, {});
  ASSERT_TRUE(v.ok) << v.message;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(v.extrema[k].min.value, 0.0, 1e-12);
    EXPECT_NEAR(v.extrema[k].max.value, 0.0, 1e-12);
  }
  const Certification c = test::certify(p, {});
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.lower, 0.0);
    EXPECT_GE(e.search.upper, 0.0);
    EXPECT_LE(e.search.upper - e.search.lower, 1e-5);
  }
}

TEST(IkFamily, ARangeTheFamilyDoesNotSpanIsTheCasesError) {
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-ik-family.json"));
  // The lower cables go slack long before the upper ones push down by 2 N only.
  for (ParameterUncertainty& u : c.region) u.b = -2.0;
  try {
    buildProblem(c);
    FAIL() << "a family that ends inside its range was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("ik_closure"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not span"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace cdpr
