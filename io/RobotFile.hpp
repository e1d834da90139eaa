// Robot files (data/robots/NAME.json, docs/formats.md): reading and validation.
#pragma once

#include <string>

#include "io/JsonNode.hpp"
#include "model/Robot.hpp"

namespace cdpr {

// Reads and validates a robot file; throws InputError naming the file and the field.
Robot loadRobot(const std::string& file);
// The same for a robot document already parsed (messages name root's file).
Robot readRobot(const JsonNode& root);

// Reads a "cables" object (diameter, linear_density, E: a number for every cable or a list with
// one per cable) into robot.cables. When requireAll, every key must be present (a robot file);
// otherwise the keys present override (a case file).
void readCableData(const JsonNode& node, Robot& robot, bool requireAll);

}  // namespace cdpr
