// The poses of a map (interfaces.md, `cdprbound map`): a grid over some of the robot's pose
// coordinates, the others fixed at the case's values. Poses are numbered with the first axis
// fastest; the IK walks them in a serpentine (each pose next to the one before it), so that every
// pose's IK starts from a neighbour's.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/Robot.hpp"

namespace cdpr {

struct GridAxis {
  std::string name;             // a pose coordinate's ("x", "z", "theta", "roll", ...)
  int coordinate = 0;           // its index in the pose vector
  double lower = 0, upper = 0;  // [m] or [rad]
  int count = 1;                // points, the bounds included
  double at(int i) const;
};

class MapGrid {
 public:
  MapGrid() = default;
  MapGrid(std::vector<GridAxis> axes, Eigen::VectorXd fixedPose);

  const std::vector<GridAxis>& axes() const { return axes_; }
  int size() const;
  // The grid indices of pose k (first axis fastest), and the pose itself.
  std::vector<int> indices(int k) const;
  Eigen::VectorXd pose(int k) const;
  // Every pose once, each next to the one before it on the grid.
  std::vector<int> walk() const;

 private:
  std::vector<GridAxis> axes_;
  Eigen::VectorXd fixedPose_;
};

// "x=LO:HI:N,z=LO:HI:N" over the robot's pose coordinates; the case's pose gives the rest.
// Throws InputError naming --grid and the axis.
MapGrid parseGrid(const std::string& text, const Robot& robot, const Eigen::VectorXd& casePose);

}  // namespace cdpr
