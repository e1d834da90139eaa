#include "problem/BuildProblem.hpp"

#include "kinematics/InverseKinematics.hpp"
#include "problem/InputError.hpp"

namespace cdpr {

ParameterBox buildBox(const CaseDefinition& c, const CableParameters& nominal) {
  using Form = ParameterUncertainty::Form;
  std::vector<BoxCoordinate> params;
  for (const auto& u : c.uncertainty) {
    BoxCoordinate q;
    q.kind = u.kind;
    q.cable = u.cable;
    q.nominal = (u.kind == ParameterKind::E ? nominal.E : nominal.L0)[u.cable];
    switch (u.form) {
      case Form::Relative:
        q.lower = (1.0 + u.a) * q.nominal;
        q.upper = (1.0 + u.b) * q.nominal;
        break;
      case Form::Range:
        q.lower = u.a;
        q.upper = u.b;
        break;
      case Form::PlusMinus:
        q.lower = q.nominal - u.a;
        q.upper = q.nominal + u.a;
        break;
      case Form::Offset:
        q.lower = q.nominal + u.a;
        q.upper = q.nominal + u.b;
        break;
    }
    if (!(q.lower > 0))
      throw InputError(c.file, u.field,
                       "the lower bound of " + std::string(parameterKey(u.kind)) + " of cable " +
                           std::to_string(u.cable + 1) + " is not positive (" +
                           std::to_string(q.lower) + ")");
    if (q.lower < q.upper) params.push_back(q);  // a degenerate range is no uncertainty
  }
  return ParameterBox(params, c.robot.cableCount());
}

ExtremaProblem buildProblem(const CaseDefinition& c) {
  ExtremaProblem p;
  p.robot = c.robot;
  p.nominal = c.L0 ? solveWithGivenLengths(c.robot, c.pose, *c.L0)
                   : solveInverseKinematics(c.robot, c.pose, c.closure);
  p.box = buildBox(c, p.nominal.parameters);
  p.alpha = c.alpha;
  return p;
}

}  // namespace cdpr
