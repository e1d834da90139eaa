// The pose-only proof of the branch (PoseCell): where it proves, its enclosures hold the branch
// followed by continuation at random points of the box, its sensitivities hold du/dp there, and
// it agrees with the tube about which solution is the branch; where the slice reaches a slack
// force it refuses, naming the cable.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <random>

#include "TestData.hpp"
#include "certify/BranchCover.hpp"
#include "certify/PoseCell.hpp"
#include "certify/PoseCellForms.hpp"
#include "certify/PoseStiffness.hpp"
#include "kinematics/Continuation.hpp"

namespace cdpr {
namespace {

struct Sub {
  ExtremaProblem problem;
  std::vector<Interval> box;
  IntervalParameters P;
  Eigen::VectorXd u;  // the branch at the sub-box's centre
};

Sub subBox(const std::string& name, double fraction) {
  Sub s{test::problemOf(name), {}, {}, {}};
  s.box = s.problem.box.centralSides<Interval>(fraction);
  s.P = parametersOf(s.problem, s.box);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  s.u = continueBranch(system, system.toScaled(s.problem.nominal.configuration),
                       s.problem.nominal.parameters, midpoint(s.P));
  return s;
}

// Random points of the sub-box (and its corners first), with the branch there.
template <typename Check>
void atPointsOf(const Sub& s, const SquareSystem& system, int count, Check check) {
  std::mt19937 rng(11);
  const int dims = static_cast<int>(s.box.size());
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd x(dims);
    for (int j = 0; j < dims; ++j) {
      const Interval& side = s.box[j];
      x[j] = k < 2 ? (k == 0 ? side.lo : side.hi)
                   : std::uniform_real_distribution<double>(side.lo, side.hi)(rng);
    }
    const CableParameters q = s.problem.box.at(s.problem.nominal.parameters, x);
    const Eigen::VectorXd u = continueBranch(system, s.u, midpoint(s.P), q);
    check(q, u);
  }
}

TEST(PoseCell, ProvesAStiffLengthBoxTheTubeCannotAndHoldsTheBranch) {
  // Aramid, 100 kg, L0 +-0.01 m (the paper's Table III): the central 1 % of the box.
  const Sub s = subBox("paper-aramid-L0-0.01-100kg", 0.01);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  EXPECT_FALSE(proveTube(system, s.P, s.u).has_value());
  const auto cell = provePoseCell(system, s.P, s.u);
  ASSERT_TRUE(cell.has_value());
  const IntervalVector U = cell->enclosure(system, s.P);
  int held = 0;
  const int n = system.cableCount();
  std::vector<double> low(n, INFINITY), high(n, -INFINITY);
  atPointsOf(s, system, 40, [&](const CableParameters& q, const Eigen::VectorXd& u) {
    for (int i = 0; i < n; ++i) {
      low[i] = std::min(low[i], u[system.dof() + 2 * i]);
      high[i] = std::max(high[i], u[system.dof() + 2 * i]);
    }
    const IntervalParameters at = pointParameters(q);
    const IntervalVector Uq = cell->enclosure(system, at);
    for (int j = 0; j < system.size(); ++j) {
      EXPECT_TRUE(Uq[j].contains(u[j])) << "unknown " << j;
      EXPECT_TRUE(U[j].contains(u[j])) << "unknown " << j;
    }
    EXPECT_TRUE(cell->uniqueAt(system, at, pointBox(u)));
    ++held;
  });
  EXPECT_EQ(held, 40);
  // The forces change by ~1.7 kN per mm of length here (~190 N over these 0.2 mm): the
  // enclosure of each Fx is at most 1.5 times the range the samples reach.
  for (int i = 0; i < n; ++i) {
    const Interval Fx = U[system.dof() + 2 * i];
    EXPECT_GT(Fx.lo, 0);
    EXPECT_LT(Fx.width(), 1.5 * (high[i] - low[i])) << "cable " << i + 1;
  }
}

TEST(PoseCell, ProvesNearlyHalfOfCoGiRosTwoMillimetreLengthBox) {
  // CoGiRo, every L0 +-0.002 m: the central 45 % of every side, where the forces range over
  // 254-464 N. The equilibrium's remainder along the tangent, taken with the cables' forces on
  // the tangent's line eliminated through their own residuals, and remainders grown as the
  // linear model of each Krawczyk test predicts, prove it; with the force rates over the cell
  // and remainders grown evenly no cell past 30 % proved.
  const Sub s = subBox("cogiro8-dyneema-L0-2mm", 0.45);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  const auto cell = provePoseCell(system, s.P, s.u);
  ASSERT_TRUE(cell.has_value());
  const IntervalVector U = cell->enclosure(system, s.P);
  const int dof = system.dof();
  Eigen::VectorXd low = Eigen::VectorXd::Constant(dof, INFINITY), high = -low;
  atPointsOf(s, system, 24, [&](const CableParameters& q, const Eigen::VectorXd& u) {
    const IntervalVector Uq = cell->enclosure(system, pointParameters(q));
    for (int j = 0; j < system.size(); ++j) {
      EXPECT_TRUE(Uq[j].contains(u[j])) << "unknown " << j;
      EXPECT_TRUE(U[j].contains(u[j])) << "unknown " << j;
    }
    low = low.cwiseMin(u.head(dof));
    high = high.cwiseMax(u.head(dof));
  });
  // The pose's remainder is a small part of its motion over the cell (measured: 7 to 10 %, with
  // the true remainder, from the Newton corrections at the corners, some 30 times smaller).
  for (int j = 0; j < dof; ++j)
    EXPECT_LT(cell->W[j].width(), 0.15 * (high[j] - low[j]) * system.columnScale(j))
        << "pose coordinate " << j;
}

TEST(PoseCell, TheForceDirectionFromTheForcesAffineFormHoldsTheBranchAndIsNarrowerThanTheHulls) {
  // CoGiRo, every L0 +-0.002 m, the central 45 %: each cable's forces over the cell are
  // A + S d + T w + y in its chord frame; n / a from their hull loses that a and n move together.
  const Sub s = subBox("cogiro8-dyneema-L0-2mm", 0.45);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  const auto cell = provePoseCell(system, s.P, s.u);
  ASSERT_TRUE(cell.has_value());
  const std::vector<Interval> d = cell->offsets(s.P);
  const int n = system.cableCount(), dof = system.dof();
  std::vector<Interval> direction;
  for (int i = 0; i < n; ++i) {
    const PoseCell::Cable& c = cell->cables[i];
    const auto an = rotatedForces(c, d, cell->W, c.Y);
    direction.push_back(rotatedForceDirection(c, d, cell->W, c.Y, an[0]));
    const Interval hull = an[1] / an[0];
    EXPECT_TRUE(hull.contains(direction[i])) << "cable " << i + 1;
    EXPECT_LT(direction[i].width(), 0.9 * hull.width()) << "cable " << i + 1;
  }
  atPointsOf(s, system, 24, [&](const CableParameters&, const Eigen::VectorXd& u) {
    const double Fs = system.scaling().force;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector2d F(u[dof + 2 * i] * Fs, u[dof + 2 * i + 1] * Fs);
      const Eigen::Vector2d an = cell->cables[i].Q.transpose() * F;
      EXPECT_TRUE(direction[i].contains(an[1] / an[0])) << "cable " << i + 1;
    }
  });
  // Forces whose hull does not keep a positive along-chord component give no direction.
  PoseCell::Cable c = cell->cables[0];
  const auto an = rotatedForces(c, d, cell->W, c.Y);
  EXPECT_FALSE(rotatedForceDirection(c, d, cell->W, c.Y, Interval(-1.0, an[0].hi)).isFinite());
}

TEST(PoseCell, EachCablesProvenRemainderHoldsTheBranch) {
  // CoGiRo, every L0 +-0.002 m, the central 45 %: the branch at points of the cell lies in the
  // pose's remainder W about the tangent, and each cable's forces in their proven remainder Y
  // about A + S d + T w (the rows of its test solved one after the other, the across-chord one
  // first).
  const Sub s = subBox("cogiro8-dyneema-L0-2mm", 0.45);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  const auto cell = provePoseCell(system, s.P, s.u);
  ASSERT_TRUE(cell.has_value());
  const int n = system.cableCount(), dof = system.dof();
  const double Fs = system.scaling().force;
  int held = 0;
  atPointsOf(s, system, 24, [&](const CableParameters& q, const Eigen::VectorXd& u) {
    const std::vector<Interval> d = cell->offsets(pointParameters(q));
    Eigen::VectorXd dp(static_cast<int>(d.size()));
    for (int k = 0; k < dp.size(); ++k) dp[k] = d[k].mid();
    Eigen::VectorXd w(dof);
    for (int j = 0; j < dof; ++j) w[j] = u[j] * system.columnScale(j) - cell->X[j];
    w -= cell->S * dp;
    for (int j = 0; j < dof; ++j) EXPECT_TRUE(cell->W[j].contains(w[j])) << "pose coordinate " << j;
    for (int i = 0; i < n; ++i) {
      const PoseCell::Cable& c = cell->cables[i];
      const Eigen::Vector2d F(u[dof + 2 * i] * Fs, u[dof + 2 * i + 1] * Fs);
      const Eigen::Vector2d y = c.Q.transpose() * F - c.A - c.S * dp - c.T * w;
      for (int p = 0; p < 2; ++p) {
        const double slack = 1e-9 * (1 + std::abs(y[p]));
        EXPECT_LE(c.Y[p].lo, y[p] + slack) << "cable " << i + 1 << ", component " << p;
        EXPECT_GE(c.Y[p].hi, y[p] - slack) << "cable " << i + 1 << ", component " << p;
      }
    }
    ++held;
  });
  EXPECT_EQ(held, 24);
}

// The L0 side along which the branch turns cable i's force most relative to its chord frame at
// the sub-box's centre, by central differences of the branch (continuation), every L0 side of
// the same width.
int sideTurningMost(const Sub& s, const SquareSystem& system, int i) {
  const CableParameters centre = midpoint(s.P);
  const int dof = system.dof();
  const double Fs = system.scaling().force;
  auto forces = [&](const Eigen::VectorXd& u) {
    return Eigen::Vector2d(u[dof + 2 * i] * Fs, u[dof + 2 * i + 1] * Fs);
  };
  const Eigen::Vector2d F0 = forces(s.u);
  const double w = s.problem.robot.weightPerLength(i);
  const double slope = (F0[1] - 0.5 * w * centre.L0[i]) / F0[0];
  const Eigen::Vector2d along = Eigen::Vector2d(1, slope).normalized();
  const Eigen::Vector2d across(-along[1], along[0]);
  auto direction = [&](const Eigen::VectorXd& u) {
    return forces(u).dot(across) / forces(u).dot(along);
  };
  int best = -1;
  double most = 0;
  const double h = 1e-5;
  for (int k = 0; k < static_cast<int>(centre.L0.size()); ++k) {
    CableParameters up = centre, down = centre;
    up.L0[k] += h;
    down.L0[k] -= h;
    const double turn = std::abs(direction(continueBranch(system, s.u, centre, up)) -
                                 direction(continueBranch(system, s.u, centre, down)));
    if (turn > most) {
      most = turn;
      best = k;
    }
  }
  return best;
}

int failedCable(const TubeFailure& failure) {
  const std::string key = "cable ";
  const std::size_t at = failure.reason.find(key);
  return at == std::string::npos ? -1 : std::stoi(failure.reason.substr(at + key.size())) - 1;
}

TEST(PoseCell, ACellWhoseCablesFailOnTheTangentsLineAsksForSeveralHalvings) {
  // CoGiRo, every L0 +-0.002 m: on the whole box the cables' tests fail on the tangent's line
  // already (the cover's boxes failed so down to a thousandth of its volume); the cell asks for
  // two halvings at once, the first along the side that turns the failed cable's force most in
  // its chord frame.
  const Sub whole = subBox("cogiro8-dyneema-L0-2mm", 1.0);
  const SquareSystem system(whole.problem.robot, whole.problem.nominal.scaling);
  TubeFailure failure;
  EXPECT_FALSE(provePoseCell(system, whole.P, whole.u, &failure).has_value());
  EXPECT_EQ(failure.widestHalvings, 2) << failure.reason;
  EXPECT_NE(failure.reason.find("are not proven on the box"), std::string::npos) << failure.reason;
  ASSERT_GE(failedCable(failure), 0) << failure.reason;
  EXPECT_EQ(failure.heaviestColumn, sideTurningMost(whole, system, failedCable(failure)));
  // On the central 55 % the line holds and the cables fail over the pose's remainder: one
  // bisection, along that cable's side.
  const Sub wider = subBox("cogiro8-dyneema-L0-2mm", 0.55);
  TubeFailure later;
  EXPECT_FALSE(provePoseCell(system, wider.P, wider.u, &later).has_value());
  EXPECT_EQ(later.widestHalvings, 0) << later.reason;
  ASSERT_GE(failedCable(later), 0) << later.reason;
  EXPECT_EQ(later.heaviestColumn, sideTurningMost(wider, system, failedCable(later)));
}

TEST(PoseCell, SecondDerivativesAlongTheCellsDirectionsAreTheHessiansContracted) {
  // The geometry's second derivatives along pairs of directions, from duals seeded along them,
  // against the Hessians in (X, Fx, Fz) contracted with the same directions: the same exact
  // values, so the enclosures meet at a point pose and over a box of poses. There the seeded
  // ones are narrower in all (a pair's width was 0.21 to 1.24 times the other's, median 0.76:
  // the products with the directions are taken before the intervals widen).
  double seededWidth = 0, contractedWidth = 0;
  for (const std::string name : {"cogiro8-dyneema-L0-2mm", "paper-aramid-L0-0.01-100kg"}) {
    const ExtremaProblem problem = test::problemOf(name);
    const int dof = problem.robot.dof(), m = PoseGeometry::maxDirections(dof);
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    Eigen::MatrixXd S(dof, m), rates(2, m);
    for (int a = 0; a < m; ++a) {
      for (int j = 0; j < dof; ++j) S(j, a) = 0.01 * unit(rng);
      rates(0, a) = 50 * unit(rng);
      rates(1, a) = 5 * unit(rng);
    }
    const Eigen::VectorXd X = problem.nominal.configuration.pose;
    for (double half : {0.0, 1e-3}) {
      IntervalVector box;
      for (int j = 0; j < dof; ++j) box.push_back(Interval(X[j] - half, X[j] + half));
      const PoseGeometry seeded(problem.robot, box, S), unitSeeds(problem.robot, box, true);
      const Interval Fx(300, 300 + 400 * half), Fz(-120, -120 + 400 * half);
      for (int i = 0; i < problem.robot.cableCount(); ++i) {
        const auto along = seeded.pairDerivatives(i, Fx, Fz, rates);
        const std::vector<IntervalMatrix> H = unitSeeds.hessians(i, Fx, Fz);
        ASSERT_EQ(along.size(), H.size());
        for (std::size_t o = 0; o < H.size(); ++o) {
          const std::vector<Interval> contracted = pairSecondDerivatives(
              H[o], pointMatrix(S), pointMatrix(o < 2 ? Eigen::MatrixXd(2, 0) : rates));
          ASSERT_EQ(along[o].size(), contracted.size());
          for (std::size_t ab = 0; ab < contracted.size(); ++ab) {
            const Interval &x = along[o][ab], &y = contracted[ab];
            EXPECT_LE(std::max(x.lo, y.lo), std::min(x.hi, y.hi))
                << name << " cable " << i << " output " << o << " pair " << ab;
            const double scale = 1e-12 * (1 + y.magnitude());
            EXPECT_LE(x.width(), 1.3 * y.width() + scale) << name << " output " << o;
            seededWidth += x.width();
            contractedWidth += y.width();
          }
        }
      }
    }
  }
  EXPECT_LT(seededWidth, 0.9 * contractedWidth);
}

TEST(PoseCell, WithModuliAndLengthsThePoseIsPredictedToSecondOrderFromTheBranchsOwnCurvature) {
  // CoGiRo, E in [0.95 E, E] with every L0 +-1 mm (16 parameters), the central half: the cell's
  // second derivatives are the branch's (central differences of the branch followed by
  // continuation), and its prediction X~ + S d + X''(d) is far closer to the branch than the
  // tangent, so that its remainder holds the third order alone.
  const Sub s = subBox("cogiro8-dyneema-E5-L0-1mm", 0.5);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  const auto cell = provePoseCell(system, s.P, s.u);
  ASSERT_TRUE(cell.has_value());
  const int n = system.cableCount(), dof = system.dof();
  ASSERT_EQ(cell->curve.along.size(), static_cast<std::size_t>(2 * n));
  const CableParameters centre = midpoint(s.P);
  auto poseAt = [&](const Eigen::VectorXd& dv) {
    const CableParameters q = parametersAtOffsets(centre, dv);
    return system.fromScaled(continueBranch(system, s.u, centre, q)).pose;
  };
  // A length's and a compliance's own pairs, two lengths, two compliances, and a cable's length
  // with its own compliance and with another cable's.
  const std::vector<std::pair<int, int>> pairs{{0, 0},     {n + 2, n + 2}, {1, 5},
                                               {n, n + 3}, {2, n + 2},     {6, n + 1}};
  const std::vector<int>& along = cell->curve.along;
  for (const auto& [k, l] : pairs) {
    const auto a = std::find(along.begin(), along.end(), k) - along.begin();
    const auto b = std::find(along.begin(), along.end(), l) - along.begin();
    const Eigen::VectorXd curved =
        cell->curve.V.col(static_cast<int>(pairColumn(a, b, along.size())));
    auto step = [&](int coordinate) {
      return coordinate < n ? 1e-4 : 0.01 * cell->coordinates[coordinate];
    };
    Eigen::VectorXd ek = Eigen::VectorXd::Zero(2 * n), el = ek;
    ek[k] = step(k);
    el[l] = step(l);
    const Eigen::VectorXd differences =
        k == l ? Eigen::VectorXd((poseAt(ek) - 2 * poseAt(0 * ek) + poseAt(-ek)) / (ek[k] * ek[k]))
               : Eigen::VectorXd(
                     (poseAt(ek + el) - poseAt(ek - el) - poseAt(el - ek) + poseAt(-ek - el)) /
                     (4 * ek[k] * el[l]));
    // Measured: 6e-6 to 3.4e-4 relative, the differences' own truncation.
    EXPECT_LT((curved - differences).norm(), 1e-3 * differences.norm())
        << "pair " << k << ", " << l;
  }
  // The remainder against the second-order term's reach over the cell, and the prediction's
  // error against the tangent's at random points.
  const IntervalVector reach = cell->curve.over(cell->offsets(s.P));
  double worstRatio = 0;
  atPointsOf(s, system, 12, [&](const CableParameters& q, const Eigen::VectorXd& u) {
    const Eigen::VectorXd predicted = cell->predict(system, q);
    Eigen::VectorXd tangent = cell->X, dv(2 * n);
    const std::vector<double> at = coordinatesOf(q);
    for (int c = 0; c < 2 * n; ++c) dv[c] = at[c] - cell->coordinates[c];
    tangent += cell->S * dv;
    double curveError = 0, tangentError = 0;
    for (int j = 0; j < dof; ++j) {
      const double x = u[j] * system.columnScale(j);
      curveError = std::max(curveError, std::abs(x - predicted[j] * system.columnScale(j)));
      tangentError = std::max(tangentError, std::abs(x - tangent[j]));
    }
    worstRatio = std::max(worstRatio, curveError / tangentError);
  });
  // Measured: the prediction's error at most 0.7 % of the tangent's; the remainder 28 to 32 % of
  // the second-order term's reach.
  EXPECT_LT(worstRatio, 0.02);
  for (int j = 0; j < dof; ++j)
    EXPECT_LT(cell->W[j].width(), 0.4 * reach[j].width()) << "pose coordinate " << j;
}

TEST(PoseCell, SensitivitiesHoldTheBranchsDerivativesAndTheTubeAgrees) {
  // CoGiRo with E of every cable in [0.8 E, E]: the central 10 % (8 parameters, 6 pose unknowns).
  const Sub s = subBox("cogiro8-dyneema-E", 0.1);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  const auto cell = provePoseCell(system, s.P, s.u);
  ASSERT_TRUE(cell.has_value());
  const auto Y = poseSensitivity(system, *cell, s.P);
  ASSERT_TRUE(Y.has_value());
  atPointsOf(s, system, 12, [&](const CableParameters& q, const Eigen::VectorXd& u) {
    Eigen::VectorXd H;
    Eigen::MatrixXd Hu, Hp;
    system.linearize(u, q, H, Hu, &Hp);
    const Eigen::MatrixXd dudp = -Hu.lu().solve(Hp);
    for (int r = 0; r < system.size(); ++r)
      for (int c = 0; c < parameterColumns(q); ++c) {
        if (Y->operator()(r, c).isPoint()) continue;  // a parameter outside the box
        const double tolerance = 1e-9 * (1 + std::abs(dudp(r, c)));
        EXPECT_LE(Y->operator()(r, c).lo, dudp(r, c) + tolerance) << r << ", " << c;
        EXPECT_GE(Y->operator()(r, c).hi, dudp(r, c) - tolerance) << r << ", " << c;
      }
    for (int j = 0; j < system.size(); ++j)
      EXPECT_TRUE(cell->enclosure(system, pointParameters(q))[j].contains(u[j]));
  });
  // Both proofs hold the same solution: the tube's enclosure at the centre lies where the
  // cell's pose is unique.
  const auto tube = proveTube(system, s.P, s.u);
  ASSERT_TRUE(tube.has_value());
  const IntervalParameters centre = pointParameters(midpoint(s.P));
  EXPECT_TRUE(cell->uniqueAt(system, centre, tube->enclosure(centre)));
}

TEST(PoseCell, RefusesWhereTheSliceTakesACableSlackAndNamesIt) {
  // The whole aramid +-0.01 m box: the tangent takes the lower cables from ~2000 N to below 0.
  const Sub s = subBox("paper-aramid-L0-0.01-100kg", 1.0);
  const SquareSystem system(s.problem.robot, s.problem.nominal.scaling);
  TubeFailure failure;
  EXPECT_FALSE(provePoseCell(system, s.P, s.u, &failure).has_value());
  EXPECT_GE(failure.cable, 0);
  EXPECT_NE(failure.reason.find("cable " + std::to_string(failure.cable + 1)), std::string::npos)
      << failure.reason;
  // The corner where the tangent puts that cable's Fx lowest, for the cover to look at the
  // branch there: a corner of the box.
  const int n = system.cableCount();
  ASSERT_EQ(static_cast<int>(failure.lowestCorner.L0.size()), n);
  for (int i = 0; i < n; ++i) {
    const Interval& side = s.P.L0[i];
    EXPECT_TRUE(std::abs(failure.lowestCorner.L0[i] - side.lo) < 1e-12 ||
                std::abs(failure.lowestCorner.L0[i] - side.hi) < 1e-12)
        << "cable " << i + 1;
  }
}

TEST(PoseCell, AFailedTestGrowsItsRemainderAsItsLinearModelPredicts) {
  // A stiff cable's test: its along-chord image takes 3 times the across-chord remainder, which
  // grown evenly would decide it. From K = fixed + E R the next remainder is
  // 1.25 (I - |E|)^-1 |fixed|: here (1.25 * 34 / 23, 1.25 * 11 / 69), solved by hand.
  const IntervalVector fixed{Interval(-1.0, 1.0), Interval(-0.1, 0.1)};
  IntervalMatrix E(2, 2);
  E(0, 0) = Interval(0.0);
  E(0, 1) = Interval(-3.0, 3.0);
  E(1, 0) = Interval(-0.01, 0.01);
  E(1, 1) = Interval(-0.28, 0.28);
  const IntervalVector R{Interval(-0.5, 0.5), Interval(-0.5, 0.5)};
  IntervalVector K(2);
  for (int p = 0; p < 2; ++p) K[p] = fixed[p] + E(p, 0) * R[0] + E(p, 1) * R[1];
  const IntervalVector next = inflated(K, R, fixed, E);
  EXPECT_NEAR(next[0].hi, 1.25 * 34.0 / 23.0, 1e-12);
  EXPECT_NEAR(next[1].hi, 1.25 * 11.0 / 69.0, 1e-12);
  EXPECT_EQ(next[0].lo, -next[0].hi);
  // That remainder's image lies inside it.
  for (int p = 0; p < 2; ++p) {
    const Interval image = fixed[p] + E(p, 0) * next[0] + E(p, 1) * next[1];
    EXPECT_TRUE(next[p].containsInInterior(image)) << p;
  }
  // Where the magnitudes do not contract (spectral radius of |E| above 1), the sides grow
  // evenly: max(1.5 |K|, 2 |R|).
  E(0, 0) = E(1, 1) = Interval(-0.5, 0.5);
  E(0, 1) = Interval(-2.0, 2.0);
  E(1, 0) = Interval(-1.0, 1.0);
  for (int p = 0; p < 2; ++p) K[p] = fixed[p] + E(p, 0) * R[0] + E(p, 1) * R[1];
  const IntervalVector even = inflated(K, R, fixed, E);
  for (int p = 0; p < 2; ++p)
    EXPECT_DOUBLE_EQ(even[p].hi, std::max(1.5 * K[p].magnitude(), 2 * R[p].magnitude())) << p;
}

}  // namespace
}  // namespace cdpr
