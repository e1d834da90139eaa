// The quantities whose extrema over the uncertainty box are asked: the pose error of one
// coordinate (X_k - X_n,k [m] or [rad]) and the tension at A or at B of one cable [N].
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/SquareSystem.hpp"

namespace cdpr {

enum class QuantityKind { PoseError, TensionA, TensionB };

struct Quantity {
  QuantityKind kind = QuantityKind::PoseError;
  int index = 0;     // pose coordinate, or cable (0-based)
  std::string name;  // "x", "theta", "tension_A_1", ... (cables 1-based, as people read them)
};

// One extremum asked: the min or the max of a quantity over the box.
struct Target {
  Quantity quantity;
  bool maximize = false;
};

std::vector<Quantity> poseQuantities(const Robot& robot);
std::vector<Quantity> tensionQuantities(const Robot& robot);  // A then B of cable 1, then 2, ...
// By name; nullopt-like empty name when unknown.
Quantity quantityNamed(const Robot& robot, const std::string& name);
// The min, then the max, of each quantity in turn.
std::vector<Target> targetsOf(const std::vector<Quantity>& quantities);
// The pose errors, then (if asked) the tensions, as targetsOf orders them.
std::vector<Target> extremaTargets(const Robot& robot, bool pose, bool tensions);

// The quantity at the scaled unknowns u and parameters p, and its derivatives with respect to u
// (scaled) and to p (L0_1..L0_n, E_1..E_n, then the load's entries when p has a load) when asked.
double quantityAt(const SquareSystem& system, const Quantity& q, const Eigen::VectorXd& u,
                  const CableParameters& p, const Eigen::VectorXd& nominalPose,
                  Eigen::VectorXd* du = nullptr, Eigen::VectorXd* dp = nullptr);

}  // namespace cdpr
