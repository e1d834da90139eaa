// How far from a contraction the Krawczyk matrix I - C J is over sub-boxes of a case's box, for
// the two formulations of the branch: unknowns u = (pose, forces), J = H_u, measured as the
// certifier proves it today (in every cable's frame, CableFrames); and the pose alone with every
// cable's forces eliminated (each cable's forces follow from its end point), J = the stiffness
// matrix G_X = H_X - H_F (H_cable,F)^-1 H_cable,X. Point samples on the branch (continuation), C
// the inverse at the sub-box's centre: a lower bound of what an interval enclosure of I - C J can
// reach, to choose a formulation by. Then the two proofs themselves on the sub-box around the
// centre: the tube in the cables' frames (BranchTube) and the pose-only cell (PoseCell), whether
// each proves and in how long.
//   cdpr_conditioning CASE.json [FRACTION ...]   (sub-boxes of that fraction of every side)
#include <Eigen/Dense>
#include <chrono>
#include <cstdio>
#include <random>

#include "certify/BranchCover.hpp"
#include "certify/CableFrames.hpp"
#include "certify/PoseCell.hpp"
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
  timed([&] { return provePoseCell(system, P, uc).has_value(); });
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: cdpr_conditioning CASE.json [FRACTION ...]\n");
    return 2;
  }
  try {
    const ExtremaProblem p = buildProblem(loadCase(argv[1]));
    std::printf("%-8s %12s %12s %14s %14s %6s %8s %7s %8s %7s\n", "fraction", "frames", "pose only",
                "min Fx [N]", "max Fx [N]", "points", "tube", "[ms]", "pose", "[ms]");
    std::vector<double> fractions;
    for (int a = 2; a < argc; ++a) fractions.push_back(std::atof(argv[a]));
    if (fractions.empty()) fractions = {1.0, 0.3, 0.1, 0.03};
    for (double f : fractions) probe(p, f, 300);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "cdpr_conditioning: %s\n", e.what());
    return 1;
  }
  return 0;
}
