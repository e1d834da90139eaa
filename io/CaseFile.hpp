// Case files (data/cases/NAME.json, ../shared/spec/interfaces.md): one question about one robot.
#pragma once

#include <string>

#include "problem/CaseDefinition.hpp"

namespace cdpr {

// Reads and validates a case file and the robot it names; throws InputError.
CaseDefinition loadCase(const std::string& file);
// The same for a case written inside another file (a suite): paths are relative to that file,
// messages name it and the case's field path.
class JsonNode;

CaseDefinition readCase(const JsonNode& node, const std::string& defaultName);

}  // namespace cdpr
