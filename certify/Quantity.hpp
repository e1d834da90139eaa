// The quantities the certifier bounds on the robot's branch: the pose error of one coordinate
// (X_k - X_n,k [m] or [rad]) and the tension at A or at B of one cable [N].
#pragma once

#include <string>
#include <vector>

#include "certify/IntervalSystem.hpp"

namespace cdpr {

enum class QuantityKind { PoseError, TensionA, TensionB };

struct Quantity {
  QuantityKind kind = QuantityKind::PoseError;
  int index = 0;     // pose coordinate, or cable (0-based)
  std::string name;  // "x", "theta", "tension_A_1", ... (cables 1-based, as people read them)
};

std::vector<Quantity> poseQuantities(const Robot& robot);
std::vector<Quantity> tensionQuantities(const Robot& robot);  // A then B of cable 1, then 2, ...

// Encloses the quantity for unknowns U (scaled, SquareSystem's order) and parameters P; the pose
// error is taken from nominalPose (physical units).
Interval quantityValue(const SquareSystem& system, const Quantity& q, const IntervalVector& U,
                       const ParameterBox& P, const Eigen::VectorXd& nominalPose);

// Encloses dq/dp (parameter-vector order: L0_1..L0_n, E_1..E_n) from Y = du/dp over the same box.
std::vector<Interval> quantityGradient(const SquareSystem& system, const Quantity& q,
                                       const IntervalVector& U, const ParameterBox& P,
                                       const IntervalMatrix& Y);

}  // namespace cdpr
