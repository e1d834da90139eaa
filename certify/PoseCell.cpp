#include "certify/PoseCell.hpp"

#include <cmath>

#include "certify/HansenSengupta.hpp"
#include "certify/Krawczyk.hpp"
#include "certify/PoseCellForms.hpp"
#include "certify/PoseStiffness.hpp"

namespace cdpr {

IntervalVector PairForm::over(const std::vector<Interval>& d) const {
  IntervalVector total(static_cast<std::size_t>(V.rows()), Interval(0.0));
  int column = 0;
  for (std::size_t a = 0; a < along.size(); ++a)
    for (std::size_t b = a; b < along.size(); ++b, ++column) {
      const Interval& x = d[along[a]];
      const Interval weight = a == b ? 0.5 * sqr(x) : x * d[along[b]];  // both orders of a != b
      if (exactlyZero(weight)) continue;
      for (int r = 0; r < V.rows(); ++r) total[r] += V(r, column) * weight;
    }
  return total;
}

Eigen::VectorXd PairForm::at(const Eigen::VectorXd& d) const {
  Eigen::VectorXd total = Eigen::VectorXd::Zero(V.rows());
  int column = 0;
  for (std::size_t a = 0; a < along.size(); ++a)
    for (std::size_t b = a; b < along.size(); ++b, ++column) {
      const double weight = a == b ? 0.5 * d[along[a]] * d[along[a]] : d[along[a]] * d[along[b]];
      total += V.col(column) * weight;
    }
  return total;
}

std::vector<Interval> PoseCell::offsets(const IntervalParameters& Q) const {
  return coordinateOffsets(Q, coordinates, box);
}

IntervalVector PoseCell::pose(const IntervalParameters& Q) const {
  const std::vector<Interval> d = offsets(Q);
  IntervalVector x = affine(X, S, d);
  if (!curve.empty()) addTo(x, curve.over(d));
  for (std::size_t j = 0; j < x.size(); ++j) x[j] += W[j];
  return x;
}

std::vector<std::array<Interval, 2>> PoseCell::forces(const IntervalParameters& Q) const {
  const std::vector<Interval> d = offsets(Q);
  std::vector<std::array<Interval, 2>> f;
  for (const Cable& c : cables) f.push_back(axisForces(c.Q, rotatedForces(c, d, W, c.Y)));
  return f;
}

IntervalVector PoseCell::enclosure(const SquareSystem& system, const IntervalParameters& Q) const {
  const IntervalVector x = pose(Q);
  const auto f = forces(Q);
  const int dof = system.dof();
  const double Fs = system.scaling().force;
  IntervalVector U(system.size());
  for (int j = 0; j < dof; ++j) U[j] = x[j] / system.columnScale(j);
  for (std::size_t i = 0; i < f.size(); ++i) {
    U[dof + 2 * i] = f[i][0] / Fs;
    U[dof + 2 * i + 1] = f[i][1] / Fs;
  }
  return U;
}

Eigen::VectorXd PoseCell::predict(const SquareSystem& system, const CableParameters& p) const {
  const int n = static_cast<int>(cables.size()), dof = system.dof();
  Eigen::VectorXd dp(2 * n);
  for (int i = 0; i < n; ++i) {
    dp[i] = p.L0[i] - coordinates[i];
    dp[n + i] = 1.0 / p.E[i] - coordinates[n + i];
  }
  Eigen::VectorXd u(system.size());
  Eigen::VectorXd x = X + S * dp;
  if (!curve.empty()) x += curve.at(dp);
  for (int j = 0; j < dof; ++j) u[j] = x[j] / system.columnScale(j);
  for (int i = 0; i < n; ++i) {
    const Cable& c = cables[i];
    Eigen::Vector2d an = c.A + c.S * dp;
    if (!c.curve.empty()) an += c.curve.at(dp);
    u.segment(dof + 2 * i, 2) = c.Q * an / system.scaling().force;
  }
  return u;
}

bool PoseCell::uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                        const IntervalVector& U) const {
  if (uniqueIn.empty()) return false;
  const std::vector<Interval> d = offsets(q);
  IntervalVector slice = affine(X, S, d);
  if (!curve.empty()) addTo(slice, curve.over(d));
  for (int j = 0; j < system.dof(); ++j)
    if (!uniqueIn[j].contains(U[j] * system.columnScale(j) - slice[j])) return false;
  for (int j : system.positiveVariables())
    if (!certainlyPositive(U[j])) return false;
  return true;
}

std::optional<IntervalMatrix> poseSensitivity(const SquareSystem& system, const PoseCell& cell,
                                              const IntervalParameters& Q) {
  const Robot& robot = system.robot();
  const int n = system.cableCount(), dof = system.dof(), N = system.size();
  const PoseGeometry poses(robot, cell.pose(Q));
  const std::vector<Interval> d = cell.offsets(Q);
  std::vector<CableGeometry> geometry;
  std::vector<RotatedCable> rotated;
  std::vector<Eigen::Matrix2d> frames;
  for (int i = 0; i < n; ++i) {
    const PoseCell::Cable& c = cell.cables[i];
    const auto an = rotatedForces(c, d, cell.W, c.Y);
    const auto f = axisForces(c.Q, an);
    geometry.push_back(poses.cable(i, f[0], f[1]));
    rotated.push_back(rotatedCable(robot, i, an[0], an[1], Q.L0[i], 1.0 / Q.E[i], c.Q, true,
                                   rotatedForceDirection(c, d, cell.W, c.Y, an[0])));
    if (!rotated.back().valid) return std::nullopt;
    frames.push_back(cell.cables[i].Q);
  }
  const PoseStiffness s = poseStiffness(geometry, rotated, frames);
  // dX/dp: G_X Y = -G_p, preconditioned by C.
  const auto solved =
      linearKrawczyk(identityMinus(s.preconditionedGX(cell.C)), s.preconditionedGp(cell.C), cell.S);
  if (!solved) return std::nullopt;
  const IntervalMatrix& Y = *solved;
  // dF_i/dp = Q K (Q^T J dX/dp - (the cable's own rates in its columns)).
  IntervalMatrix out(N, 2 * n);
  for (int j = 0; j < dof; ++j)
    for (int k = 0; k < 2 * n; ++k) out(j, k) = Y(j, k) / system.columnScale(j);
  const double Fs = system.scaling().force;
  for (int i = 0; i < n; ++i) {
    const IntervalMatrix dF = times(frames[i], s.cables[i].forceRates(Y));
    for (int k = 0; k < 2 * n; ++k)
      for (int p = 0; p < 2; ++p) out(dof + 2 * i + p, k) = dF(p, k) / Fs;
  }
  toModulusColumns(out, Q);
  return out;
}

}  // namespace cdpr
