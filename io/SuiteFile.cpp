#include "io/SuiteFile.hpp"

#include <filesystem>
#include <set>

#include "io/JsonNode.hpp"

namespace cdpr {

Suite loadSuite(const std::string& file) {
  const nlohmann::ordered_json doc = JsonNode::parseFile(file);
  const JsonNode root(doc, file);
  root.allowOnly({"name", "description", "cases", "backends"});
  Suite s;
  s.file = file;
  s.name = root.has("name") ? root["name"].string() : std::filesystem::path(file).stem().string();
  const JsonNode cases = root["cases"];
  const std::size_t count = cases.size(1);
  std::set<std::string> names;
  for (std::size_t i = 0; i < count; ++i) {
    const JsonNode entry = cases[i];
    CaseDefinition c;
    if (entry.isObject()) {
      c = readCase(entry, s.name + "-" + std::to_string(i + 1));
    } else {
      c = loadCase(entry.relativeFile("case"));
    }
    if (!names.insert(c.name).second) entry.fail("a second case named \"" + c.name + "\"");
    s.cases.push_back(std::move(c));
  }
  if (auto b = root.find("backends"))
    for (std::size_t i = 0; i < b->size(1); ++i) s.backends.push_back((*b)[i].string());
  return s;
}

}  // namespace cdpr
