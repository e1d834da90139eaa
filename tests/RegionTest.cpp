// A region of nominal states (the paper's section VI): every rest-length vector r of an L0 box is a
// nominal state, and the error at (r, p) is X(r, p) - X(r, p_nominal). Checked against problems
// without a region: a robot whose nominal lengths are r (given lengths, no IK) and the same
// uncertainty box gives, at each r, the error the region gives there; model.md's Table I for the
// paper's section VII box; certified bounds against vertices and random points computed from the
// rest lengths by hand.
#include <gtest/gtest.h>

#include <random>

#include "BoxChecks.hpp"
#include "TestData.hpp"
#include "kinematics/Continuation.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

// model.md section 5, E in [4e6, 5e6] with mass 1 kg: min and max of dx, dz, dtheta.
const double kTableI[3][2] = {
    {-0.0303122, 0.0303122}, {-0.0284936, 0.0181821}, {-0.0710396, 0.0710396}};

// The pose on the branch at rest lengths L0 and moduli E (every other parameter the robot's own),
// by continuation from the case's nominal solution: no region code involved.
Eigen::VectorXd poseWith(const ExtremaProblem& p, const std::vector<double>& L0,
                         const std::vector<double>& E) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  CableParameters q = p.nominal.parameters;
  q.L0 = L0;
  q.E = E;
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
  return system.fromScaled(u).pose;
}

// A region problem's point split by hand: the nominal state's lengths r, the real lengths (r
// plus the uncertain lengths' offsets) and the moduli.
struct SplitPoint {
  std::vector<double> r, L0, E;
};

SplitPoint splitPoint(const ExtremaProblem& p, const Eigen::VectorXd& x) {
  SplitPoint s{p.nominal.parameters.L0, p.nominal.parameters.L0, p.nominal.parameters.E};
  for (int j = 0; j < p.box.size(); ++j) {
    const BoxCoordinate& c = p.box[j];
    if (c.kind == ParameterKind::E) s.E[c.cable] = x[j];
    if (c.kind != ParameterKind::L0) continue;
    const double offset = x[j] - c.nominal;
    if (c.region) s.r[c.cable] += offset;
    s.L0[c.cable] += offset;
  }
  return s;
}

// The error at a point of a region problem's box, from the rest lengths by hand.
Eigen::VectorXd errorByHand(const ExtremaProblem& p, const Eigen::VectorXd& x) {
  const SplitPoint s = splitPoint(p, x);
  return poseWith(p, s.L0, s.E) - poseWith(p, s.r, p.nominal.parameters.E);
}

TEST(Region, CaseFileMakesTheRegionsCoordinatesLast) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-region-L0");
  ASSERT_EQ(p.box.size(), 12);
  EXPECT_TRUE(p.box.hasRegion());
  for (int j = 0; j < 12; ++j) {
    EXPECT_EQ(p.box[j].region, j >= 8) << j;
    if (j >= 8) {
      EXPECT_EQ(p.box[j].kind, ParameterKind::L0);
      EXPECT_NEAR(p.box[j].upper - p.box[j].lower, 0.01, 1e-15);
    }
  }
  // The region is not an uncertain kind: params list E and L0 of the uncertainty only.
  EXPECT_EQ(p.box.kinds(), (std::vector<ParameterKind>{ParameterKind::E, ParameterKind::L0}));
  // A real length is its nominal state's plus its own error; the reference keeps the nominal E.
  Eigen::VectorXd x = p.box.nominalPoint();
  x[4] += 0.001;  // the encoder error of cable 1
  x[8] += 0.004;  // cable 1's nominal state
  x[0] *= 0.9;    // E of cable 1
  const CableParameters real = p.box.at(p.nominal.parameters, x);
  const CableParameters reference = p.box.at(p.nominal.parameters, p.box.referencePoint(x));
  EXPECT_NEAR(real.L0[0], p.nominal.parameters.L0[0] + 0.005, 1e-15);
  EXPECT_NEAR(reference.L0[0], p.nominal.parameters.L0[0] + 0.004, 1e-15);
  EXPECT_EQ(real.E[0], 0.9 * p.nominal.parameters.E[0]);
  EXPECT_EQ(reference.E[0], p.nominal.parameters.E[0]);
}

TEST(Region, VertexErrorsAreThoseOfTheRobotBuiltAtEachNominalState) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-region-L0");
  int checked = 0;
  VertexEnumerationOptions options;
  options.onVertex = [&](const VertexSample& v) {
    if (v.signs[0] != 1 || v.signs[5] != -1) return;  // a sample of the 4096 vertices
    const Eigen::VectorXd byHand = errorByHand(p, v.point);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(v.poseError[k], byHand[k], 1e-9) << k;
    ++checked;
  };
  ASSERT_TRUE(enumerateVertices(p, options).ok);
  EXPECT_EQ(checked, 1024);
}

TEST(Region, LongerCablesKeepTheTableIExtremaAndShorterOnesExceedThem) {
  // The paper's section VII: L0 in [L0_n, L0_n + 0.1] as nominal states, E in [4e6, 5e6].
  const ExtremaProblem longer = test::problemOf("paper-nitrile-section7");
  const ExtremaResult l = enumerateVertices(longer, {});
  ASSERT_TRUE(l.ok) << l.message;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(l.extrema[k].min.value, kTableI[k][0], 5e-8) << k;
    EXPECT_NEAR(l.extrema[k].max.value, kTableI[k][1], 5e-8) << k;
    // Reached at the region's nominal corner: the nominal lengths themselves.
    for (int j = 4; j < 8; ++j) EXPECT_EQ(l.extrema[k].max.vertex[j], -1);
  }
  // Shorter cables: reached at L0_n - 0.1, where the robot with those lengths gives the same.
  const ExtremaProblem shorter = test::problemOf("paper-nitrile-section7-shorter");
  const ExtremaResult s = enumerateVertices(shorter, {});
  ASSERT_TRUE(s.ok) << s.message;
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(s.extrema[k].min.value, 1.2 * kTableI[k][0]) << k;
    EXPECT_GT(s.extrema[k].max.value, 1.2 * kTableI[k][1]) << k;
    const ExtremumPoint& worst = s.extrema[k].max;
    for (int j = 4; j < 8; ++j) EXPECT_EQ(worst.vertex[j], -1);
    EXPECT_NEAR(worst.value, errorByHand(shorter, worst.point)[k], 1e-9);
  }
}

TEST(Region, GradientsAlongTheRegionMatchFiniteDifferences) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-region-L0");
  std::mt19937 rng(17);
  test::expectGradientsMatchDifferences(p, test::randomPointOf(p.box, rng), 1e-4);
}

TEST(Region, CertifiedBoundsHoldTheVerticesAndRandomPoints) {
  for (const char* name : {"paper-nitrile-region-1cm", "paper-nitrile-region-L0"}) {
    const ExtremaProblem p = test::problemOf(name);
    CertifyOptions options;
    options.alpha = 1e-6;
    const Certification c = test::certify(p, options);
    const ExtremaResult vertices = enumerateVertices(p, {});
    ASSERT_TRUE(vertices.ok) << vertices.message;
    std::mt19937 rng(23);
    std::vector<Eigen::VectorXd> errors;
    for (int s = 0; s < 10; ++s) errors.push_back(errorByHand(p, test::randomPointOf(p.box, rng)));
    test::expectCertifiedHoldVerticesAndSamples(c, vertices, errors, options.alpha, name);
  }
}

TEST(Region, ARegionWithoutUncertaintyIsCertifiedExactlyZero) {
  ExtremaProblem p = test::problemOf("paper-nitrile-region-1cm");
  std::vector<BoxCoordinate> region;
  for (const BoxCoordinate& c : p.box.coordinates())
    if (c.region) region.push_back(c);
  p.box = ParameterBox(region, p.robot.cableCount(), p.robot.dof());
  const Certification c = test::certify(p, {});
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_EQ(e.search.lower, 0.0);
    EXPECT_EQ(e.search.upper, 0.0);
  }
}

}  // namespace
}  // namespace cdpr
