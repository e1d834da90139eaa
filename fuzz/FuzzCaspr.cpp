// libFuzzer target for import-caspr: a CASPR bodies file and a cables file, given as one input
// split at the first line "---", imported as the command line imports them. InputError (bad
// input: exit 2) is an answer; any other exception, a crash, a hang or a sanitizer report is a
// finding, and so is a robot document that the robot reader then refuses.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>

#include "caspr/CasprImport.hpp"
#include "io/JsonNode.hpp"
#include "io/RobotFile.hpp"
#include "problem/InputError.hpp"

namespace {

std::string write(const std::string& name, const std::string& text) {
  static const std::string root = [] {
    char pattern[] = "/tmp/cdpr-fuzz-caspr-XXXXXX";
    const char* made = mkdtemp(pattern);
    if (!made) std::abort();
    return std::string(made);
  }();
  const std::string path = root + "/" + name;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  const std::size_t split = input.find("\n---\n");
  cdpr::CasprImportRequest request;
  request.bodiesFile = write("model_bodies.xml", input.substr(0, split));
  request.cablesFile =
      write("model_cables.xml", split == std::string::npos ? "" : input.substr(split + 5));
  request.diameter = 0.004;
  request.linearDensity = 0.0095;
  request.youngModulus = 6e10;
  nlohmann::ordered_json robot;
  try {
    robot = cdpr::importCaspr(request);
  } catch (const cdpr::InputError&) {
    return 0;
  }
  // What the importer accepts, the robot reader accepts too (it was validated by it).
  try {
    cdpr::readRobot(cdpr::JsonNode(robot, "fuzz"));
  } catch (const cdpr::InputError&) {
    std::abort();
  }
  return 0;
}
