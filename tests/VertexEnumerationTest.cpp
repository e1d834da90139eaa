// The extremal errors of model.md section 5 by vertex enumeration, and the enumeration itself.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "TestData.hpp"
#include "kinematics/Continuation.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

struct ExtremaRow {
  const char* material;
  double values[6];  // min dx, max dx, min dz, max dz, min dtheta, max dtheta
  friend std::ostream& operator<<(std::ostream& o, const ExtremaRow& r) { return o << r.material; }
};

// model.md section 5, E_i in [0.8 E, E], 1 kg.
constexpr ExtremaRow kExtremaTable[] = {
    {"nitrile", {-0.0303122, 0.0303122, -0.0284936, 0.0181821, -0.0710396, 0.0710396}},
    {"nylon", {-5.14551e-5, 5.14551e-5, -5.46211e-5, 1.38742e-5, -8.07944e-5, 8.07944e-5}},
    {"aramid", {-2.62854e-6, 2.62854e-6, -2.95325e-6, 6.07404e-7, -4.12246e-6, 4.12246e-6}},
};

// The vertex that reaches each extremum, the same for the three materials.
const std::vector<int> kVertices[6] = {{1, -1, -1, 1}, {-1, 1, 1, -1}, {-1, -1, 1, 1},
                                       {1, 1, -1, -1}, {1, -1, 1, -1}, {-1, 1, -1, 1}};

class ExtremaTable : public ::testing::TestWithParam<ExtremaRow> {};

TEST_P(ExtremaTable, MatchesTheSpecification) {
  const ExtremaRow& row = GetParam();
  const ExtremaProblem p = test::problemOf(std::string("paper-") + row.material + "-1kg");
  const ExtremaResult r = enumerateVertices(p);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(r.extrema.size(), 3u);
  EXPECT_EQ(r.evaluations, 16);
  for (int k = 0; k < 3; ++k) {
    const ExtremumPoint* points[2] = {&r.extrema[k].min, &r.extrema[k].max};
    for (int s = 0; s < 2; ++s) {
      const double expected = row.values[2 * k + s];
      EXPECT_NEAR(points[s]->value, expected, 1e-5 * std::abs(expected))
          << "coordinate " << k << (s ? " max" : " min");
      EXPECT_EQ(points[s]->vertex, kVertices[2 * k + s]) << "coordinate " << k;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Materials, ExtremaTable, ::testing::ValuesIn(kExtremaTable),
                         [](const auto& info) { return std::string(info.param.material); });

TEST(VertexEnumeration, RandomInteriorPointsStayWithinTheVertexExtrema) {
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const ExtremaResult r = enumerateVertices(p);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  std::mt19937 rng(2024);
  std::uniform_real_distribution<double> E(4e6, 5e6);
  for (int sample = 0; sample < 200; ++sample) {
    Eigen::VectorXd point(4);
    for (int j = 0; j < 4; ++j) point[j] = E(rng);
    const Eigen::VectorXd u =
        continueBranch(system, u0, p.nominal.parameters, p.box.at(p.nominal.parameters, point));
    const Eigen::VectorXd error = system.fromScaled(u).pose - p.nominal.configuration.pose;
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(error[k], r.extrema[k].min.value - 1e-12) << "sample " << sample;
      EXPECT_LE(error[k], r.extrema[k].max.value + 1e-12) << "sample " << sample;
    }
  }
}

TEST(VertexEnumeration, GrayCodeVisitsEveryVertexOnceForACombinedBox) {
  // E and L0 together (8 parameters); the nominal lengths are interior, so the enumeration
  // first moves to the nearest vertex.
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  for (int i = 0; i < 4; ++i) {
    ParameterUncertainty u;
    u.kind = ParameterKind::L0;
    u.cable = i;
    u.form = ParameterUncertainty::Form::PlusMinus;
    u.a = 0.005;
    c.uncertainty.push_back(u);
  }
  const ExtremaProblem p = buildProblem(c);
  ASSERT_EQ(p.box.size(), 8);
  std::set<std::vector<int>> seen;
  VertexEnumerationOptions options;
  int visits = 0;
  options.onVertex = [&](const VertexSample& v) {
    ++visits;
    seen.insert(v.signs);
    EXPECT_EQ(v.point, p.box.vertex(v.signs));
  };
  const ExtremaResult r = enumerateVertices(p, options);
  EXPECT_EQ(visits, 256);
  EXPECT_EQ(seen.size(), 256u);
  EXPECT_EQ(r.evaluations, 256);
}

TEST(VertexEnumeration, ExtremaDoNotDependOnThePathToTheVertex) {
  // The value at the reported vertex, reached straight from the nominal solution, is the same
  // as the one found along the Gray code.
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const ExtremaResult r = enumerateVertices(p);
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  for (int k = 0; k < 3; ++k) {
    const ExtremumPoint& e = r.extrema[k].max;
    const Eigen::VectorXd u =
        continueBranch(system, u0, p.nominal.parameters, p.box.at(p.nominal.parameters, e.point));
    const double direct = system.fromScaled(u).pose[k] - p.nominal.configuration.pose[k];
    EXPECT_NEAR(direct, e.value, 1e-12);
  }
}

TEST(VertexEnumeration, RefusesABoxTooLargeToEnumerate) {
  ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  std::vector<BoxCoordinate> many(kMaxVertexParameters + 1, p.box[0]);
  p.box = ParameterBox(many, p.robot.cableCount(), p.robot.dof());
  EXPECT_THROW(enumerateVertices(p), ModelError);
}

}  // namespace
}  // namespace cdpr
