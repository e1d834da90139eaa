#include "maps/MapRun.hpp"

#include <chrono>
#include <mutex>

#include "model/ModelError.hpp"
#include "parallel/ParallelFor.hpp"
#include "problem/BuildProblem.hpp"
#include "problem/InputError.hpp"
#include "runtime/StopClock.hpp"
#include "solvers/Recheck.hpp"

namespace cdpr {

const char* mapStatusName(MapStatus s) {
  switch (s) {
    case MapStatus::Certified:
      return "certified";
    case MapStatus::Uncertified:
      return "uncertified";
    case MapStatus::Failed:
      return "failed";
  }
  return "";
}

namespace {

CaseDefinition caseAt(const MapRequest& request, const Eigen::VectorXd& pose) {
  CaseDefinition c = request.base;
  c.pose = pose;
  return c;
}

}  // namespace

std::vector<PoseStart> walkInverseKinematics(const MapRequest& request) {
  const MapGrid& grid = request.grid;
  std::vector<PoseStart> starts(static_cast<std::size_t>(grid.size()));
  const NominalSolution* last = nullptr;
  for (int k : grid.walk()) {
    PoseStart& s = starts[static_cast<std::size_t>(k)];
    const Eigen::VectorXd pose = grid.pose(k);
    try {
      s.nominal = last ? continuePose(request.base.robot, *last, request.base.closure, pose)
                       : solveInverseKinematics(request.base.robot, pose, request.base.closure);
      last = &*s.nominal;
    } catch (const ModelError& e) {
      s.reason = std::string("inverse kinematics: ") + e.what();
    }
  }
  return starts;
}

MapRow mapPose(const MapRequest& request, int k, const PoseStart& start) {
  const auto began = std::chrono::steady_clock::now();
  MapRow row;
  row.index = k;
  row.pose = request.grid.pose(k);
  row.values.resize(request.targets.size());
  auto finish = [&] {
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return row;
  };
  if (!start.nominal) {
    row.reason = start.reason;
    return finish();
  }
  try {
    ExtremaProblem problem = buildProblem(caseAt(request, row.pose), &*start.nominal);
    if (request.alpha) problem.alpha = *request.alpha;
    ExtremaQuery query;
    query.problem = &problem;
    query.targets = request.targets;
    query.run = request.run;
    const ExtremaAnswer answer = solveExtrema(*request.backend, query);
    bool allCertified = true, anyValue = false;
    for (std::size_t j = 0; j < request.targets.size(); ++j) {
      MapValue& v = row.values[j];
      const ExtremumSolution& s = answer.solutions[j];
      const Target& t = request.targets[j];
      const std::string what = t.quantity.name + (t.maximize ? " max" : " min") + ": ";
      if (answer.certification) {
        const CertifiedExtremum& e = answer.certification->extrema[j];
        v.hasValue = true;
        v.value = e.value;
        v.certified = e.certified;
        v.lower = e.search.lower;
        v.upper = e.search.upper;
        if (!e.certified && row.reason.empty()) row.reason = what + e.reason;
      } else if (s.checked && s.feasible) {
        v.hasValue = true;
        v.value = s.checkedValue;
      } else if (row.reason.empty()) {
        row.reason = what + (s.recheck.empty() ? s.message : s.recheck);
      }
      allCertified = allCertified && v.certified;
      anyValue = anyValue || v.hasValue;
    }
    row.status = allCertified ? MapStatus::Certified
                 : anyValue   ? MapStatus::Uncertified
                              : MapStatus::Failed;
    if (!answer.certification && anyValue && row.reason.empty())
      row.reason = "not proven: backend " + request.backend->name();
  } catch (const ModelError& e) {
    row.reason = e.what();
  } catch (const InputError& e) {  // the case at this pose asks what the model refuses
    row.reason = e.what();
  }
  return finish();
}

void runMap(const MapRequest& request, const std::set<int>& done,
            const std::function<void(const MapRow&)>& onRow) {
  const std::vector<PoseStart> starts = walkInverseKinematics(request);
  std::vector<int> todo;
  for (int k = 0; k < request.grid.size(); ++k)
    if (k % request.shards == request.shard && !done.count(k)) todo.push_back(k);
  std::mutex rows;
  // Ipopt is not safe from two threads: its backend holds its own lock, so the poses still run
  // side by side, one Ipopt solve at a time.
  parallelFor(todo.size(), [&](std::size_t j) {
    if (stopRequested()) return;
    const int k = todo[j];
    const MapRow row = mapPose(request, k, starts[static_cast<std::size_t>(k)]);
    // A pose cut short by the stop is not done: a resumed run computes it whole.
    if (stopRequested()) return;
    const std::lock_guard<std::mutex> lock(rows);
    onRow(row);
  });
}

}  // namespace cdpr
