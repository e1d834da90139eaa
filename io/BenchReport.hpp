// What `bench` writes from its results (results.json): results.csv (one row a result),
// report.md (the tables a person reads), profile.svg (Dolan-More performance profiles) and
// gaps.svg (each backend's gaps to the certified extrema). All are functions of results.json
// alone, so that --resume can rewrite them without recomputing anything. Files are written to a
// temporary name and renamed: nothing is left half-written.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace cdpr {

void writeFileAtomically(const std::string& path, const std::string& text);

// Checks that a results document holds everything the writers below read, of the right types
// (a results.json to resume may have been edited or cut); throws InputError naming the file and
// the field otherwise.
void checkResultsDocument(const nlohmann::ordered_json& results, const std::string& file);

std::string resultsCsv(const nlohmann::ordered_json& results);
std::string reportMarkdown(const nlohmann::ordered_json& results);
std::string performanceProfileSvg(const nlohmann::ordered_json& results);
std::string gapsSvg(const nlohmann::ordered_json& results);

}  // namespace cdpr
