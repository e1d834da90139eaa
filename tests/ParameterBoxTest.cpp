// The one parameter box: its map to the model's parameters and to H_p's columns, its vertices
// and unit scaling, and the bisector that cuts its cells.
#include <gtest/gtest.h>

#include "TestData.hpp"
#include "certify/Bisector.hpp"
#include "interval/Interval.hpp"

namespace cdpr {
namespace {

// E of cable 2 in [4e6, 5e6], L0 of cable 1 in [1.0, 1.2], L0 of cable 4 in [2, 2] (a point).
ParameterBox smallBox() {
  return ParameterBox({{ParameterKind::E, 1, 4e6, 5e6, 5e6},
                       {ParameterKind::L0, 0, 1.0, 1.2, 1.1},
                       {ParameterKind::L0, 3, 2.0, 2.0, 2.0}},
                      4, 3);
}

CableParameters nominal() { return {{1.1, 1.5, 1.6, 2.0}, {5e6, 5e6, 5e6, 5e6}, {}, {}, {}}; }

TEST(ParameterBox, MapsItsCoordinatesOntoTheModelParameters) {
  const ParameterBox box = smallBox();
  // H_p's columns: L0_1..L0_4, then E_1..E_4.
  EXPECT_EQ(box.column(0), 4 + 1);
  EXPECT_EQ(box.column(1), 0);
  EXPECT_EQ(box.column(2), 3);
  EXPECT_EQ(box.coordinateOfColumn(5), 0);
  EXPECT_EQ(box.coordinateOfColumn(0), 1);
  EXPECT_EQ(box.coordinateOfColumn(6), -1);  // E_3 is not in the box
  const Eigen::Vector3d point(4.5e6, 1.05, 2.0);
  const CableParameters p = box.at(nominal(), point);
  EXPECT_EQ(p.E, (std::vector<double>{5e6, 4.5e6, 5e6, 5e6}));
  EXPECT_EQ(p.L0, (std::vector<double>{1.05, 1.5, 1.6, 2.0}));
  // The same map in intervals over a sub-box.
  const std::vector<Interval> cell{Interval(4e6, 4.5e6), Interval(1.0, 1.1), Interval(2.0)};
  const CableParametersOf<Interval> P = box.at<Interval>(nominal(), cell);
  EXPECT_EQ(P.E[1].lo, 4e6);
  EXPECT_EQ(P.E[1].hi, 4.5e6);
  EXPECT_TRUE(P.E[0].isPoint());
  EXPECT_EQ(P.E[0].lo, 5e6);
  EXPECT_EQ(P.L0[0].hi, 1.1);
  EXPECT_EQ(P.L0[2].lo, 1.6);
}

TEST(ParameterBox, VerticesSignsAndSides) {
  const ParameterBox box = smallBox();
  const Eigen::VectorXd v = box.vertex({1, -1, 1});
  EXPECT_EQ(v, Eigen::Vector3d(5e6, 1.0, 2.0));
  EXPECT_EQ(box.signsAt(v), (std::vector<int>{1, -1, 1}));
  EXPECT_TRUE(box.signsAt(Eigen::Vector3d(4.5e6, 1.0, 2.0)).empty());
  // Within tolerance * width of a bound counts as the bound.
  EXPECT_EQ(box.signsAt(Eigen::Vector3d(5e6 - 1e-4, 1.0 + 1e-12, 2.0), 1e-9),
            (std::vector<int>{1, -1, 1}));
  EXPECT_EQ(box.nominalPoint(), Eigen::Vector3d(5e6, 1.1, 2.0));
  const std::vector<Interval> sides = box.sides<Interval>();
  EXPECT_EQ(sides[1].lo, 1.0);
  EXPECT_EQ(sides[1].hi, 1.2);
  EXPECT_EQ(box.kinds(), (std::vector<ParameterKind>{ParameterKind::E, ParameterKind::L0}));
}

TEST(ParameterBox, UnitScalingRoundTrips) {
  const ParameterBox box = smallBox();
  const Eigen::Vector3d p(4.25e6, 1.15, 2.0);
  const std::vector<double> x = box.toUnit(p);
  EXPECT_DOUBLE_EQ(x[0], 0.25);
  EXPECT_DOUBLE_EQ(x[1], 0.75);
  EXPECT_EQ(x[2], 0.0);  // a point side has width 0
  const Eigen::VectorXd back = box.fromUnit(x.data());
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(back[j], p[j], 1e-12 * std::abs(p[j]));
}

TEST(ParameterBox, TheCaseBoxMatchesTheCaseFile) {
  // paper-nitrile-1kg: every E in [0.8 E, E], E = 5e6.
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  ASSERT_EQ(p.box.size(), 4);
  for (int j = 0; j < 4; ++j) {
    EXPECT_EQ(p.box[j].kind, ParameterKind::E);
    EXPECT_EQ(p.box[j].cable, j);
    EXPECT_DOUBLE_EQ(p.box[j].lower, 4e6);
    EXPECT_DOUBLE_EQ(p.box[j].upper, 5e6);
    EXPECT_EQ(p.box.column(j), 4 + j);
  }
}

TEST(Bisector, CutsTheWidestSideRelativeToTheRoot) {
  const std::vector<Interval> root{Interval(0, 10), Interval(0, 1)};
  const Bisector b = Bisector::linear(root);
  // Relative widths 0.3 and 0.5: the second side.
  const std::vector<Interval> cell{Interval(0, 3), Interval(0.5, 1)};
  EXPECT_EQ(b.side(cell), 1);
  const auto [low, high] = b.bisect(cell);
  EXPECT_EQ(low[1].hi, 0.75);
  EXPECT_EQ(high[1].lo, 0.75);
  EXPECT_EQ(low[0].hi, 3.0);
  // A tie goes to the first side; a point cell has none.
  EXPECT_EQ(b.side({Interval(0, 5), Interval(0, 0.5)}), 0);
  EXPECT_EQ(b.side({Interval(2), Interval(0.5)}), -1);
}

TEST(Bisector, MeasuresAndHalvesModuliInTheirCompliance) {
  const ParameterBox box(
      {{ParameterKind::L0, 0, 1.0, 1.1, 1.0}, {ParameterKind::E, 0, 1e6, 4e6, 4e6}}, 1, 3);
  const Bisector b = Bisector::inCompliance(box);
  // The modulus side [1e6, 2e6] is half of the root in 1/E (1e-6 - 5e-7 against 1e-6 - 2.5e-7 is
  // 2/3), more than the length side's 0.5.
  const std::vector<Interval> cell{Interval(1.0, 1.05), Interval(1e6, 2e6)};
  EXPECT_EQ(b.side(cell), 1);
  // Cut at the harmonic mean: the midpoint of the compliances.
  EXPECT_NEAR(b.cut(cell, 1), 2.0 / (1.0 / 1e6 + 1.0 / 2e6), 1e-6);
  // The same cell, linearly: the modulus side is a third of the root, the length side a half.
  EXPECT_EQ(Bisector::linear(box.sides<Interval>()).side(cell), 0);
}

}  // namespace
}  // namespace cdpr
