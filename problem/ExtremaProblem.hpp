// The question of model.md section 4 for one robot: the nominal solution, the uncertainty box,
// and the accuracy alpha asked of the global extrema.
#pragma once

#include "kinematics/InverseKinematics.hpp"
#include "model/Robot.hpp"
#include "problem/ParameterBox.hpp"

namespace cdpr {

struct ExtremaProblem {
  Robot robot;
  NominalSolution nominal;
  ParameterBox box;
  double alpha = 1e-6;  // [m] or [rad]
};

}  // namespace cdpr
