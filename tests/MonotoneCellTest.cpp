// The monotone pose cell (MonotoneCell) and the bounds it is built on (CableForceBounds): a
// cable's forces over a box hold every state of the box, sampled by the one-cable inverse, and
// are attained at its corners; the whole of the paper's Table III box, and the +-2 cm box, are
// each one cell, whose pose box holds the branch followed by continuation, and whose point
// enclosures are tight; a piece of the cell, narrowed, holds the branch there; the certifier then
// certifies both boxes' six extrema at the vertex enumeration's values.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "TestData.hpp"
#include "certify/BranchCover.hpp"
#include "certify/CableForceBounds.hpp"
#include "certify/MonotoneCell.hpp"
#include "kinematics/Continuation.hpp"
#include "model/IrvineCable.hpp"
#include "model/IrvineCableInverse.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

// An aramid cable of the paper's robot (6 mm, E = 1e11 Pa, 0.2219 kg/m).
constexpr double kEA = 1e11 * M_PI * 0.003 * 0.003;
constexpr double kWeight = 0.2219 * 9.81;

struct CableBox {
  Interval h, v, L0, EA;
};

// Every state of the box, sampled (its corners first), lies in the bounds; Fx's bounds are its
// values at two corners.
void expectHoldsAndTight(const CableBox& b, double acrossWidth) {
  const auto bounds = cableForceBounds(b.h, b.v, b.L0, b.EA, kWeight);
  ASSERT_TRUE(bounds.has_value());
  std::mt19937 rng(5);
  auto pick = [&](const Interval& x, int k, int bit) {
    return k < 16 ? ((k >> bit & 1) ? x.hi : x.lo)
                  : std::uniform_real_distribution<double>(x.lo, x.hi)(rng);
  };
  double least = INFINITY, most = 0;
  for (int k = 0; k < 216; ++k) {
    const double h = pick(b.h, k, 0), v = pick(b.v, k, 1), L0 = pick(b.L0, k, 2),
                 EA = pick(b.EA, k, 3);
    const CableForces f = solveCableForces(h, v, L0, EA, kWeight);
    const double c = std::hypot(h, v), along = (f.Fx * h + f.Fz * v) / c,
                 across = (f.Fz * h - f.Fx * v) / c;
    EXPECT_TRUE(bounds->Fx.contains(f.Fx)) << k << " " << f.Fx;
    EXPECT_TRUE(bounds->Fz.contains(f.Fz)) << k << " " << f.Fz;
    EXPECT_TRUE(bounds->along.contains(along)) << k << " " << along;
    EXPECT_TRUE(bounds->across.contains(across)) << k << " " << across;
    if (const auto& link = bounds->linked) {  // Fz as tied to Fx
      EXPECT_TRUE((link->Fz0 + link->slope * (f.Fx - link->Fx0) + link->rest).contains(f.Fz))
          << k << " " << f.Fz;
    }
    least = std::min(least, f.Fx);
    most = std::max(most, f.Fx);
  }
  EXPECT_NEAR(bounds->Fx.lo, least, 1e-9 * least);
  EXPECT_NEAR(bounds->Fx.hi, most, 1e-9 * most);
  EXPECT_LT(bounds->across.width(), acrossWidth);
}

TEST(CableForceBounds, HoldEveryStateOfABoxAndAreAttainedAtItsCorners) {
  // An upper cable, taut: 0.5 mm of span and 0.2 mm of length move its tension from ~360 to
  // ~2300 N. Its force across the chord is its weight moment, w L0 h / (2 c) to 0.2 %.
  expectHoldsAndTight({Interval(0.7495, 0.75), Interval(-1.4505, -1.45), Interval(1.6313, 1.6315),
                       Interval(0.95 * kEA, kEA)},
                      2e-3 * kWeight * 1.6315);
  // A lower cable hanging on its own weight, 1 cm longer than its chord: Fx of a few newtons.
  // The weight moment alone would leave its force across the chord anywhere in [0, 1.6] N; its
  // height ties Fz to Fx, 0.33 N wide where the samples span 0.006 N.
  expectHoldsAndTight(
      {Interval(0.7495, 0.75), Interval(1.05, 1.0505), Interval(1.2968, 1.2973), Interval(kEA)},
      0.4);
  // The same, 3 to 5 cm longer than its chord over 2.5 mm of length (the Table III box's lower
  // cable where the platform hangs on the upper ones): 0.014 N where the samples span 0.006 N.
  expectHoldsAndTight({Interval(0.74688547, 0.74691586), Interval(1.02776202, 1.02781297),
                       Interval(1.307, 1.3095), Interval(kEA)},
                      0.02);
}

TEST(CableForceBounds, AProvenPointIsTheInversesSolution) {
  // The enclosure is narrow (a stiff cable turns an ulp of its end point into ~1e-10 N), and puts B
  // where it is asked to (the floating-point inverse, Newton stopped at its tolerance, is near it,
  // not in it).
  const CableForces f = solveCableForces(0.75, -1.45, 1.6314, kEA, kWeight);
  const auto p =
      provenCableForces(Interval(0.75), Interval(-1.45), Interval(1.6314), Interval(kEA), kWeight);
  ASSERT_TRUE(p.has_value());
  EXPECT_LT(p->Fx.width(), 1e-10 * f.Fx);
  EXPECT_LT(p->Fz.width(), 1e-10 * std::abs(f.Fz));
  EXPECT_NEAR(p->Fx.mid(), f.Fx, 1e-8 * f.Fx);
  EXPECT_NEAR(p->Fz.mid(), f.Fz, 1e-8 * std::abs(f.Fz));
  const CableEndPoint<double> e = irvineEndPoint(p->Fx.mid(), p->Fz.mid(), 1.6314, kEA, kWeight);
  EXPECT_NEAR(e.x, 0.75, 1e-14);
  EXPECT_NEAR(e.z, -1.45, 1e-14);
}

// The cell holds the branch, followed by continuation from the nominal, at every vertex of the
// box and at random points, with point enclosures narrower than 1e-9 where it is unique.
void expectHoldsTheBranch(const ExtremaProblem& p, const MonotoneCell& cell) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  const std::vector<Interval> box = p.box.sides<Interval>();
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  std::mt19937 rng(3);
  for (int k = 0; k < 36; ++k) {
    Eigen::VectorXd x(4);
    for (int j = 0; j < 4; ++j)
      x[j] = k < 16 ? ((k >> j & 1) ? box[j].hi : box[j].lo)
                    : std::uniform_real_distribution<double>(box[j].lo, box[j].hi)(rng);
    const CableParameters q = p.box.at(p.nominal.parameters, x);
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, q);
    const IntervalParameters at = pointParameters(q);
    const IntervalVector U = cell.enclosure(system, at);
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(cell.pose[j].contains(u[j] * system.columnScale(j))) << k << " " << j;
      EXPECT_TRUE(U[j].contains(u[j])) << k << " " << j;
      EXPECT_LT(U[j].width() * system.columnScale(j), 1e-9) << k << " " << j;
    }
    EXPECT_TRUE(cell.uniqueAt(system, at, U)) << k;
  }
}

TEST(MonotoneCell, ProvesTheWholeTableIIIBoxInOneCellAndHoldsTheBranch) {
  // Aramid, 100 kg, every L0 +-0.01 m: over the box a lower cable passes from ~2000 N to ~2 N
  // (hanging on its weight) and another to 13 kN; no Krawczyk test holds on 3 % of it.
  const ExtremaProblem p = test::problemOf("paper-aramid-L0-0.01-100kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const std::vector<Interval> box = p.box.sides<Interval>();
  const IntervalParameters P = parametersOf(p, box);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  const auto cell = proveMonotoneCell(system, P, u0);
  ASSERT_TRUE(cell.has_value());
  expectHoldsTheBranch(p, *cell);
  std::mt19937 rng(7);
  // Its pieces: a quarter of every side at the vertex of the least z (every cable taut) and at
  // the vertex of the longest lengths (the lower cables hang on their weight). The narrowed pose
  // box lies in the cell's, is smaller, and holds the branch at random points of the piece.
  for (const double side : {+1.0, -1.0}) {
    IntervalParameters Q = P;
    for (int j = 0; j < 4; ++j) {
      const bool high = side > 0 ? j < 2 : true;
      const Interval& b = box[j];
      Q.L0[j] =
          high ? Interval(b.hi - 0.25 * b.width(), b.hi) : Interval(b.lo, b.lo + 0.25 * b.width());
    }
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, midpoint(Q));
    const MonotoneCell piece = narrowedCell(system, *cell, Q, u);
    double volume = 1;
    for (int j = 0; j < 3; ++j) {
      EXPECT_TRUE(cell->pose[j].contains(piece.pose[j])) << side << " " << j;
      volume *= piece.pose[j].width() / cell->pose[j].width();
    }
    // A quarter of each side: the branch's range there is about a quarter of the cell's on a
    // taut piece, volume (1/4)^3; on a sagging one it bends, and the box is shaved.
    EXPECT_LT(volume, side > 0 ? 0.02 : 0.2) << side;
    for (int k = 0; k < 10; ++k) {
      CableParameters q = midpoint(Q);
      for (int j = 0; j < 4; ++j)
        q.L0[j] = std::uniform_real_distribution<double>(Q.L0[j].lo, Q.L0[j].hi)(rng);
      const Eigen::VectorXd uq = continueBranch(system, u0, p.nominal.parameters, q);
      for (int j = 0; j < 3; ++j)
        EXPECT_TRUE(piece.pose[j].contains(uq[j] * system.columnScale(j))) << side << " " << k;
    }
  }
}

TEST(MonotoneCell, ProvesTheWholeTwoCentimetreBoxInOneCell) {
  // Every L0 +-0.02 m: both lower cables hang on their weight over part of the box (Fx ~1 N),
  // where only the bound h / Fx of a cable's flexibility keeps the stiffness bounded.
  const ExtremaProblem p = test::problemOf("paper-aramid-L0-0.02-100kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const IntervalParameters P = parametersOf(p, p.box.sides<Interval>());
  const auto cell = proveMonotoneCell(system, P, system.toScaled(p.nominal.configuration));
  ASSERT_TRUE(cell.has_value());
  EXPECT_GT(cell->stiffness, 0);
  expectHoldsTheBranch(p, *cell);
}

// Each extremum at a vertex: certified within alpha with the vertex enumeration's value inside,
// the whole box one cell, its pieces the same cell with narrower pose boxes; random interior
// points of the branch lie within the bounds.
void expectEveryExtremumCertifiedAtItsVertex(const char* name) {
  const ExtremaProblem p = test::problemOf(name);
  const std::vector<Target> targets = extremaTargets(p.robot, true, false);
  ASSERT_EQ(targets.size(), 6u);
  CertifyOptions options;
  options.alpha = p.alpha;
  const Certification c = certifyExtrema(p, targets, options, vertexSeeds(p, targets));
  EXPECT_EQ(c.cover.cells.size(), 1u);
  const ExtremaResult vertices = enumerateVertices(p);
  ASSERT_EQ(vertices.extrema.size(), 3u);
  for (std::size_t k = 0; k < c.extrema.size(); ++k) {
    const CertifiedExtremum& e = c.extrema[k];
    EXPECT_TRUE(e.certified) << k << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, p.alpha) << k;
    const auto& extremum = vertices.extrema[k / 2];
    const double atVertex = e.maximize ? extremum.max.value : extremum.min.value;
    EXPECT_LE(e.search.lower, atVertex) << k;
    EXPECT_GE(e.search.upper, atVertex) << k;
  }
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  const std::vector<Interval> box = p.box.sides<Interval>();
  std::mt19937 rng(11);
  for (int k = 0; k < 20; ++k) {
    Eigen::VectorXd x(4);
    for (int j = 0; j < 4; ++j)
      x[j] = std::uniform_real_distribution<double>(box[j].lo, box[j].hi)(rng);
    const CableParameters q = p.box.at(p.nominal.parameters, x);
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, q);
    for (int j = 0; j < 3; ++j) {
      const double error = u[j] * system.columnScale(j) - p.nominal.configuration.pose[j];
      EXPECT_GE(error, c.extrema[2 * j].search.lower) << k << " " << j;
      EXPECT_LE(error, c.extrema[2 * j + 1].search.upper) << k << " " << j;
    }
  }
}

TEST(MonotoneCell, EveryExtremumOfTheTableIIIBoxIsCertifiedAndHoldsTheBranch) {
  expectEveryExtremumCertifiedAtItsVertex("paper-aramid-L0-0.01-100kg");
}

TEST(MonotoneCell, EveryExtremumOfTheTwoCentimetreBoxIsCertifiedAndHoldsTheBranch) {
  // The lowest pose is the hard one: the pieces where the platform hangs on the upper cables and
  // the lower ones sag are bounded only once each sagging cable's Fz is tied to its Fx.
  expectEveryExtremumCertifiedAtItsVertex("paper-aramid-L0-0.02-100kg");
}

}  // namespace
}  // namespace cdpr
