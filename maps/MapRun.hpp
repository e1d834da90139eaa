// A map's work (interfaces.md, `cdprbound map`): the IK at every grid pose, continued from the
// pose before it on the grid's walk, then at each pose the extrema of the targets over the case's
// box by one backend, re-checked by the solver interface. A pose whose IK or extrema fail is a
// row with its reason, never a stop. Poses are independent once their IK is known: they run on
// every core, or (shards) a share of them in this process.
#pragma once

#include <functional>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "kinematics/InverseKinematics.hpp"
#include "maps/MapGrid.hpp"
#include "problem/CaseDefinition.hpp"
#include "solvers/Solver.hpp"

namespace cdpr {

struct MapRequest {
  CaseDefinition base;  // the robot, the box, the closure; its pose gives the fixed coordinates
  MapGrid grid;
  std::vector<Target> targets;
  const Solver* backend = nullptr;
  RunSettings run;
  std::optional<double> alpha;  // the case's own when not given
  int shard = 0, shards = 1;    // this process does the poses k with k % shards == shard
};

// One target's answer at a pose.
struct MapValue {
  bool hasValue = false;  // the value at the best point (re-checked on the branch)
  double value = 0;
  bool certified = false;  // [lower, upper] is a proven enclosure of the extremum
  double lower = 0, upper = 0;
};

enum class MapStatus { Certified, Uncertified, Failed };
const char* mapStatusName(MapStatus s);  // "certified", "uncertified", "failed"

struct MapRow {
  int index = 0;
  Eigen::VectorXd pose;
  MapStatus status = MapStatus::Failed;
  std::string reason;            // why not certified, or why it failed
  std::vector<MapValue> values;  // one per target, in the request's order
  double seconds = 0;
};

// The IK at a pose of the walk: the solution, or why there is none.
struct PoseStart {
  std::optional<NominalSolution> nominal;
  std::string reason;
};

// Along the grid's walk: the first pose by the case's own IK, every other one continued from the
// last pose before it that has a solution (a cold start only while none has).
std::vector<PoseStart> walkInverseKinematics(const MapRequest& request);

// The row of pose k from its IK.
MapRow mapPose(const MapRequest& request, int k, const PoseStart& start);

// Every pose of this shard not in `done`, on every core; onRow is called once per row, one call
// at a time, as they finish. Stops taking poses when a stop is asked (runtime/StopClock.hpp).
void runMap(const MapRequest& request, const std::set<int>& done,
            const std::function<void(const MapRow&)>& onRow);

}  // namespace cdpr
