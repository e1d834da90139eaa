#include "problem/BuildProblem.hpp"

#include <algorithm>
#include <cmath>

#include "kinematics/InverseKinematics.hpp"
#include "model/IrvineCable.hpp"
#include "model/ModelError.hpp"
#include "problem/InputError.hpp"

namespace cdpr {

namespace {

double nominalValue(const CaseDefinition& c, const CableParameters& nominal,
                    const ParameterUncertainty& u) {
  switch (u.kind) {
    case ParameterKind::E:
      return nominal.E[u.cable];
    case ParameterKind::L0:
      return nominal.L0[u.cable];
    case ParameterKind::PlatformMass:
      return c.robot.mass;
    case ParameterKind::ExternalWrench:
      return c.robot.externalWrenchComponent(u.cable);
    case ParameterKind::Winches:
      return c.robot.winches[u.cable][u.component];
    case ParameterKind::Attachments:
      return c.robot.attachments[u.cable][u.component];
    case ParameterKind::CenterOfMass:
      return c.robot.centerOfMass[u.component];
    case ParameterKind::LinearDensity:
      return c.robot.cables[u.cable].linearDensity;
    case ParameterKind::IkClosure:
      return c.closure[u.cable].value;
  }
  return 0;
}

// "L0 of cable 2", "the platform mass", "component 3 of the external wrench", "z of winch 2": for
// messages.
std::string coordinateName(const ParameterUncertainty& u) {
  const std::string axis(1, "xyz"[u.component]);
  if (u.kind == ParameterKind::Winches) return axis + " of winch " + std::to_string(u.cable + 1);
  if (u.kind == ParameterKind::Attachments)
    return axis + " of attachment " + std::to_string(u.cable + 1);
  if (u.kind == ParameterKind::CenterOfMass) return axis + " of the centre of mass";
  if (u.kind == ParameterKind::PlatformMass) return "the platform mass";
  if (u.kind == ParameterKind::IkClosure) return "closure entry " + std::to_string(u.cable + 1);
  if (u.kind == ParameterKind::ExternalWrench)
    return "component " + std::to_string(u.cable + 1) + " of the external wrench";
  return std::string(parameterKey(u.kind)) + " of cable " + std::to_string(u.cable + 1);
}

}  // namespace

ParameterBox buildBox(const CaseDefinition& c, const CableParameters& nominal,
                      std::shared_ptr<const ClosureFamily> family) {
  using Form = ParameterUncertainty::Form;
  std::vector<BoxCoordinate> params;
  int familyEntries = 0;
  auto add = [&](const ParameterUncertainty& u, bool region) {
    BoxCoordinate q;
    q.region = region;
    q.kind = u.kind;
    q.cable = u.cable;
    if (u.kind == ParameterKind::IkClosure) {
      if (!family || u.a >= u.b) return;  // a fixed value varies nothing
      q.cable = familyEntries++;
    }
    q.component = u.component;
    q.nominal = nominalValue(c, nominal, u);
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
    // Lengths, moduli and densities are positive, a mass is not negative, a wrench or a point's
    // coordinate is any finite number.
    const bool signed_ = u.kind == ParameterKind::ExternalWrench || isPointCoordinate(u.kind) ||
                         u.kind == ParameterKind::IkClosure;
    const bool lowerOk = u.kind == ParameterKind::PlatformMass ? q.lower >= 0 : q.lower > 0;
    if (!signed_ && !lowerOk)
      throw InputError(c.file, u.field,
                       "the lower bound of " + coordinateName(u) + " is " +
                           (u.kind == ParameterKind::PlatformMass ? "negative" : "not positive") +
                           " (" + messageNumber(q.lower) + ")");
    if (!std::isfinite(q.upper) || !std::isfinite(q.lower))
      throw InputError(c.file, u.field,
                       std::string(std::isfinite(q.lower) ? "the upper" : "the lower") +
                           " bound of " + coordinateName(u) + " is not a finite number");
    if (u.kind == ParameterKind::E && !(acceptedModulus(q.lower) && acceptedModulus(q.upper)))
      throw InputError(c.file, u.field,
                       "cable " + std::to_string(u.cable + 1) + ": " +
                           modulusProblem(acceptedModulus(q.lower) ? q.upper : q.lower));
    if (q.lower < q.upper) params.push_back(q);  // a degenerate range is no uncertainty
  };
  for (const auto& u : c.uncertainty) add(u, false);
  // The region's coordinates come last: the box's points list the uncertainty first.
  for (const auto& u : c.region) add(u, true);
  return ParameterBox(params, c.robot.cableCount(), c.robot.dof(), std::move(family));
}

namespace {

// The elastic model's domain: no cable stretches beyond this strain (T / EA; 1000 %).
constexpr double kLargestStrain = 10.0;

// A nominal solution outside the model's domain is no solution: a tension that does not fit in
// a double, or a strain no elastic cable survives (an absurd closure value leads there).
void checkDomain(const CaseDefinition& c, const NominalSolution& n) {
  for (int i = 0; i < c.robot.cableCount(); ++i) {
    const double Fx = n.configuration.forces(i, 0), Fz = n.configuration.forces(i, 1);
    const double L0 = n.parameters.L0[i], w = c.robot.weightPerLength(i);
    const double T = std::max(tensionAtPlatform(Fx, Fz), tensionAtWinch(Fx, Fz, L0, w));
    const double strain = T / c.robot.cables[i].stiffness();
    if (std::isfinite(T) && std::isfinite(L0) && strain <= kLargestStrain) continue;
    const std::string what = "the nominal solution stretches cable " + std::to_string(i + 1) +
                             " beyond the elastic model (tension " + messageNumber(T) +
                             " N, strain " + messageNumber(strain) + ")";
    if (c.L0) throw ModelError(what);
    throw InputError(c.file, "ik_closure", what + ": the closure asks too much");
  }
}

}  // namespace

namespace {

// The IK family over the case's closure ranges, started at the nominal solution; every corner of
// the ranges is reached once here, so that a range the family does not span is the case's error,
// named by its field, before any solver runs.
std::shared_ptr<const ClosureFamily> closureFamily(const CaseDefinition& c,
                                                   const NominalSolution& start) {
  std::vector<const ParameterUncertainty*> ranges;
  std::vector<int> varying;
  for (const auto& u : c.region)
    if (u.kind == ParameterKind::IkClosure && u.a < u.b) {
      ranges.push_back(&u);
      varying.push_back(u.cable);
    }
  if (ranges.empty()) return nullptr;
  auto family = std::make_shared<const ClosureFamily>(c.robot, start, c.closure, varying);
  const std::size_t corners = std::size_t{1} << ranges.size();
  for (std::size_t corner = 0; corner < corners; ++corner) {
    std::vector<double> values;
    for (std::size_t k = 0; k < ranges.size(); ++k)
      values.push_back(corner >> k & 1 ? ranges[k]->b : ranges[k]->a);
    try {
      checkDomain(c, family->at(values));
    } catch (const ModelError& e) {
      const std::size_t far = corner == 0 ? 0 : static_cast<std::size_t>(__builtin_ctzl(corner));
      throw InputError(c.file, ranges[far]->field,
                       std::string("the IK family does not span the range: ") + e.what());
    }
  }
  return family;
}

}  // namespace

ExtremaProblem buildProblem(const CaseDefinition& c, const NominalSolution* nominal) {
  ExtremaProblem p;
  p.robot = c.robot;
  p.nominal = nominal ? *nominal
              : c.L0  ? solveWithGivenLengths(c.robot, c.pose, *c.L0)
                      : solveInverseKinematics(c.robot, c.pose, c.closure);
  checkDomain(c, p.nominal);
  p.box = buildBox(c, p.nominal.parameters, closureFamily(c, p.nominal));
  p.alpha = c.alpha;
  return p;
}

}  // namespace cdpr
