// What every extrema backend returns: for each pose coordinate, the smallest and largest error
// X_r,k(p) - X_n,k found over the box, and the parameters that reach them.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace cdpr {

struct ExtremumPoint {
  double value = 0;         // pose error [m] or [rad]
  Eigen::VectorXd point;    // box coordinates where it is reached
  std::vector<int> vertex;  // its sign vector when the point is a vertex of the box, else empty
  std::string note;         // what cut the search short, when it was ("3 of 100 starts run: ...")
};

struct CoordinateExtrema {
  ExtremumPoint min, max;
};

struct ExtremaResult {
  std::string backend;
  bool ok = false;
  std::string message;                     // why, when not ok
  bool limitReached = false;               // not ok because a time limit stopped it
  std::vector<CoordinateExtrema> extrema;  // one per pose coordinate, in pose order
  double seconds = 0;                      // wall time
  long evaluations = 0;                    // points of the box at which the branch was solved
};

}  // namespace cdpr
