// The certified extrema: against model.md's table and the vertex enumeration, against random
// interior points, with an interior extremum that vertices miss, and with a slack cable.
#include <gtest/gtest.h>

#include <random>

#include "BoxChecks.hpp"
#include "TestData.hpp"
#include "certify/Certifier.hpp"
#include "kinematics/Continuation.hpp"
#include "model/IrvineCable.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

struct MaterialCase {
  const char* name;
  double table[3][2];  // model.md: min and max of dx, dz, dtheta (6 significant digits)
};

class CertifiedMaterials : public ::testing::TestWithParam<MaterialCase> {};

TEST_P(CertifiedMaterials, EncloseTheTableAndTheVertexValuesWithinAlpha) {
  const ExtremaProblem p = test::problemOf(GetParam().name);
  CertifyOptions options;
  options.alpha = p.alpha;
  const Certification c = test::certify(p, options);
  const ExtremaResult vertices = enumerateVertices(p);
  ASSERT_EQ(c.extrema.size(), 6u);
  for (const CertifiedExtremum& e : c.extrema) {
    const int k = e.quantity.index;
    const SearchResult& s = e.search;
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(s.upper - s.lower, p.alpha) << e.quantity.name;
    // The vertex values are points of the branch: the minimum is at most, the maximum at least,
    // the vertex's value; here the extrema are at vertices, so the enclosures hold them.
    const double v = e.maximize ? vertices.extrema[k].max.value : vertices.extrema[k].min.value;
    EXPECT_LE(s.lower, v + 1e-15) << e.quantity.name;
    EXPECT_GE(s.upper, v - 1e-15) << e.quantity.name;
    const double printed = GetParam().table[k][e.maximize ? 1 : 0];
    EXPECT_NEAR(s.lower, printed, 5e-6 * std::abs(printed)) << e.quantity.name;
  }
}

INSTANTIATE_TEST_SUITE_P(
    Paper, CertifiedMaterials,
    ::testing::Values(
        MaterialCase{"paper-nitrile-1kg",
                     {{-0.0303122, 0.0303122}, {-0.0284936, 0.0181821}, {-0.0710396, 0.0710396}}},
        MaterialCase{
            "paper-nylon-1kg",
            {{-5.14551e-5, 5.14551e-5}, {-5.46211e-5, 1.38742e-5}, {-8.07944e-5, 8.07944e-5}}},
        MaterialCase{
            "paper-aramid-1kg",
            {{-2.62854e-6, 2.62854e-6}, {-2.95325e-6, 6.07404e-7}, {-4.12246e-6, 4.12246e-6}}}),
    [](const auto& info) {  // the material: paper-<material>-1kg
      const std::string name = std::string(info.param.name).substr(6);
      return name.substr(0, name.find('-'));
    });

TEST(Certifier, RandomInteriorPointsStayWithinTheCertifiedBounds) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  CertifyOptions options;
  options.alpha = p.alpha;
  const Certification c = test::certify(p, options);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  std::mt19937 rng(17);
  for (int s = 0; s < 40; ++s) {
    const Eigen::VectorXd point = test::randomPointOf(p.box, rng);
    const CableParameters q = p.box.at(p.nominal.parameters, point);
    const Eigen::VectorXd error =
        system.fromScaled(continueBranch(system, u0, p.nominal.parameters, q)).pose -
        p.nominal.configuration.pose;
    for (const CertifiedExtremum& e : c.extrema) {
      const double v = error[e.quantity.index];
      if (e.maximize)
        EXPECT_LE(v, e.search.upper) << s << " " << e.quantity.name;
      else
        EXPECT_GE(v, e.search.lower) << s << " " << e.quantity.name;
    }
  }
}

TEST(Certifier, TensionsEncloseTheirValuesAtTheVertices) {
  const ExtremaProblem p = test::problemOf("paper-aramid-1kg");
  CertifyOptions options;
  options.alpha = p.alpha;
  const Certification c = test::certify(p, options, false, true);
  ASSERT_EQ(c.extrema.size(), 2u * 2 * p.robot.cableCount());
  // Every vertex's tensions (continuation, double) lie within the certified [min, max].
  const SquareSystem system(p.robot, p.nominal.scaling);
  VertexEnumerationOptions visit;
  visit.onVertex = [&](const VertexSample& v) {
    const CableParameters q = p.box.at(p.nominal.parameters, v.point);
    const Eigen::VectorXd u =
        continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
    const Configuration conf = system.fromScaled(u);
    for (const CertifiedExtremum& e : c.extrema) {
      const int i = e.quantity.index;
      const double Fx = conf.forces(i, 0), Fz = conf.forces(i, 1);
      const double t = e.quantity.kind == QuantityKind::TensionA
                           ? tensionAtWinch(Fx, Fz, q.L0[i], p.robot.weightPerLength(i))
                           : tensionAtPlatform(Fx, Fz);
      const double slack = 1e-9 * t;
      if (e.maximize)
        EXPECT_LE(t, e.search.upper + slack) << e.quantity.name;
      else
        EXPECT_GE(t, e.search.lower - slack) << e.quantity.name;
    }
  };
  enumerateVertices(p, visit);
  for (const CertifiedExtremum& e : c.extrema) {
    EXPECT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, options.tensionAlpha) << e.quantity.name;
  }
}

TEST(Certifier, ASaggingCableIsNotCertifiedAndNamed) {
  // The lower cables of the nitrile robot up to 50 cm longer: their horizontal force falls from
  // 9.8 N to 0.5 N, they hang on their weight rather than pull, and no proof closes there. No
  // claim is made: every extremum is uncertified, with a sagging lower cable named, and the side
  // of the bound that the unresolved part could change is open.
  const ExtremaProblem p = test::nitrileWithSaggingLowerCables();
  CertifyOptions options;
  options.alpha = 1e-6;
  options.cover.maxDepth = 6;
  const Certification c = test::certify(p, options);
  EXPECT_FALSE(c.cover.unresolved.empty());
  for (const CertifiedExtremum& e : c.extrema) {
    EXPECT_FALSE(e.certified) << e.quantity.name;
    EXPECT_TRUE(e.reason.find("cable 3 sags") != std::string::npos ||
                e.reason.find("cable 4 sags") != std::string::npos)
        << e.reason;
    EXPECT_TRUE(std::isinf(e.maximize ? e.search.upper : e.search.lower)) << e.quantity.name;
  }
}

// A quantity given in closed form, with exact interval enclosures: the search alone.
class Paraboloid : public SearchModel {
 public:
  // q(p) = -(p0 - 0.3)^2 - 0.5 (p1 - 0.6)^2 + 0.1 p0 p1: its maximum is inside [0, 1]^2.
  static Interval value(const Interval& a, const Interval& b) {
    return -sqr(a - 0.3) - 0.5 * sqr(b - 0.6) + 0.1 * a * b;
  }
  std::optional<std::vector<Interval>> gradient(const SearchCell& c) const override {
    const Interval& a = c.box[0];
    const Interval& b = c.box[1];
    return std::vector<Interval>{-2.0 * (a - 0.3) + 0.1 * b, -(b - 0.6) + 0.1 * a};
  }
  Interval bound(const SearchCell& c, const std::vector<Interval>*) const override {
    return value(c.box[0], c.box[1]);
  }
  Interval valueAt(const SearchCell& c) const override { return value(c.box[0], c.box[1]); }
  std::shared_ptr<const CellProof> refine(const SearchCell&, const SearchCell& p,
                                          bool) const override {
    return p.proof;
  }
};

TEST(BranchAndBound, FindsAnInteriorMaximumThatTheVerticesMiss) {
  const Paraboloid q;
  const std::vector<Interval> box{Interval(0, 1), Interval(0, 1)};
  // Stationary point: -2 (a - 0.3) + 0.1 b = 0, -(b - 0.6) + 0.1 a = 0.
  const double a = (0.6 + 0.06) / (2 - 0.01), b = 0.6 + 0.1 * a;
  const double exact = Paraboloid::value(Interval(a), Interval(b)).mid();
  double vertexBest = -1e300;
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0}) vertexBest = std::max(vertexBest, Paraboloid::value(x, y).mid());
  SearchOptions options;
  options.alpha = 1e-9;
  const SearchResult r =
      searchExtremum(q, {{box, nullptr, 0}}, Bisector::linear(box), true, options, {{1.0, 1.0}});
  ASSERT_TRUE(r.certified) << r.reason;
  EXPECT_LE(r.lower, exact);
  EXPECT_GE(r.upper, exact);
  EXPECT_LE(r.upper - r.lower, 1e-9);
  EXPECT_GT(r.lower, vertexBest + 0.05);  // the best vertex is far below
  EXPECT_NEAR(r.best[0], a, 1e-3);
  EXPECT_NEAR(r.best[1], b, 1e-3);
  EXPECT_GT(r.stats.bisections, 0);
  EXPECT_GT(r.stats.pruned, 0);
  // And the minimum, on the boundary: monotone faces find it.
  const SearchResult m =
      searchExtremum(q, {{box, nullptr, 0}}, Bisector::linear(box), false, options);
  ASSERT_TRUE(m.certified) << m.reason;
  double vertexWorst = 1e300;
  for (double x : {0.0, 1.0})
    for (double y : {0.0, 1.0}) vertexWorst = std::min(vertexWorst, Paraboloid::value(x, y).mid());
  EXPECT_LE(m.lower, vertexWorst);
  EXPECT_GE(m.upper, vertexWorst - 1e-9);
}

TEST(BranchAndBound, ALimitLeavesAnHonestEnclosureUncertified) {
  const Paraboloid q;
  const std::vector<Interval> box{Interval(0, 1), Interval(0, 1)};
  SearchOptions options;
  options.alpha = 1e-12;
  options.maxBoxes = 5;
  const SearchResult r =
      searchExtremum(q, {{box, nullptr, 0}}, Bisector::linear(box), true, options);
  EXPECT_FALSE(r.certified);
  EXPECT_NE(r.reason.find("box limit"), std::string::npos) << r.reason;
  EXPECT_GT(r.unresolved, 0);
  const double a = (0.6 + 0.06) / (2 - 0.01), b = 0.6 + 0.1 * a;
  const double exact = Paraboloid::value(Interval(a), Interval(b)).mid();
  EXPECT_LE(r.lower, exact);
  EXPECT_GE(r.upper, exact);
}

}  // namespace
}  // namespace cdpr
