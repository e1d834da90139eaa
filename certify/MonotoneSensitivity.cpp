#include <Eigen/Dense>

#include "certify/MonotoneCell.hpp"
#include "certify/PlanarPoseState.hpp"
#include "certify/PoseCell.hpp"
#include "certify/PoseCellForms.hpp"
#include "certify/PoseStiffness.hpp"

namespace cdpr {

namespace {

// A cable's force (along, across its chord (h, v) / c) in the point frame Q: (a, n) = Q^T F. The
// chord and Q's axis nearly agree, so along enters n through their small angle only (a stiff
// cable's along-chord force may range over kilonewtons while n stays within newtons).
std::array<Interval, 2> inFrame(const CableForceBounds& f, const Eigen::Matrix2d& Q) {
  const Interval cosine = f.chordX * Q(0, 0) + f.chordZ * Q(1, 0);
  const Interval sine = f.chordZ * Q(0, 0) - f.chordX * Q(1, 0);
  return {f.along * cosine - f.across * sine, f.along * sine + f.across * cosine};
}

}  // namespace

std::optional<IntervalMatrix> monotoneSensitivity(const SquareSystem& system,
                                                  const MonotoneCell& cell,
                                                  const IntervalParameters& Q) {
  const Robot& robot = system.robot();
  const int n = system.cableCount();
  // The branch over Q lies in these poses, with the forces its equilibrium allows there.
  const IntervalVector U = cell.enclosure(system, Q);
  IntervalVector X(3);
  for (int j = 0; j < 3; ++j) X[j] = U[j] * system.columnScale(j);
  const auto state = poseState(robot, {X[0], X[1], X[2]}, Q);
  if (!state) return std::nullopt;
  const auto balanced = inEquilibrium(*state);
  if (!balanced) return std::nullopt;

  const PoseGeometry poses(robot, X);
  std::vector<CableGeometry> geometry;
  std::vector<RotatedCable> rotated;
  std::vector<Eigen::Matrix2d> frames;
  for (int i = 0; i < n; ++i) {
    const CableForceBounds& f = balanced->cables[i].forces;
    const Eigen::Vector2d mid(f.Fx.mid(), f.Fz.mid());
    frames.push_back(chordFrame(mid, robot.weightPerLength(i), Q.L0[i].mid()));
    const std::array<Interval, 2> an = inFrame(f, frames.back());
    const std::array<Interval, 2> F = axisForces(frames.back(), an);
    const Interval Fx = intersect(F[0], f.Fx), Fz = intersect(F[1], f.Fz);
    if (Fx.lo > Fx.hi || Fz.lo > Fz.hi) return std::nullopt;
    geometry.push_back(poses.cable(i, Fx, Fz));
    rotated.push_back(rotatedCable(robot, i, an[0], an[1], Q.L0[i], 1.0 / Q.E[i], frames.back()));
    if (!rotated.back().valid) return std::nullopt;
  }
  const PoseStiffness s = poseStiffness(geometry, rotated, frames);
  const Eigen::MatrixXd C = midpoint(s.GX()).inverse();
  if (!C.allFinite()) return std::nullopt;
  const Eigen::MatrixXd guess = -midpoint(s.preconditionedGp(C));
  return branchRates(system, s, frames, C, guess, Q);
}

}  // namespace cdpr
