// How far from a contraction the Krawczyk matrix I - C J is over sub-boxes of a case's box, for
// the two formulations of the branch: unknowns u = (pose, forces), J = H_u, measured as the
// certifier proves it today (in every cable's frame, CableFrames); and the pose alone with every
// cable's forces eliminated (each cable's forces follow from its end point), J = the stiffness
// matrix G_X = H_X - H_F (H_cable,F)^-1 H_cable,X. Point samples on the branch (continuation), C
// the inverse at the sub-box's centre: a lower bound of what an interval enclosure of I - C J can
// reach, to choose a formulation by. Then the two proofs themselves on the sub-box around the
// centre: the tube in the cables' frames (BranchTube) and the pose-only cell (PoseCell), whether
// each proves and in how long. Last the pose cell on slices of the box, thin across the
// directions the forces change fastest in and spanning central parts of the box along the others.
// With --cover, only a cover of the whole box by parallelotope cells along all the force
// directions, cut where they fail, for each weight of the fast sides given.
//   cdpr_conditioning CASE.json [FRACTION ...]   (sub-boxes of that fraction of every side)
//   cdpr_conditioning CASE.json --cover BUDGET WEIGHT ...
//   cdpr_conditioning CASE.json --monotone FRACTION ...   (the monotone cell on central sub-boxes)
#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>

#include "certify/BranchCover.hpp"
#include "certify/CableFrames.hpp"
#include "certify/ForceDirections.hpp"
#include "certify/MonotoneCell.hpp"
#include "certify/PoseCell.hpp"
#include "certify/PoseCellForms.hpp"
#include "certify/PoseStiffness.hpp"
#include "io/CaseFile.hpp"
#include "kinematics/Continuation.hpp"
#include "problem/BuildProblem.hpp"

namespace {

using namespace cdpr;

Eigen::MatrixXd poseStiffness(const SquareSystem& system, const Eigen::VectorXd& u,
                              const CableParameters& p) {
  const int dof = system.dof(), m = 2 * system.cableCount();
  Eigen::VectorXd H;
  Eigen::MatrixXd Hu;
  system.linearize(u, p, H, Hu);
  const Eigen::MatrixXd cableX = Hu.topLeftCorner(m, dof), cableF = Hu.block(0, dof, m, m);
  return Hu.bottomLeftCorner(dof, dof) - Hu.block(m, dof, dof, m) * cableF.lu().solve(cableX);
}

double rowSumNorm(const Eigen::MatrixXd& M) { return M.cwiseAbs().rowwise().sum().maxCoeff(); }

void probe(const ExtremaProblem& p, double fraction, int samples) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  std::mt19937 rng(1);
  auto branchAt = [&](double spread, Eigen::VectorXd& u, CableParameters& q) {
    Eigen::VectorXd x(p.box.size());
    for (int j = 0; j < x.size(); ++j) {
      const double c = 0.5 * (p.box[j].lower + p.box[j].upper), h = 0.5 * spread * p.box[j].width();
      x[j] = std::uniform_real_distribution<double>(c - h, c + h)(rng);
    }
    q = p.box.at(p.nominal.parameters, x);
    u = continueBranch(system, u0, p.nominal.parameters, q);
  };
  Eigen::VectorXd uc, H;
  CableParameters qc;
  branchAt(0.0, uc, qc);
  Eigen::MatrixXd Hc;
  system.linearize(uc, qc, H, Hc);
  const Eigen::MatrixXd Cu = Hc.inverse(), Cx = poseStiffness(system, uc, qc).inverse();
  // I - C H_u in the frames: T^-1 (I - C H_u) T (the rows' rotation cancels with C's).
  const Eigen::MatrixXd T = CableFrames::at(system, uc, qc).T, Tinv = T.inverse();
  const int N = system.size(), dof = system.dof();
  double full = 0, pose = 0, fxLow = INFINITY, fxHigh = 0;
  int reached = 0;
  for (int s = 0; s < samples; ++s) {
    Eigen::VectorXd u;
    CableParameters q;
    try {
      branchAt(fraction, u, q);
    } catch (const ModelError&) {
      continue;
    }
    ++reached;
    Eigen::MatrixXd Hu;
    system.linearize(u, q, H, Hu);
    full = std::max(full, rowSumNorm(Tinv * (Eigen::MatrixXd::Identity(N, N) - Cu * Hu) * T));
    pose = std::max(
        pose, rowSumNorm(Eigen::MatrixXd::Identity(dof, dof) - Cx * poseStiffness(system, u, q)));
    for (int i = 0; i < system.cableCount(); ++i) {
      const double fx = u[dof + 2 * i] * system.scaling().force;
      fxLow = std::min(fxLow, fx);
      fxHigh = std::max(fxHigh, fx);
    }
  }
  std::printf("%-8g %12.3g %12.3g %14.3g %14.3g %6d", fraction, full, pose, fxLow, fxHigh, reached);

  const IntervalParameters P = parametersOf(p, p.box.centralSides<Interval>(fraction));
  auto timed = [](auto prove) {
    const auto started = std::chrono::steady_clock::now();
    const bool proven = prove();
    const double ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf(" %8s %7.2f", proven ? "proven" : "no", ms);
  };
  timed([&] { return proveTube(system, P, uc).has_value(); });
  TubeFailure failure;
  timed([&] { return provePoseCell(system, P, uc, &failure).has_value(); });
  std::printf(" %s\n", failure.reason.c_str());
}

// The box's central fraction `wide`, the branch at its centre and its fast directions.
struct Centred {
  Centred(const ExtremaProblem& p, double wide)
      : system(p.robot, p.nominal.scaling),
        P(parametersOf(p, p.box.centralSides<Interval>(wide))),
        u(continueBranch(system, system.toScaled(p.nominal.configuration), p.nominal.parameters,
                         midpoint(P))),
        f(forceDirections(system, P, u)) {}
  const SquareSystem system;
  const IntervalParameters P;
  const Eigen::VectorXd u;
  const ForceDirections f;
};

// What a chord frame fixed over the slice S costs a cable's Krawczyk test, against a frame that
// turns with the chord: the largest row sum of I - C D over the cables at 40 points of the slice
// (the branch by continuation), D in the centre's chord frame or in the point's own, C the
// inverse of D at the centre. Returns (fixed, turning).
std::pair<double, double> sampledContraction(const ExtremaProblem& p, const Centred& c,
                                             const std::vector<Interval>& S) {
  const ForceDirections& f = c.f;
  const int dof = c.system.dof(), n = c.system.cableCount(), m = static_cast<int>(f.V.rows());
  const double Fs = c.system.scaling().force;
  auto flexibility = [&](int i, const Eigen::VectorXd& u, const CableParameters& q,
                         const Eigen::Matrix2d* frame) {
    const Eigen::Vector2d F = u.segment(dof + 2 * i, 2) * Fs;
    const Eigen::Matrix2d Q = frame ? *frame : chordFrame(F, p.robot.weightPerLength(i), q.L0[i]);
    const Eigen::Vector2d an = Q.transpose() * F;
    return Eigen::Matrix2d(midpoint(rotatedCable(p.robot, i, Interval(an[0]), Interval(an[1]),
                                                 Interval(q.L0[i]), Interval(1.0 / q.E[i]), Q)
                                        .D));
  };
  auto rowSum = [](const Eigen::Matrix2d& A) { return A.cwiseAbs().rowwise().sum().maxCoeff(); };
  std::vector<Eigen::Matrix2d> frames, inverse;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d F = c.u.segment(dof + 2 * i, 2) * Fs;
    frames.push_back(chordFrame(F, p.robot.weightPerLength(i), f.box.centre.L0[i]));
    inverse.push_back(flexibility(i, c.u, f.box.centre, &frames[i]).inverse());
  }
  double fixed = 0, turning = 0;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0, taken = 0; k < 400 && taken < 40; ++k) {
    Eigen::VectorXd s(f.thin), d(m);
    for (int a = 0; a < f.thin; ++a) s[a] = S[a].hi * unit(rng);
    for (int a = 0; a < m; ++a) d[a] = unit(rng);
    const std::optional<CableParameters> q = f.at(s, d);
    if (!q) continue;
    ++taken;
    const Eigen::VectorXd u = continueBranch(c.system, c.u, f.box.centre, *q);
    const Eigen::Matrix2d I = Eigen::Matrix2d::Identity();
    for (int i = 0; i < n; ++i) {
      fixed = std::max(fixed, rowSum(I - inverse[i] * flexibility(i, u, *q, &frames[i])));
      turning = std::max(turning, rowSum(I - inverse[i] * flexibility(i, u, *q, nullptr)));
    }
  }
  return {fixed, turning};
}

// Slices of the box around its centre (ForceDirections): thin (the fraction `thin` of the box's
// reach) across the directions in which the cables' forces change fastest relative to their size,
// spanning the central fraction `wide` of the box along the others.
void slice(const ExtremaProblem& p, double thin, double wide) {
  const Centred c(p, wide);
  std::vector<Interval> S;
  for (int a = 0; a < c.f.thin; ++a) S.push_back(Interval(-thin, thin) * c.f.reach(a));
  const auto [fixedFrame, turningFrame] = sampledContraction(p, c, S);
  const auto started = std::chrono::steady_clock::now();
  TubeFailure failure;
  const bool proven = provePoseCell(c.system, sliceOf(c.f, S), c.u, &failure).has_value();
  const double ms =
      1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "thin %-6g across %d, wide %-5g I - C D sampled: fixed frame %8.3g, turning %8.3g %8s "
      "%7.2f %s\n",
      thin, c.f.thin, wide, fixedFrame, turningFrame, proven ? "proven" : "no", ms,
      proven ? "" : failure.reason.c_str());
}

// Whether the box's fast coordinates reach the rectangle S: the zonotope V_thin^T [-1, 1]^m
// against S by separating axes (S's own and the normals of the zonotope's generators), for one
// or two fast directions; more are assumed to meet it.
bool reaches(const ForceDirections& f, const std::vector<Interval>& S) {
  const int k = f.thin, m = static_cast<int>(f.V.rows());
  if (k > 2) return true;
  std::vector<Eigen::Vector2d> axes{Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)};
  if (k == 2)
    for (int j = 0; j < m; ++j) axes.emplace_back(-f.V(j, 1), f.V(j, 0));
  for (const Eigen::Vector2d& u : axes) {
    double zonotope = 0, centre = 0, half = 0;
    for (int j = 0; j < m; ++j)
      zonotope += std::abs(u[0] * f.V(j, 0) + (k == 2 ? u[1] * f.V(j, 1) : 0));
    for (int a = 0; a < k; ++a) {
      centre += u[a] * S[a].mid();
      half += std::abs(u[a]) * 0.5 * S[a].width();
    }
    if (centre - half > zonotope || centre + half < -zonotope) return false;
  }
  return true;
}

// A cover of the whole box by slices across the fast directions, as a cover would make it:
// slices +-`coarsest` of the box's reach first, each one that does not prove cut in two across
// every fast direction, down to +-`finest`; slices the box does not reach are skipped.
void sliceCover(const ExtremaProblem& p, double coarsest, double finest) {
  const Centred c(p, 1.0);
  const ForceDirections& f = c.f;
  const int k = f.thin;
  std::vector<std::vector<Interval>> todo;
  const int per = static_cast<int>(std::ceil(1 / coarsest - 1e-9));
  long grid = 1;
  for (int a = 0; a < k; ++a) grid *= per;
  for (long g = 0; g < grid; ++g) {
    std::vector<Interval> S;
    long rest = g;
    for (int a = 0; a < k; ++a, rest /= per) {
      const double lo = -1 + 2.0 * (rest % per) / per;
      S.push_back(Interval(lo, lo + 2.0 / per) * f.reach(a));
    }
    todo.push_back(S);
  }
  long tried = 0, proven = 0, missed = 0, skipped = 0;
  const auto started = std::chrono::steady_clock::now();
  while (!todo.empty()) {
    const std::vector<Interval> S = todo.back();
    todo.pop_back();
    if (!reaches(f, S)) {
      ++skipped;
      continue;
    }
    ++tried;
    bool ok = false;
    try {
      const ParameterCell cell = sliceOf(f, S);
      const Eigen::VectorXd u = continueBranch(c.system, c.u, f.box.centre, cell.centre);
      ok = provePoseCell(c.system, cell, u).has_value();
    } catch (const std::exception&) {
    }
    if (ok) {
      ++proven;
      continue;
    }
    if (0.5 * S[0].width() / f.reach(0) <= finest * 1.0001) {
      ++missed;
      continue;
    }
    for (int corner = 0; corner < (1 << k); ++corner) {
      std::vector<Interval> half = S;
      for (int a = 0; a < k; ++a)
        half[a] = corner >> a & 1 ? Interval(S[a].mid(), S[a].hi) : Interval(S[a].lo, S[a].mid());
      todo.push_back(half);
    }
  }
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "slice cover +-%g down to +-%g of the reach across %d: %ld tried, %ld proven, %ld "
      "not proven at the finest, %ld outside the box, %.2f s\n",
      coarsest, finest, k, tried, proven, missed, skipped, s);
}

// A cover of the whole box by parallelotope cells along the force directions V (all of them):
// cells t in T, p = p~ + perHalf V t, each one that does not prove halved along the side that
// is widest relative to the box's reach, the fast sides weighted by `fastWeight`; cells that
// miss the box along one of its sides are skipped (others that miss it are tried and fail).
// Stops after `budget` cells tried. The proven volume counts the cells whole, in the box or not.
void parallelotopeCover(const ExtremaProblem& p, double fastWeight, long budget) {
  const Centred c(p, 1.0);
  const ForceDirections& f = c.f;
  const int m = static_cast<int>(f.V.rows());
  const Eigen::MatrixXd M = f.perHalf * f.V;
  auto weight = [&](int a) { return (a < f.thin ? fastWeight : 1.0) / f.reach(a); };
  auto misses = [&](const std::vector<Interval>& T) {
    for (int j = 0; j < m; ++j) {
      Interval x(0.0);
      for (int a = 0; a < m; ++a) x += f.V(j, a) * T[a];
      if (x.lo > 1 || x.hi < -1) return true;
    }
    return false;
  };
  std::vector<std::vector<Interval>> todo;
  std::vector<Interval> whole;
  for (int a = 0; a < m; ++a) whole.push_back(Interval(-1.0, 1.0) * f.reach(a));
  todo.push_back(whole);
  long tried = 0, proven = 0, skipped = 0;
  double provenVolume = 0, smallestFast = 1, boxVolume = 1;
  for (int a = 0; a < m; ++a) boxVolume /= f.reach(a);
  const auto started = std::chrono::steady_clock::now();
  while (!todo.empty() && tried < budget) {
    const std::vector<Interval> T = todo.back();
    todo.pop_back();
    if (misses(T)) {
      ++skipped;
      continue;
    }
    ++tried;
    Eigen::VectorXd mid(m);
    std::vector<Interval> centred;
    double volume = 1;
    for (int a = 0; a < m; ++a) {
      mid[a] = T[a].mid();
      centred.push_back(T[a] - mid[a]);
      volume *= T[a].width() / (2 * f.reach(a));
    }
    bool ok = false;
    try {
      const ParameterCell cell =
          parallelotopeCell(f.box.hull, parametersAtOffsets(f.box.centre, M * mid), M, centred);
      const Eigen::VectorXd u = continueBranch(c.system, c.u, f.box.centre, cell.centre);
      ok = provePoseCell(c.system, cell, u).has_value();
    } catch (const std::exception&) {
    }
    if (ok) {
      ++proven;
      provenVolume += volume;
      continue;
    }
    int cut = 0;
    for (int a = 1; a < m; ++a)
      if (T[a].width() * weight(a) > T[cut].width() * weight(cut)) cut = a;
    if (cut < f.thin) smallestFast = std::min(smallestFast, T[cut].width() / (4 * f.reach(cut)));
    std::vector<Interval> lower = T, upper = T;
    lower[cut] = Interval(T[cut].lo, T[cut].mid());
    upper[cut] = Interval(T[cut].mid(), T[cut].hi);
    todo.push_back(upper);
    todo.push_back(lower);
  }
  const double s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf(
      "parallelotope cover, fast sides weighted %g: %ld tried, %ld proven (%.3g of the bounding "
      "volume, the box %.3g of it), %ld skipped, %zu left, finest fast half side %.3g of the "
      "reach, %.2f s\n",
      fastWeight, tried, proven, provenVolume, boxVolume, skipped, todo.size(), smallestFast, s);
}

// The monotone pose cell (MonotoneCell) on the central sub-box of each fraction: whether it
// proves, its stiffness bound, the face pieces it excluded, and how long it took.
void monotoneCells(const ExtremaProblem& p, const std::vector<double>& fractions) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  const Eigen::VectorXd u0 = system.toScaled(p.nominal.configuration);
  std::printf("%-8s %8s %10s %12s %8s  %s\n", "fraction", "proven", "[ms]", "stiffness", "pieces",
              "reason");
  for (double f : fractions) {
    const IntervalParameters P = parametersOf(p, p.box.centralSides<Interval>(f));
    const Eigen::VectorXd u = continueBranch(system, u0, p.nominal.parameters, midpoint(P));
    std::string reason;
    const auto started = std::chrono::steady_clock::now();
    const auto cell = proveMonotoneCell(system, P, u, &reason);
    const double ms =
        1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::printf("%-8g %8s %10.2f %12.4g %8ld  %s\n", f, cell ? "yes" : "no", ms,
                cell ? cell->stiffness : 0.0, cell ? cell->facePieces : 0L, reason.c_str());
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: cdpr_conditioning CASE.json [FRACTION ...] | --cover BUDGET WEIGHT ... | "
                 "--monotone FRACTION ...\n");
    return 2;
  }
  try {
    const ExtremaProblem p = buildProblem(loadCase(argv[1]));
    if (argc > 2 && std::string(argv[2]) == "--cover") {
      for (int a = 4; a < argc; ++a) parallelotopeCover(p, std::atof(argv[a]), std::atol(argv[3]));
      return 0;
    }
    if (argc > 2 && std::string(argv[2]) == "--monotone") {
      std::vector<double> fractions;
      for (int a = 3; a < argc; ++a) fractions.push_back(std::atof(argv[a]));
      monotoneCells(p, fractions);
      return 0;
    }
    std::printf("%-8s %12s %12s %14s %14s %6s %8s %7s %8s %7s\n", "fraction", "frames", "pose only",
                "min Fx [N]", "max Fx [N]", "points", "tube", "[ms]", "pose", "[ms]");
    std::vector<double> fractions;
    for (int a = 2; a < argc; ++a) fractions.push_back(std::atof(argv[a]));
    if (fractions.empty()) fractions = {1.0, 0.3, 0.1, 0.03};
    for (double f : fractions) probe(p, f, 300);
    for (double wide : {1.0, 0.5, 0.3, 0.1})
      for (double f : fractions) slice(p, f, wide);
    for (double f : fractions) sliceCover(p, 0.25, f);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cdpr_conditioning: %s\n", e.what());
    return 1;
  }
  return 0;
}
