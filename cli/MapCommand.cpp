#include "cli/MapCommand.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "cli/StopOnSignals.hpp"
#include "io/CaseFile.hpp"
#include "maps/MapFiles.hpp"
#include "maps/MapRanks.hpp"
#include "problem/InputError.hpp"
#include "problem/TextNumber.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

namespace {

void shardOf(const std::string& text, MapRequest& request) {
  const auto slash = text.find('/');
  const auto i = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(0, slash));
  const auto n = slash == std::string::npos ? std::nullopt : wholeNumber(text.substr(slash + 1));
  if (!i || !n || !(*n >= 1 && *n <= 1e6 && *i >= 0 && *i < *n) || *i != std::floor(*i) ||
      *n != std::floor(*n))
    throw InputError("--shard", "",
                     "expected I/N with 0 <= I < N (whole numbers), found \"" + text + "\"");
  request.shard = static_cast<int>(*i);
  request.shards = static_cast<int>(*n);
}

std::string summary(const std::vector<MapRow>& rows) {
  std::map<MapStatus, int> count;
  for (const MapRow& r : rows) ++count[r.status];
  return std::to_string(rows.size()) + " poses: " + std::to_string(count[MapStatus::Certified]) +
         " certified, " + std::to_string(count[MapStatus::Uncertified]) + " uncertified, " +
         std::to_string(count[MapStatus::Failed]) + " failed";
}

void writeRowsFile(const std::string& dir, const MapDescription& d,
                   const std::vector<MapRow>& rows) {
  std::ofstream out(std::filesystem::path(dir) / "rows.jsonl", std::ios::trunc);
  out << descriptionLine(d);
  for (const MapRow& r : rows) out << rowLine(r);
}

int merge(const MapCommandRequest& r) {
  std::optional<MapDescription> description;
  std::map<int, MapRow> rows;
  for (const std::string& dir : r.merge) {
    MapRows share = readRows(dir);
    if (description && !(share.description == *description))
      throw InputError((std::filesystem::path(dir) / "rows.jsonl").string(), "map",
                       "a share of another map (its case, grid, quantities or backend differ)");
    description = share.description;
    for (MapRow& row : share.rows) rows.emplace(row.index, std::move(row));
  }
  std::vector<MapRow> all;
  for (auto& [k, row] : rows) all.push_back(std::move(row));
  std::filesystem::create_directories(r.out);
  writeRowsFile(r.out, *description, all);
  writeMapFiles(r.out, *description, all);
  std::cout << "merged " << r.merge.size() << " shares into " << r.out << " (" << summary(all)
            << " of " << description->poses << ")\n";
  return 0;
}

}  // namespace

int runMapCommand(const MapCommandRequest& r) {
  if (!r.merge.empty()) return merge(r);
  if (r.caseFile.empty()) throw InputError("--case", "", "required (or --merge DIR...)");
  if (r.grid.empty()) throw InputError("--grid", "", "required: COORDINATE=LO:HI:N,...");
  const QuantityChoice chosen = parseQuantities(r.quantities);
  if (r.alpha) positiveOption(*r.alpha, "--alpha");
  MapRequest request;
  request.base = loadCase(r.caseFile);
  if (request.base.L0)
    throw InputError(r.caseFile, "L0",
                     "a map solves the IK at every pose: give \"ik_closure\", not \"L0\"");
  request.grid = parseGrid(r.grid, request.base.robot, request.base.pose);
  request.backend = &solverNamed(r.backend, "--backend");
  if (chosen.tensions && request.backend->capabilities().poseOnly)
    throw InputError("--backend", "", r.backend + " answers pose errors only, not tensions");
  request.targets = extremaTargets(request.base.robot, chosen.pose, chosen.tensions);
  request.run = runSettings(r.run, {request.backend});
  // A map proves thousands of poses: each gets a smaller budget than one certify, and a pose it
  // does not prove within it is an uncertified row (--opt sets any of them).
  if (request.backend->capabilities().certified)
    for (const auto& [key, value] : {std::pair<const char*, double>{"cover_boxes", 256},
                                     {"cover_seconds", 10},
                                     {"max_boxes", 2000}})
      if (!request.run.options.has(key)) request.run.options.setNumber(key, value);
  request.alpha = r.alpha;
  if (!r.shard.empty()) shardOf(r.shard, request);
  const MapDescription description = describeMap(request, request.base.name, r.grid, r.quantities);

  if (startedAsRanks() && !ranksBuilt())
    throw InputError("mpirun", "",
                     "this build has no MPI (install libopenmpi-dev, rebuild), or use --shard I/N");
  std::optional<RankSession> ranks;
  if (startedAsRanks()) ranks.emplace();
  if (ranks && ranks->rank() != 0) {  // a worker: poses in, rows out, no files
    runMapOverRanks(*ranks, request, {}, [](const MapRow&) {});
    return 0;
  }

  std::filesystem::create_directories(r.out);
  std::set<int> done;
  std::vector<MapRow> resumed;
  if (r.resume && std::filesystem::exists(std::filesystem::path(r.out) / "rows.jsonl")) {
    MapRows before = readRows(r.out);
    if (!(before.description == description))
      throw InputError((std::filesystem::path(r.out) / "rows.jsonl").string(), "map",
                       "--resume: it holds a map of another case, grid, quantities or backend");
    for (MapRow& row : before.rows) done.insert(row.index);
    resumed = std::move(before.rows);
  }
  // Rewritten whole from what is kept, so that a line a killed run left half-written goes.
  writeRowsFile(r.out, description, resumed);
  std::ofstream rows(std::filesystem::path(r.out) / "rows.jsonl", std::ios::app);
  int share = 0;
  for (int k = 0; k < request.grid.size(); ++k) share += k % request.shards == request.shard;
  std::size_t finished = done.size();
  const StopOnSignals stop;
  const auto onRow = [&](const MapRow& row) {
    rows << rowLine(row) << std::flush;
    ++finished;
    std::cerr << "\r" << finished << "/" << share << " poses" << std::flush;
  };
  if (ranks)
    runMapOverRanks(*ranks, request, done, onRow);
  else
    runMap(request, done, onRow);
  rows.close();
  std::cerr << "\n";
  const MapRows all = readRows(r.out);
  writeMapFiles(r.out, description, all.rows);
  if (stopRequested()) {
    std::cerr << "interrupted: " << all.rows.size() << " of " << share << " poses written in "
              << r.out << " (map --resume continues)\n";
    stop.endAsSignalled();
  }
  std::cout << "wrote map.csv, map.json, map.svg, report.md in " << r.out << " ("
            << summary(all.rows) << (ranks ? ", " + std::to_string(ranks->size()) + " ranks" : "")
            << ")\n";
  return 0;
}

}  // namespace cdpr
