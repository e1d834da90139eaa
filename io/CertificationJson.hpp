// The JSON document of `certify` (../shared/spec/interfaces.md): the extrema document, each min
// and max with "lower", "upper" (the enclosure of the global extremum), "certified" and, when not,
// "reason"; tensions under "tension_A_<cable>" and "tension_B_<cable>" (values in N, not errors).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "certify/Certifier.hpp"
#include "problem/ExtremaProblem.hpp"

namespace cdpr {

nlohmann::ordered_json certificationJson(const std::string& caseName, const ExtremaProblem& problem,
                                         const Certification& result);

}  // namespace cdpr
