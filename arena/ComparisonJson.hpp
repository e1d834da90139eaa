// The JSON document of `compare` (interfaces.md): the certified extrema object, and one result
// per backend, coordinate and sense.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "arena/Comparison.hpp"

namespace cdpr {

nlohmann::ordered_json comparisonJson(const std::string& caseName, const ExtremaProblem& problem,
                                      const Comparison& c);

}  // namespace cdpr
