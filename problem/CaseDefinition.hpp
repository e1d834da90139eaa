// One question about one robot, as a case file states it (../shared/spec/interfaces.md): the
// robot with the case's overrides, the pose, the closure or given lengths, the uncertainty as
// written (resolved into a box once the nominal solution is known) and alpha. Filled by the file
// layer (io/CaseFile.hpp); turned into an ExtremaProblem by buildProblem.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "model/Closure.hpp"
#include "model/Robot.hpp"
#include "problem/ParameterBox.hpp"

namespace cdpr {

// One parameter's uncertainty as written in the case, resolved once the nominal is known.
struct ParameterUncertainty {
  enum class Form { Relative, Range, PlusMinus, Offset };
  ParameterKind kind = ParameterKind::E;
  int cable = 0;      // or winch, or wrench component
  int component = 0;  // of a point: 0 x, 1 y, 2 z
  Form form = Form::Relative;
  double a = 0, b = 0;  // [lo, hi], or d for plus_minus
  std::string field;    // where it was written, for late errors
};

struct CaseDefinition {
  std::string file;
  std::string name;
  Robot robot;  // with the case's overrides applied
  Eigen::VectorXd pose;
  std::vector<ClosureCondition> closure;
  std::optional<std::vector<double>> L0;  // given lengths: no IK
  std::vector<ParameterUncertainty> uncertainty;
  // The region of nominal states: rest lengths (kind L0) around the nominal ones, or the ranges of
  // closure values (kind IkClosure, cable: the closure entry) of an IK family.
  std::vector<ParameterUncertainty> region;
  double alpha = 1e-6;
};

}  // namespace cdpr
