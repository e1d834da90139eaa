// The Irvine cable: stable evaluation, its limits, its monotonicity and the one-cable inverse.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "model/Dual.hpp"
#include "model/IrvineCable.hpp"
#include "model/IrvineCableInverse.hpp"
#include "model/ModelError.hpp"

namespace cdpr {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// The printed equations evaluated as written, in long double: an independent reference where
// they do not cancel (w L0 comparable to the tension).
CableEndPoint<long double> naive(long double Fx, long double Fz, long double L0, long double EA,
                                 long double w) {
  const long double x =
      Fx * L0 / EA + Fx / w * (std::asinh(Fz / Fx) - std::asinh((Fz - w * L0) / Fx));
  const long double z =
      Fz * L0 / EA - w * L0 * L0 / (2 * EA) +
      (std::sqrt(Fx * Fx + Fz * Fz) - std::sqrt(Fx * Fx + (Fz - w * L0) * (Fz - w * L0))) / w;
  return {x, z};
}

TEST(IrvineCable, MatchesThePrintedEquationsWhereTheyAreWellConditioned) {
  for (double Fx : {0.5, 3.0, 20.0})
    for (double Fz : {-8.0, -1.0, 0.0, 2.0, 9.0})
      for (double EA : {1e2, 1e4, 1e7}) {
        const double L0 = 1.7, w = 2.1;
        const auto p = irvineEndPoint(Fx, Fz, L0, EA, w);
        const auto q = naive(Fx, Fz, L0, EA, w);
        EXPECT_NEAR(p.x, static_cast<double>(q.x), 1e-13 * L0) << Fx << " " << Fz << " " << EA;
        EXPECT_NEAR(p.z, static_cast<double>(q.z), 1e-13 * L0) << Fx << " " << Fz << " " << EA;
      }
}

TEST(IrvineCable, MasslessCableIsAStraightElasticCable) {
  const double Fx = 12.0, Fz = -5.0, L0 = 1.3, EA = 300.0;
  const double T = std::hypot(Fx, Fz), stretched = L0 * (1.0 + T / EA);
  const auto p = irvineEndPoint(Fx, Fz, L0, EA, 0.0);
  EXPECT_DOUBLE_EQ(p.x, stretched * Fx / T);
  EXPECT_DOUBLE_EQ(p.z, stretched * Fz / T);
}

TEST(IrvineCable, IdealCableLimitIsExact) {
  // E -> infinity and mu -> 0: B - A = L0 (Fx, Fz) / T_B, with no cancellation left.
  const double Fx = 7.0, Fz = 3.0, L0 = 2.5, T = std::hypot(Fx, Fz);
  const auto p = irvineEndPoint(Fx, Fz, L0, kInf, 0.0);
  EXPECT_DOUBLE_EQ(p.x, L0 * Fx / T);
  EXPECT_DOUBLE_EQ(p.z, L0 * Fz / T);
  // A vanishing weight approaches the limit continuously (no 0/0, no lost digits).
  const auto q = irvineEndPoint(Fx, Fz, L0, kInf, 1e-12);
  EXPECT_NEAR(q.x, p.x, 1e-12);
  EXPECT_NEAR(q.z, p.z, 1e-12);
  const auto r = irvineEndPoint(Fx, Fz, L0, kInf, 1e-300);
  EXPECT_DOUBLE_EQ(r.x, p.x);
  EXPECT_DOUBLE_EQ(r.z, p.z);
}

TEST(IrvineCable, HeightVanishesExactlyAtHalfTheWeight) {
  for (double w : {0.01, 2.0, 50.0}) {
    const double L0 = 1.9;
    EXPECT_EQ(irvineEndPoint(4.0, 0.5 * w * L0, L0, 1e3, w).z, 0.0);
  }
}

TEST(IrvineCable, ZeroVerticalForceOfAMasslessCable) {
  // a = b = 0: the asinh difference quotient takes its limit 1.
  const auto p = irvineEndPoint(5.0, 0.0, 2.0, kInf, 0.0);
  EXPECT_DOUBLE_EQ(p.x, 2.0);
  EXPECT_DOUBLE_EQ(p.z, 0.0);
}

TEST(IrvineCable, EndPointIsIncreasingInEachForce) {
  using D = Dual<double, 2>;
  for (double Fx : {0.01, 1.0, 100.0, 1e5})
    for (double Fz : {-1e4, -30.0, 0.0, 1.0, 5.0, 1e3})
      for (double EA : {1e2, 1e5, kInf}) {
        const auto p =
            irvineEndPoint(D::variable(Fx, 0), D::variable(Fz, 1), D(3.0), D(EA), D(2.2));
        EXPECT_GT(p.x.d[0], 0) << Fx << " " << Fz << " " << EA;
        EXPECT_GT(p.z.d[1], 0) << Fx << " " << Fz << " " << EA;
      }
}

TEST(IrvineCable, SeriesAndDirectAsinhQuotientAgreeAtTheSwitch) {
  using D = Dual<double, 1>;
  for (double s : {0.0999999, 0.1000001, -0.0999999, -0.1000001}) {
    const D r = asinhOverArgument(D::variable(s, 0));
    const double exact = std::asinh(s) / s;
    const double slope = (s / std::sqrt(1 + s * s) - std::asinh(s)) / (s * s);
    EXPECT_NEAR(r.v, exact, 1e-15);
    EXPECT_NEAR(r.d[0], slope, 1e-12);
  }
}

TEST(IrvineCable, TensionsDifferByTheCableWeight) {
  const double Fx = 3.0, Fz = 10.0, L0 = 2.0, w = 1.5;
  EXPECT_DOUBLE_EQ(tensionAtPlatform(Fx, Fz), std::hypot(3.0, 10.0));
  EXPECT_DOUBLE_EQ(tensionAtWinch(Fx, Fz, L0, w), std::hypot(3.0, 7.0));
}

// Forward then inverse over a grid of cable lengths, weights, stiffnesses, tensions and force
// directions at B (from 80 degrees below to 75 degrees above the horizontal: nearer the vertical
// the inverse problem loses its conditioning, and at it Fx > 0 fails). An inextensible cable
// much tighter than its weight is left out: its chord differs from L0 by (w L0 / T)^2 / 24,
// below what a double resolves, so its force is not determined by its end point.
TEST(IrvineCableInverse, RoundTripsOverAGrid) {
  int cases = 0;
  for (double L0 : {0.4, 2.0, 15.0})
    for (double w : {0.0, 0.05, 2.177})
      for (double EA : {1e2, 1e4, 1e7, kInf})
        for (double T : {0.2, 5.0, 300.0, 1e5})
          for (double degrees : {-80.0, -30.0, 0.0, 20.0, 75.0}) {
            if (!std::isfinite(EA) && T > 1e3 * w * L0) continue;
            const double Fx = T * std::cos(degrees * M_PI / 180);
            const double Fz = T * std::sin(degrees * M_PI / 180);
            const auto p = irvineEndPoint(Fx, Fz, L0, EA, w);
            const CableForces f = solveCableForces(p.x, p.z, L0, EA, w);
            const auto q = irvineEndPoint(f.Fx, f.Fz, L0, EA, w);
            EXPECT_NEAR(q.x, p.x, 1e-12 * L0);
            EXPECT_NEAR(q.z, p.z, 1e-12 * L0);
            // Forces are recovered up to the conditioning of the inverse problem, which grows
            // with the stiffness against the tension.
            const double scale = T + w * L0;
            const double conditioning = std::isfinite(EA) ? 1.0 + EA / scale : 1e6;
            const double tol = 1e-9 * scale * conditioning;
            EXPECT_NEAR(f.Fx, Fx, tol) << L0 << " " << w << " " << EA << " " << T << " " << degrees;
            EXPECT_NEAR(f.Fz, Fz, tol) << L0 << " " << w << " " << EA << " " << T << " " << degrees;
            EXPECT_GT(f.Fx, 0);
            ++cases;
          }
  EXPECT_EQ(cases, 620);  // 720 combinations, less 100 inextensible ones too tight to resolve
}

TEST(IrvineCableInverse, SaggingCableLongerThanItsChord) {
  // A heavy, inextensible cable of 3 m hanging between points 2 m apart.
  const CableForces f = solveCableForces(2.0, 0.0, 3.0, kInf, 1.0);
  const auto p = irvineEndPoint(f.Fx, f.Fz, 3.0, kInf, 1.0);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(p.z, 0.0, 1e-12);
  EXPECT_NEAR(f.Fz, 1.5, 1e-12);  // symmetric: each end carries half the weight
}

TEST(IrvineCableInverse, StartedFromANeighbourOrFromFarOffItFindsTheSameForces) {
  // A stiff aramid cable, taut (~1 kN) and hanging on its weight (~1 N): started from the
  // solution 1 um away, from a force a thousand times off, or from one pointing down, the
  // inverse returns the forces of the cold start; the neighbour's start skips the search for a
  // first guess and takes no more steps (2 against 4 where the cable hangs).
  const double EA = 1e11 * M_PI * 9e-6, w = 0.2219 * 9.81;
  for (double L0 : {1.27, 1.3095}) {
    const CableForces cold = solveCableForces(0.7469, 1.0278, L0, EA, w);
    const CableForces neighbour = solveCableForces(0.746901, 1.0278, L0, EA, w);
    const CableForces far{1e-3 * cold.Fx, 1e3 * cold.Fz, 0}, down{cold.Fx, -5 * cold.Fz, 0};
    for (const CableForces* start : {&neighbour, &far, &down}) {
      const CableForces f = solveCableForces(0.7469, 1.0278, L0, EA, w, start);
      EXPECT_NEAR(f.Fx, cold.Fx, 1e-9 * std::hypot(cold.Fx, cold.Fz)) << L0;
      EXPECT_NEAR(f.Fz, cold.Fz, 1e-9 * std::hypot(cold.Fx, cold.Fz)) << L0;
    }
    const int warm = solveCableForces(0.7469, 1.0278, L0, EA, w, &neighbour).iterations;
    EXPECT_LE(warm, cold.iterations) << L0;
  }
}

TEST(IrvineCableInverse, RefusesWhenNoSolutionWithPositiveFxExists) {
  EXPECT_THROW(solveCableForces(0.0, 1.0, 2.0, 1e3, 1.0), ModelError);   // vertical
  EXPECT_THROW(solveCableForces(3.0, 0.0, 2.0, kInf, 1.0), ModelError);  // too short
  EXPECT_THROW(solveCableForces(1.0, 0.0, 2.0, 1e3, 0.0), ModelError);   // slack, massless
  EXPECT_THROW(solveCableForces(1.0, 0.0, -2.0, 1e3, 1.0), ModelError);  // bad data
  try {
    solveCableForces(3.0, 0.0, 2.0, kInf, 1.0);
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("inextensible"), std::string::npos);
  }
}

}  // namespace
}  // namespace cdpr
