// `cdprbound map` (interfaces.md): a certified (or any backend's) worst-case map over a grid of
// poses, its shares (--shard) and their merge (--merge).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/CommandLine.hpp"

namespace cdpr {

struct MapCommandRequest {
  std::string caseFile, grid;
  std::string quantities = "pose";
  std::string backend = "certified";
  std::string out = "map-out";
  bool resume = false;
  std::string shard;               // "I/N", 0-based; empty: every pose
  std::vector<std::string> merge;  // directories of shares to join into `out`
  std::optional<double> alpha;
  RunOptions run;
};
int runMapCommand(const MapCommandRequest& request);

}  // namespace cdpr
