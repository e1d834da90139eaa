// A cable-driven parallel robot: constant data only (the "Model" of a Model/Data split).
//
// Frames: the world frame has z up; a planar robot lies in the world (x, z) plane and stores its
// points with y = 0. Platform points are given in the platform frame, whose origin is the pose
// position P; see Pose.hpp for the orientation conventions. Units SI throughout.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace cdpr {

enum class RobotKind { Planar, Spatial };

struct CableProperties {
  double diameter = 0;       // [m]
  double linearDensity = 0;  // mu [kg/m]
  double youngModulus = 0;   // E [Pa]
  // What the winch and the cable allow [N]: reported against the certified tensions, never a
  // constraint of the model.
  double tensionMin = 0, tensionMax = std::numeric_limits<double>::infinity();

  double area() const;                                        // A0 = pi d^2 / 4 [m^2]
  double stiffness() const { return youngModulus * area(); }  // EA [N]
};

struct Robot {
  RobotKind kind = RobotKind::Planar;
  std::vector<Eigen::Vector3d> winches;                    // A_i, world frame [m]
  std::vector<Eigen::Vector3d> attachments;                // b_i, platform frame [m]
  Eigen::Vector3d centerOfMass = Eigen::Vector3d::Zero();  // g_m, platform frame [m]
  double mass = 0;                                         // [kg]
  double gravity = 9.81;                                   // [m/s^2]
  std::vector<CableProperties> cables;                     // one per cable
  // Constant external wrench applied at the centre of mass, world frame [N], [N m].
  Eigen::Vector3d externalForce = Eigen::Vector3d::Zero();
  Eigen::Vector3d externalMoment = Eigen::Vector3d::Zero();

  int cableCount() const { return static_cast<int>(winches.size()); }
  int dof() const { return kind == RobotKind::Planar ? 3 : 6; }
  // Position coordinates of the pose (the rest are angles); also the coordinates of a point and
  // the force components of a wrench: planar (x, z), spatial (x, y, z).
  int positionCount() const { return kind == RobotKind::Planar ? 2 : 3; }
  int redundancy() const { return cableCount() - dof(); }
  // Component k of the external wrench, in the order of CableTerms::wrench (planar: Fx, Fz, My;
  // spatial: Fx, Fy, Fz, Mx, My, Mz) [N], [N m].
  double externalWrenchComponent(int k) const;
  // Weight per metre w = mu g of cable i [N/m].
  double weightPerLength(int i) const { return cables[i].linearDensity * gravity; }
  // Characteristic length [m]: the mean distance of the winches from their centroid.
  double characteristicLength() const;
};

// Names of the pose coordinates, in the order of the pose vector.
const std::vector<std::string>& poseCoordinateNames(RobotKind kind);

}  // namespace cdpr
