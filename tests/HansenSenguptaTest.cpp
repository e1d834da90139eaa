// The rows of a preconditioned interval system solved one after the other (certify/HansenSengupta):
// a system solved by hand where the Krawczyk image does not prove, every point system of its
// enclosures solved exactly, and the H-matrix test on a matrix that holds a singular one.
#include <gtest/gtest.h>

#include <Eigen/LU>

#include "certify/HansenSengupta.hpp"

namespace cdpr {
namespace {

TEST(HansenSengupta, RowsSolvedOneAfterTheOtherHoldEverySolutionWhereTheKrawczykImageDoesNot) {
  // A y = fixed with A = [[1 +- 0.05, +-3], [0, 1 +- 0.5]] (a stiff cable's test: a large
  // along-chord coupling, an across-chord entry that follows the tension) on R = (+-1.8, +-0.3).
  // The Krawczyk image, the along-chord row over the across one proven: 0.1 + 0.5 * 0.3 = 0.25
  // across, 1 + 0.05 * 1.8 + 3 * 0.25 = 1.84 along, outside R. Row by row: 0.1 / 0.5 = 0.2
  // across, (1 + 3 * 0.2) / 0.95 = 1.684 along, inside.
  IntervalMatrix A(2, 2);
  A(0, 0) = Interval(0.95, 1.05);
  A(0, 1) = Interval(-3.0, 3.0);
  A(1, 0) = Interval(0.0);
  A(1, 1) = Interval(0.5, 1.5);
  const IntervalVector fixed{Interval(-1.0, 1.0), Interval(-0.1, 0.1)};
  const IntervalVector R{Interval(-1.8, 1.8), Interval(-0.3, 0.3)};
  const Interval across = fixed[1] + (1.0 - A(1, 1)) * R[1];
  const Interval along = fixed[0] + (1.0 - A(0, 0)) * R[0] - A(0, 1) * intersect(across, R[1]);
  EXPECT_NEAR(along.hi, 1.84, 1e-12);
  EXPECT_FALSE(R[0].containsInInterior(along));
  const auto K = solvedRowByRow(A, fixed, R, {1, 0});
  ASSERT_TRUE(K.has_value());
  EXPECT_NEAR((*K)[1].hi, 0.2, 1e-12);
  EXPECT_NEAR((*K)[0].hi, 1.6 / 0.95, 1e-12);
  for (int p = 0; p < 2; ++p) EXPECT_TRUE(R[p].containsInInterior((*K)[p])) << p;
  EXPECT_TRUE(certainlyHMatrix(A, R));
  // Every point system of the enclosures (their corners) has its solution in K.
  for (int corner = 0; corner < 64; ++corner) {
    auto pick = [&](const Interval& x, int bit) { return (corner >> bit) & 1 ? x.hi : x.lo; };
    Eigen::Matrix2d a;
    a << pick(A(0, 0), 0), pick(A(0, 1), 1), 0.0, pick(A(1, 1), 2);
    const Eigen::Vector2d f(pick(fixed[0], 3), pick(fixed[1], 4));
    const Eigen::Vector2d y = a.lu().solve(f);
    for (int p = 0; p < 2; ++p) EXPECT_TRUE((*K)[p].contains(y[p])) << corner << ", " << p;
  }
  // A diagonal entry not proven positive: no rows solved.
  IntervalMatrix B = A;
  B(1, 1) = Interval(-0.1, 1.5);
  EXPECT_FALSE(solvedRowByRow(B, fixed, R, {1, 0}).has_value());
  // [[1, 0.5 .. 1.5], [1, 1]] holds the singular [[1, 1], [1, 1]]: no box makes it an H-matrix.
  IntervalMatrix S(2, 2);
  S(0, 0) = S(1, 0) = S(1, 1) = Interval(1.0);
  S(0, 1) = Interval(0.5, 1.5);
  for (double u1 : {0.1, 0.5, 1.0, 2.0})
    EXPECT_FALSE(certainlyHMatrix(S, {Interval(-1.0, 1.0), Interval(-u1, u1)})) << u1;
}

}  // namespace
}  // namespace cdpr
