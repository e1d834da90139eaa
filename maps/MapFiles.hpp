// A map's files (interfaces.md, `cdprbound map`). While it runs, DIR/rows.jsonl: its description
// on the first line, then one JSON line per finished pose, flushed as it comes, so that a killed
// run loses at most the line being written and --resume, --merge read what is done. At the end,
// from the rows sorted by pose: DIR/map.csv, DIR/map.json, DIR/map.svg and DIR/report.md, each
// written whole and renamed into place. Numbers are written so that they read back exactly: the
// files of a run in one process, in shards merged, or resumed are the same but for the times.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

#include "maps/MapRun.hpp"
#include "problem/TensionLimits.hpp"

namespace cdpr {

// What a map is, as its files say it.
struct MapDescription {
  std::string caseName, grid, quantities, backend, robotKind;
  std::vector<std::string> poseNames;  // every pose coordinate, in pose order
  std::vector<GridAxis> axes;          // the gridded ones
  std::vector<std::string> targets;    // "x_min", "x_max", "tension_A_1_min", ...
  std::vector<std::string> units;      // of each target: "m", "rad" or "N"
  // Of each target: the tension limit it is held against [N] (problem/TensionLimits.hpp), NaN
  // where none (pose errors, a robot without limits).
  std::vector<double> limits;
  bool hasLimits() const;
  int poses = 0;
  bool operator==(const MapDescription& o) const;
};

// A row against the tension limits: the worst verdict over its tension extrema, and the smallest
// certified margin [N] (meaningful when every one of them is certified).
struct RowLimits {
  LimitVerdict verdict = LimitVerdict::Kept;
  bool certified = true;
  double margin = 0;
};
RowLimits rowLimits(const MapDescription& d, const MapRow& row);

MapDescription describeMap(const MapRequest& request, const std::string& caseName,
                           const std::string& gridText, const std::string& quantities);

// The first line of rows.jsonl, and one row's line.
std::string descriptionLine(const MapDescription& d);
std::string rowLine(const MapRow& row);
// A row's line read back (what another MPI rank sent); throws std::runtime_error if it is none.
MapRow rowFromLine(const std::string& line);

// DIR/rows.jsonl read back: its description and its rows (a broken last line skipped). Throws
// InputError naming the file when it holds no description.
struct MapRows {
  MapDescription description;
  std::vector<MapRow> rows;
};
MapRows readRows(const std::string& dir);

// map.csv, map.json, map.svg and report.md in DIR from these rows (sorted by pose here).
void writeMapFiles(const std::string& dir, const MapDescription& d, std::vector<MapRow> rows);

}  // namespace cdpr
