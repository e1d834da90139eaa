// From a case to the question it asks: the nominal solution (IK at the pose, or DK at the given
// lengths) and the uncertainty box around it.
#pragma once

#include <memory>

#include "problem/CaseDefinition.hpp"
#include "problem/ExtremaProblem.hpp"

namespace cdpr {

// The box around a nominal solution; throws InputError (naming the case file and the field) when
// a bound is not physical (a non-positive E or L0). family: the IK family over the closure's
// ranges, null without (the ranges then vary nothing).
ParameterBox buildBox(const CaseDefinition& c, const CableParameters& nominal,
                      std::shared_ptr<const ClosureFamily> family = nullptr);

// The whole question. Throws ModelError when the nominal solution cannot be computed. nominal:
// the solution at the case's pose when the caller has it (a map's IK, continued from a
// neighbouring pose), instead of the case's own IK.
ExtremaProblem buildProblem(const CaseDefinition& c, const NominalSolution* nominal = nullptr);

}  // namespace cdpr
