#include "model/Robot.hpp"

#include <cmath>

namespace cdpr {

double CableProperties::area() const { return M_PI * diameter * diameter / 4.0; }

double Robot::externalWrenchComponent(int k) const {
  if (kind == RobotKind::Planar)
    return k == 0 ? externalForce.x() : k == 1 ? externalForce.z() : externalMoment.y();
  return k < 3 ? externalForce[k] : externalMoment[k - 3];
}

double Robot::characteristicLength() const {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const auto& a : winches) centroid += a;
  centroid /= static_cast<double>(winches.size());
  double sum = 0;
  for (const auto& a : winches) sum += (a - centroid).norm();
  const double mean = sum / static_cast<double>(winches.size());
  return mean > 0 ? mean : 1.0;
}

const std::vector<std::string>& poseCoordinateNames(RobotKind kind) {
  static const std::vector<std::string> planar{"x", "z", "theta"};
  static const std::vector<std::string> spatial{"x", "y", "z", "roll", "pitch", "yaw"};
  return kind == RobotKind::Planar ? planar : spatial;
}

}  // namespace cdpr
