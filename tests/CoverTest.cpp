// The cover of the robot's branch where it used to refuse without cause: boxes that do not
// contain the nominal parameters (worn cables, a length offset), very thin boxes; the value it
// reports at the best point against `dk` there; its budgets.
#include <gtest/gtest.h>

#include <random>

#include "BoxChecks.hpp"
#include "TestData.hpp"
#include "certify/BranchCover.hpp"
#include "certify/BranchProof.hpp"
#include "kinematics/Continuation.hpp"
#include "solvers/vertex/VertexEnumeration.hpp"

namespace cdpr {
namespace {

// A case (the nitrile one unless named) with every cable's E in [(1 + lo) E, (1 + hi) E], or its
// L0 offset by [lo, hi] m.
ExtremaProblem withBox(ParameterKind kind, double lo, double hi,
                       const char* name = "paper-nitrile-1kg") {
  ExtremaProblem p = test::problemOf(name);
  std::vector<BoxCoordinate> box;
  for (int i = 0; i < p.robot.cableCount(); ++i) {
    const double n =
        kind == ParameterKind::E ? p.nominal.parameters.E[i] : p.nominal.parameters.L0[i];
    box.push_back(kind == ParameterKind::E ? BoxCoordinate{kind, i, (1 + lo) * n, (1 + hi) * n, n}
                                           : BoxCoordinate{kind, i, n + lo, n + hi, n});
  }
  p.box = ParameterBox(box, p.robot.cableCount(), p.robot.dof());
  return p;
}

// Certified, at most alpha wide, holding the vertex enumeration's values (the extrema of these
// boxes are at vertices) and the pose errors at random interior points (continuation); the
// certification in *out if given.
void expectCertifiedAndHolding(const ExtremaProblem& p, double alpha,
                               Certification* out = nullptr) {
  CertifyOptions options;
  options.alpha = alpha;
  const Certification c = test::certify(p, options);
  if (out) *out = c;
  ASSERT_TRUE(c.cover.unresolved.empty()) << c.cover.reason;
  const ExtremaResult vertices = enumerateVertices(p);
  const SquareSystem system(p.robot, p.nominal.scaling);
  std::mt19937 rng(7);
  std::vector<Eigen::VectorXd> errors;
  for (int s = 0; s < 20; ++s) {
    const Eigen::VectorXd x = test::randomPointOf(p.box, rng);
    const CableParameters q = p.box.at(p.nominal.parameters, x);
    const Eigen::VectorXd u =
        continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
    errors.push_back(system.fromScaled(u).pose - p.nominal.configuration.pose);
  }
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, alpha) << e.quantity.name;
    const int k = e.quantity.index;
    const double v = e.maximize ? vertices.extrema[k].max.value : vertices.extrema[k].min.value;
    EXPECT_GE(v, e.search.lower - 1e-12) << e.quantity.name;
    EXPECT_LE(v, e.search.upper + 1e-12) << e.quantity.name;
    for (const Eigen::VectorXd& d : errors) {
      if (e.maximize)
        EXPECT_LE(d[k], e.search.upper + 1e-12) << e.quantity.name;
      else
        EXPECT_GE(d[k], e.search.lower - 1e-12) << e.quantity.name;
    }
  }
}

TEST(Cover, WornCablesOutsideTheNominalAreCertified) {
  // E in [0.8 E, 0.9 E]: the nominal parameters are not in the box.
  expectCertifiedAndHolding(withBox(ParameterKind::E, -0.2, -0.1), 1e-5);
}

TEST(Cover, ALengthOffsetOutsideTheNominalIsCertified) {
  expectCertifiedAndHolding(withBox(ParameterKind::L0, 0.002, 0.006), 1e-5);
}

TEST(Cover, StiffCablesWithLengthErrorsAreCertifiedInThePose) {
  // CoGiRo, every L0 +-1 mm: a tube proves boxes of +-0.2 mm of every length, a pose-only cell
  // boxes of +-0.6 mm (measured by cdpr_conditioning on the +-2 mm box).
  Certification c;
  expectCertifiedAndHolding(test::problemOf("cogiro8-dyneema-L0-1mm"), 1e-9, &c);
  EXPECT_GT(c.cover.poseCells, 0);
  EXPECT_LT(c.cover.tubesTried, 200);
}

// CoGiRo with every E in [(1 - share) E, E] and every L0 +-length m: 16 parameters, where each
// cable's compliance and length move its force together.
ExtremaProblem cogiroModuliAndLengths(double share, double length) {
  ExtremaProblem p = test::problemOf("cogiro8-dyneema-L0-1mm");
  std::vector<BoxCoordinate> box;
  for (int i = 0; i < p.robot.cableCount(); ++i) {
    const double E = p.nominal.parameters.E[i], L0 = p.nominal.parameters.L0[i];
    box.push_back({ParameterKind::E, i, (1 - share) * E, E, E});
    box.push_back({ParameterKind::L0, i, L0 - length, L0 + length, L0});
  }
  p.box = ParameterBox(box, p.robot.cableCount(), p.robot.dof());
  return p;
}

// Certified and at most alpha wide, the bounds holding the pose errors at 64 random vertices and
// 20 random interior points (continuation): a box of 16 parameters has too many vertices to
// enumerate in a test.
Certification expectCertifiedAtSampledPoints(const ExtremaProblem& p, double alpha) {
  CertifyOptions options;
  options.alpha = alpha;
  const Certification c = test::certify(p, options);
  EXPECT_TRUE(c.cover.unresolved.empty()) << c.cover.reason;
  for (const CertifiedExtremum& e : c.extrema) {
    EXPECT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, alpha) << e.quantity.name;
  }
  const SquareSystem system(p.robot, p.nominal.scaling);
  std::mt19937 rng(11);
  for (int s = 0; s < 84; ++s) {
    Eigen::VectorXd x = test::randomPointOf(p.box, rng);
    if (s < 64)
      for (int j = 0; j < x.size(); ++j)
        x[j] = 2 * x[j] < p.box[j].lower + p.box[j].upper ? p.box[j].lower : p.box[j].upper;
    const CableParameters q = p.box.at(p.nominal.parameters, x);
    const Eigen::VectorXd u =
        continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
    const Eigen::VectorXd d = system.fromScaled(u).pose - p.nominal.configuration.pose;
    for (const CertifiedExtremum& e : c.extrema) {
      const int k = e.quantity.index;
      if (e.maximize)
        EXPECT_LE(d[k], e.search.upper + 1e-12) << e.quantity.name;
      else
        EXPECT_GE(d[k], e.search.lower - 1e-12) << e.quantity.name;
    }
  }
  return c;
}

TEST(Cover, StiffCablesWithModuliAndLengthsTogetherAreCertifiedInThePose) {
  // E 5 % and L0 +-1 mm: the tube fails on the box, and the cell proves its pieces (8 of them
  // with the branch predicted to second order; 36 on the tangent, 593 where the cell's curvature
  // and stiffness were preconditioned as sums, 1635 where the tube's failures chose the cuts).
  const ExtremaProblem p = test::problemOf("cogiro8-dyneema-E5-L0-1mm");
  ASSERT_EQ(p.box.size(), 16);
  const Certification c = expectCertifiedAtSampledPoints(p, 1e-9);
  EXPECT_EQ(c.cover.poseCells, static_cast<long>(c.cover.cells.size()));
  EXPECT_LT(c.cover.cells.size(), 20u);
}

TEST(Cover, TheBranchsCurvatureCertifiesTwiceTheModuliWithTheSameLengths) {
  // E 10 % and L0 +-1 mm: refused on the tangent (one cell in 4097 tries), certified in 163
  // cells with the branch predicted to second order and the cables' elastic stretch taken as
  // its polynomial (254 through the Hessians alone).
  const ExtremaProblem p = test::problemOf("cogiro8-dyneema-E10-L0-1mm");
  const Certification c = expectCertifiedAtSampledPoints(p, 1e-9);
  EXPECT_EQ(c.cover.poseCells, static_cast<long>(c.cover.cells.size()));
  EXPECT_LT(c.cover.cells.size(), 400u);
}

TEST(Cover, WideModuliWithShortLengthsAreCertifiedInThePoseToo) {
  // E 20 % and L0 +-0.1 mm, where the moduli move the forces six times as much as the lengths:
  // the pieces of the failed tube are the cell's too (4 cells with the branch predicted to second
  // order, 94 on the tangent; trying tubes on them and cutting where those failed, 64 cells of
  // which 14 tubes, in nearly three times the time).
  const Certification c = expectCertifiedAtSampledPoints(cogiroModuliAndLengths(0.2, 1e-4), 1e-9);
  EXPECT_EQ(c.cover.poseCells, static_cast<long>(c.cover.cells.size()));
  EXPECT_LT(c.cover.cells.size(), 20u);
}

TEST(Cover, SaggingStiffCablesWithLengthErrorsAreCertifiedByTubes) {
  // Aramid at 1 kg, every L0 +-0.1 mm: stiff by their strain, but at ~10 N the sag makes 86 to
  // 330 times the elastic part of each cable's flexibility along its chord. There a tube proves
  // 10 % of the box and a pose cell 1 %: the pose cell alone (as on taut stiff cables) left the
  // cover at its budget.
  Certification c;
  expectCertifiedAndHolding(withBox(ParameterKind::L0, -1e-4, 1e-4, "paper-aramid-1kg"), 1e-10, &c);
  EXPECT_EQ(c.cover.poseCells, 0);
}

TEST(Cover, APieceOfATubeIsProvenByATubeFirst) {
  // CoGiRo, every L0 within 5 % of +-1 mm: a box of lengths on taut stiff cables, which the cover
  // proves by a pose cell alone. A piece of a tube is proven by a tube first (the search's bounds
  // over a region are differences of enclosures, which a pose cell's remainder widens), a piece
  // of a pose cell by a pose cell.
  const ExtremaProblem p = test::problemOf("cogiro8-dyneema-L0-1mm");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const IntervalParameters P = parametersOf(p, p.box.centralSides<Interval>(0.05));
  const IntervalParameters Q = parametersOf(p, p.box.centralSides<Interval>(0.025));
  const Eigen::VectorXd u = continueBranch(system, system.toScaled(p.nominal.configuration),
                                           p.nominal.parameters, midpoint(P));
  const auto whole = proveBranch(system, P, u);
  ASSERT_NE(whole, nullptr);
  ASSERT_NE(dynamic_cast<const PoseProof*>(whole.get()), nullptr);
  auto tube = proveTube(system, P, u);
  ASSERT_TRUE(tube.has_value());
  const TubeProof outer(std::move(*tube));
  const auto ofTube = proveWithin(system, outer, Q);
  ASSERT_NE(ofTube, nullptr);
  EXPECT_NE(dynamic_cast<const TubeProof*>(ofTube.get()), nullptr);
  const auto ofCell = proveWithin(system, *whole, Q);
  ASSERT_NE(ofCell, nullptr);
  EXPECT_NE(dynamic_cast<const PoseProof*>(ofCell.get()), nullptr);
}

TEST(Cover, VeryThinBoxesAreCertified) {
  for (double width : {1e-6, 1e-7, 1e-8}) {
    SCOPED_TRACE(width);
    expectCertifiedAndHolding(withBox(ParameterKind::E, -width, 0.0), 1e-9);
  }
}

TEST(Cover, TheValueAtTheBestPointIsTheBranchsThere) {
  // The tension extrema of the aramid case: the reported value is what continuation (dk) gives
  // at the reported parameters, inside the proven enclosure there.
  const ExtremaProblem p = test::problemOf("paper-aramid-1kg");
  CertifyOptions options;
  options.alpha = p.alpha;
  const Certification c = test::certify(p, options, false, true);
  const SquareSystem system(p.robot, p.nominal.scaling);
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << e.quantity.name << ": " << e.reason;
    const Eigen::VectorXd x =
        Eigen::Map<const Eigen::VectorXd>(e.search.best.data(), e.search.best.size());
    const CableParameters q = p.box.at(p.nominal.parameters, x);
    const Eigen::VectorXd u =
        continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters, q);
    const double dk = quantityAt(system, e.quantity, u, q, p.nominal.configuration.pose);
    EXPECT_NEAR(e.value, dk, 1e-9 * std::abs(dk)) << e.quantity.name;
    EXPECT_TRUE(e.search.bestValue.contains(e.value)) << e.quantity.name;
  }
}

TEST(Cover, KeepsItsBudgets) {
  // The nitrile robot's lower cables up to 50 cm longer hang on their own weight: no proof holds
  // there; the cover stops at its budgets, within one tube of its time limit, and says which it
  // reached.
  const ExtremaProblem p = test::nitrileWithSaggingLowerCables();
  const SquareSystem system(p.robot, p.nominal.scaling);
  CoverOptions boxes;
  boxes.maxBoxes = 64;
  const BranchCover byBoxes = coverBranch(p, system, boxes);
  EXPECT_LE(byBoxes.tubesTried, 64);
  // The budget by its value, so that whoever reads the refusal knows what to raise.
  EXPECT_NE(byBoxes.reason.find("box budget of the cover reached, 64 tubes"), std::string::npos)
      << byBoxes.reason;
  CoverOptions time;
  time.seconds = 0.2;
  const BranchCover byTime = coverBranch(p, system, time);
  EXPECT_LT(byTime.seconds, 0.2 + 0.5);  // a tube takes milliseconds; generous for slow builds
  EXPECT_NE(byTime.reason.find("time limit"), std::string::npos) << byTime.reason;
}

TEST(Cover, ItsBudgetGrowsWithTheCellsItProves) {
  // CoGiRo, every L0 +-2 mm: 485 cells from 807 tries. A budget fixed at 600
  // refuses; one that starts at 600 and gains two tries per cell proven finishes, within what its
  // cells earned.
  const ExtremaProblem p = test::problemOf("cogiro8-dyneema-L0-2mm");
  const SquareSystem system(p.robot, p.nominal.scaling);
  CoverOptions fixed;
  fixed.maxBoxes = 600;
  fixed.triesPerCell = 0;
  const BranchCover refused = coverBranch(p, system, fixed);
  EXPECT_FALSE(refused.unresolved.empty());
  EXPECT_LE(refused.tubesTried, 600);
  EXPECT_NE(refused.reason.find("box budget of the cover reached, 600 tubes"), std::string::npos)
      << refused.reason;
  CoverOptions growing = fixed;
  growing.triesPerCell = 2;
  const BranchCover finished = coverBranch(p, system, growing);
  EXPECT_TRUE(finished.unresolved.empty()) << finished.reason;
  EXPECT_GT(finished.tubesTried, 600);
  EXPECT_LE(finished.tubesTried, 600 + 2 * static_cast<long>(finished.cells.size()));
  expectCertifiedAndHolding(p, 1e-9);
}

TEST(Cover, LinkingToTheNominalKeepsTheCoversTimeLimit) {
  // CoGiRo off the centre, E in [0.8 E, E]: the leaf holding the nominal parameters is not
  // proven, so the leaves are linked by a proven continuation from the nominal, which took
  // minutes here; it runs on the cover's clock, and the leaves it could not link stay unresolved.
  CaseDefinition c = loadCase(test::dataPath("cases/cogiro8-dyneema-E.json"));
  c.pose[0] = -0.5789473684210527;
  c.pose[1] = 0.6842105263157894;
  const ExtremaProblem p = buildProblem(c);
  const SquareSystem system(p.robot, p.nominal.scaling);
  CoverOptions options;
  options.maxBoxes = 64;
  options.seconds = 4;
  const BranchCover cover = coverBranch(p, system, options);
  EXPECT_LT(cover.seconds, 4 + 3.0);  // one proven continuation step past the limit, at most
  EXPECT_FALSE(cover.unresolved.empty());
}

TEST(Cover, ASaggingCableOffTheCentreIsCoveredWithinAMapsBudget) {
  // The nitrile robot at x = -0.3, z = -0.2, E in [0.8 E, E]: cable 3 carries 4 N and its tangent
  // turns by 20 degrees along it. Its curvature in one slope span was enclosed ~50 times too wide,
  // and 4096 tubes proved nothing; a map gives each pose 256. With the remainder inflated to
  // 1.5 |K| where a tube did not prove, 127 tubes were tried here and 31 at the nominal pose;
  // inflated to 2.5 |K|, 63 and 15.
  CaseDefinition c = loadCase(test::dataPath("cases/paper-nitrile-1kg.json"));
  const ExtremaProblem nominal = buildProblem(c);
  c.pose[0] = -0.3;
  c.pose[1] = -0.2;
  const ExtremaProblem p = buildProblem(c);
  CoverOptions options;
  options.maxBoxes = 256;
  const SquareSystem system(p.robot, p.nominal.scaling);
  const BranchCover cover = coverBranch(p, system, options);
  EXPECT_TRUE(cover.unresolved.empty()) << cover.reason;
  EXPECT_LT(cover.tubesTried, 100);
  const SquareSystem nominalSystem(nominal.robot, nominal.nominal.scaling);
  const BranchCover atNominal = coverBranch(nominal, nominalSystem, options);
  EXPECT_TRUE(atNominal.unresolved.empty()) << atNominal.reason;
  EXPECT_LT(atNominal.tubesTried, 24);
  expectCertifiedAndHolding(p, 1e-5);
}

TEST(Cover, AFailedTubePredictsThePiecesThatProve) {
  // Nitrile, every E in [0.8 E, E]: the tube on the whole box contracts by 1.8, mostly through
  // its offsets; it predicts three halvings, and each of the eight pieces they cut proves. The
  // cover then tries one tube that fails where halving one side at a time tried seven (15 for 8
  // cells), and certifies as before. The pieces start from the failed tube's residual.
  const ExtremaProblem p = test::problemOf("paper-nitrile-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const IntervalParameters whole = parametersOf(p, p.box.sides<Interval>());
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  TubeFailure failure;
  ASSERT_FALSE(proveTube(
      system, whole, continueBranch(system, u0, p.nominal.parameters, midpoint(whole)), &failure));
  int halvings = 0;
  for (int h : failure.halvings) halvings += h;
  EXPECT_EQ(halvings, 3);

  const BranchCover cover = coverBranch(p, system, CoverOptions{});
  ASSERT_TRUE(cover.unresolved.empty()) << cover.reason;
  EXPECT_EQ(cover.cells.size(), 8u);
  EXPECT_EQ(cover.tubesTried, 9);
  // Every piece proves on its own first remainder after a second enclosure of the second
  // derivatives; from the failed tube's residual, on the first.
  const RemainderHint hint{failure.residual, halvings};
  for (const SearchCell& cell : cover.cells) {
    const IntervalParameters P = parametersOf(p, cell.box);
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, midpoint(P));
    const std::optional<BranchTube> alone = proveTube(system, P, u);
    const std::optional<BranchTube> hinted = proveTube(system, P, u, nullptr, &hint);
    ASSERT_TRUE(alone && hinted);
    EXPECT_EQ(alone->enclosures, 2);
    EXPECT_EQ(hinted->enclosures, 1);
  }
  expectCertifiedAndHolding(p, 1e-5);
}

TEST(Cover, ATubeFailedOnItsSecondOrderResidualPredictsNoCut) {
  // Nitrile, every L0 +-0.02 m: the tube on the whole box fails on its remainder's own share of
  // the contraction (the second-order residual), which the offsets' rates do not describe; the
  // box is bisected as before.
  const ExtremaProblem p = test::problemOf("paper-nitrile-L0-0.02-1kg");
  const SquareSystem system(p.robot, p.nominal.scaling);
  const IntervalParameters whole = parametersOf(p, p.box.sides<Interval>());
  TubeFailure failure;
  ASSERT_FALSE(proveTube(system, whole,
                         continueBranch(system, system.toScaled(p.nominal.configuration),
                                        p.nominal.parameters, midpoint(whole)),
                         &failure));
  EXPECT_TRUE(failure.halvings.empty());
  EXPECT_GE(failure.heaviestColumn, 0);
}

}  // namespace
}  // namespace cdpr

namespace cdpr {
namespace {

TEST(Seeds, TheGradientsVertexIsTheVertexEnumerationsOnAMonotoneCase) {
  // CoGiRo, every E in [0.8 E, E]: every pose coordinate is monotone in every modulus, so the
  // vertex the gradient at the nominal points to is the enumeration's best of 256 vertices.
  const ExtremaProblem p = test::problemOf("cogiro8-dyneema-E");
  const std::vector<Target> targets = extremaTargets(p.robot, true, false);
  const std::vector<Eigen::VectorXd> seeds = gradientSeeds(p, targets);
  const ExtremaResult vertices = enumerateVertices(p);
  ASSERT_EQ(seeds.size(), targets.size());
  for (std::size_t t = 0; t < targets.size(); ++t) {
    const CoordinateExtrema& e = vertices.extrema[targets[t].quantity.index];
    const ExtremumPoint& best = targets[t].maximize ? e.max : e.min;
    EXPECT_EQ(p.box.signsAt(seeds[t]), best.vertex)
        << targets[t].quantity.name << (targets[t].maximize ? " max" : " min");
  }
}

}  // namespace
}  // namespace cdpr
