// JSON documents of the command line (../shared/spec/interfaces.md).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "model/Robot.hpp"
#include "model/SquareSystem.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/ExtremaResult.hpp"

namespace cdpr {

// {"x": .., "z": .., "theta": ..} (or the spatial names).
nlohmann::ordered_json poseJson(RobotKind kind, const Eigen::VectorXd& pose);

// The ik / dk document: pose, L0, forces, tension_A, tension_B, residual.
nlohmann::ordered_json configurationJson(const Robot& robot, const Configuration& c,
                                         const CableParameters& p, double residual);

// {"E": [...], "L0": [...]}: every cable's value of each uncertain kind at a point of the box.
nlohmann::ordered_json boxPointJson(const ExtremaProblem& problem, const Eigen::VectorXd& point);
// "params" (boxPointJson) into j, and with a region of nominal states "region": {"L0": [...]},
// the nominal state's rest lengths at the point; both null when there is no point.
void putBoxPoint(nlohmann::ordered_json& j, const ExtremaProblem& problem,
                 const Eigen::VectorXd* point);

// {"pose": .., "L0": [..], "forces": [[Fx, Fz], ..]} of the nominal solution.
nlohmann::ordered_json nominalJson(const ExtremaProblem& problem);

// The extrema document of one backend.
nlohmann::ordered_json extremaJson(const std::string& caseName, const ExtremaProblem& problem,
                                   const ExtremaResult& result);

}  // namespace cdpr
