// Slices of a length box across the robot's self-stress directions (ForceDirections): a redundant
// robot has cables - dof of them, its forces change fastest along them, and a pose cell proves a
// thin slice spanning the whole box where it cannot prove the box itself; the slice's enclosures
// hold the branch followed by continuation at random points of the slice.
#include <gtest/gtest.h>

#include <random>

#include "TestData.hpp"
#include "certify/BranchCover.hpp"
#include "certify/ForceDirections.hpp"
#include "kinematics/Continuation.hpp"

namespace cdpr {
namespace {

struct Whole {
  ExtremaProblem problem;
  IntervalParameters P;
  Eigen::VectorXd u;  // the branch at the box's centre
};

Whole wholeBox(const std::string& name) {
  Whole w{test::problemOf(name), {}, {}};
  w.P = parametersOf(w.problem, w.problem.box.sides<Interval>());
  const SquareSystem system(w.problem.robot, w.problem.nominal.scaling);
  w.u = continueBranch(system, system.toScaled(w.problem.nominal.configuration),
                       w.problem.nominal.parameters, midpoint(w.P));
  return w;
}

TEST(ForceDirections, AsManyFastDirectionsAsTheRobotHasSelfStresses) {
  for (const auto& [name, selfStresses] :
       {std::pair<std::string, int>{"cogiro8-dyneema-L0-2mm", 2},         // 8 cables, 6 dof
        std::pair<std::string, int>{"paper-aramid-L0-0.01-100kg", 1}}) {  // 4 cables, 3 dof
    const Whole w = wholeBox(name);
    const SquareSystem system(w.problem.robot, w.problem.nominal.scaling);
    const ForceDirections f = forceDirections(system, w.P, w.u);
    EXPECT_EQ(f.thin, selfStresses) << name;
    // The others change the forces at least 100 times more slowly (measured: 200 and 440).
    EXPECT_LT(f.rates[f.thin], f.rates[f.thin - 1] / 100) << name;
    const Eigen::MatrixXd VtV = f.V.transpose() * f.V;
    EXPECT_TRUE(VtV.isIdentity(1e-12)) << name;
  }
}

TEST(ForceDirections, ASliceSpanningCoGiRosLengthBoxIsProvenAndHoldsTheBranch) {
  // CoGiRo, every L0 +-2 mm: no pose cell proves the box, nor its central 55 % (the central half
  // it does).
  const Whole w = wholeBox("cogiro8-dyneema-L0-2mm");
  const SquareSystem system(w.problem.robot, w.problem.nominal.scaling);
  EXPECT_FALSE(provePoseCell(system, w.P, w.u).has_value());
  EXPECT_FALSE(provePoseCell(
                   system, parametersOf(w.problem, w.problem.box.centralSides<Interval>(0.55)), w.u)
                   .has_value());
  // A slice 3 % of the box's reach thick across the two self-stress directions, through all of it.
  const ForceDirections f = forceDirections(system, w.P, w.u);
  std::vector<Interval> S;
  for (int a = 0; a < f.thin; ++a) S.push_back(Interval(-0.03, 0.03) * f.reach(a));
  const ParameterCell slice = sliceOf(f, S);
  const auto cell = provePoseCell(system, slice, w.u);
  ASSERT_TRUE(cell.has_value());

  // Random points of the slice inside the box.
  const int m = static_cast<int>(f.V.rows());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int held = 0;
  for (int k = 0; k < 200 && held < 12; ++k) {
    Eigen::VectorXd s(f.thin), d(m);
    for (int a = 0; a < f.thin; ++a) s[a] = S[a].hi * unit(rng);
    for (int a = 0; a < m; ++a) d[a] = unit(rng);
    const std::optional<CableParameters> point = f.at(s, d);
    if (!point) continue;
    const CableParameters& q = *point;
    const Eigen::VectorXd u = continueBranch(system, w.u, f.box.centre, q);
    const IntervalParameters at = pointParameters(q);
    const IntervalVector U = cell->enclosure(system, at);
    for (int j = 0; j < system.size(); ++j) EXPECT_TRUE(U[j].contains(u[j])) << "unknown " << j;
    EXPECT_TRUE(cell->uniqueAt(system, at, pointBox(u)));
    ++held;
  }
  EXPECT_EQ(held, 12);
}

}  // namespace
}  // namespace cdpr
