// Case files (data/cases/NAME.json, ../shared/spec/interfaces.md): one question about one robot.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "model/Closure.hpp"
#include "model/Robot.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/UncertaintyBox.hpp"

namespace cdpr {

// One parameter's uncertainty as written in the case, resolved once the nominal is known.
struct ParameterUncertainty {
  enum class Form { Relative, Range, PlusMinus, Offset };
  ParameterKind kind = ParameterKind::E;
  int cable = 0;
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
  double alpha = 1e-6;
};

// Reads and validates a case file and the robot it names; throws InputError.
CaseDefinition loadCase(const std::string& file);
// The same for a case written inside another file (a suite): paths are relative to that file,
// messages name it and the case's field path.
class JsonNode;
CaseDefinition readCase(const JsonNode& node, const std::string& defaultName);

// The box around a nominal solution; throws InputError when a bound is not physical
// (a non-positive E or L0).
UncertaintyBox buildBox(const CaseDefinition& c, const CableParameters& nominal);

// The nominal solution (IK, or DK at the given lengths) and the box: the whole question.
// Throws ModelError when the nominal solution cannot be computed.
ExtremaProblem buildProblem(const CaseDefinition& c);

}  // namespace cdpr
