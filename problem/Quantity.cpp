#include "problem/Quantity.hpp"

#include <cmath>

#include "model/CableTerms.hpp"

namespace cdpr {

std::vector<Quantity> poseQuantities(const Robot& robot) {
  std::vector<Quantity> q;
  const auto& names = poseCoordinateNames(robot.kind);
  for (int k = 0; k < static_cast<int>(names.size()); ++k)
    q.push_back({QuantityKind::PoseError, k, names[k]});
  return q;
}

std::vector<Quantity> tensionQuantities(const Robot& robot) {
  std::vector<Quantity> q;
  for (int i = 0; i < robot.cableCount(); ++i) {
    q.push_back({QuantityKind::TensionA, i, "tension_A_" + std::to_string(i + 1)});
    q.push_back({QuantityKind::TensionB, i, "tension_B_" + std::to_string(i + 1)});
  }
  return q;
}

Quantity quantityNamed(const Robot& robot, const std::string& name) {
  for (const auto& list : {poseQuantities(robot), tensionQuantities(robot)})
    for (const Quantity& q : list)
      if (q.name == name) return q;
  return {QuantityKind::PoseError, -1, ""};
}

std::vector<Target> targetsOf(const std::vector<Quantity>& quantities) {
  std::vector<Target> targets;
  for (const Quantity& q : quantities)
    for (bool maximize : {false, true}) targets.push_back({q, maximize});
  return targets;
}

std::vector<Target> extremaTargets(const Robot& robot, bool pose, bool tensions) {
  std::vector<Quantity> quantities;
  if (pose) quantities = poseQuantities(robot);
  if (tensions)
    for (const Quantity& q : tensionQuantities(robot)) quantities.push_back(q);
  return targetsOf(quantities);
}

double quantityAt(const SquareSystem& system, const Quantity& q, const Eigen::VectorXd& u,
                  const CableParameters& p, const Eigen::VectorXd& nominalPose, Eigen::VectorXd* du,
                  Eigen::VectorXd* dp) {
  const int N = system.size();
  if (du) *du = Eigen::VectorXd::Zero(N);
  if (dp) *dp = Eigen::VectorXd::Zero(parameterColumns(p));
  if (q.kind == QuantityKind::PoseError) {
    const double scale = system.columnScale(q.index);
    if (du) (*du)[q.index] = scale;
    return u[q.index] * scale - nominalPose[q.index];
  }
  // T = sqrt(Fx^2 + Fv^2), Fv = Fz at B, Fz - w L0 at A (w = mu g).
  const int i = q.index, cx = system.dof() + 2 * i;
  const double Fs = system.scaling().force, w = weightPerLength(system.robot(), i, p);
  const double Fx = u[cx] * Fs, Fz = u[cx + 1] * Fs;
  const bool atA = q.kind == QuantityKind::TensionA;
  const double Fv = atA ? Fz - w * p.L0[i] : Fz;
  const double T = std::hypot(Fx, Fv);
  if (du) {
    (*du)[cx] = Fx / T * Fs;
    (*du)[cx + 1] = Fv / T * Fs;
  }
  if (dp && atA) {
    (*dp)[i] = -w * Fv / T;
    const int density = densityColumn(p, i);
    if (density >= 0) (*dp)[density] = -system.robot().gravity * p.L0[i] * Fv / T;
  }
  return T;
}

}  // namespace cdpr
