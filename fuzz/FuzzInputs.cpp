// libFuzzer target for what the command line reads: a case, the robot it names and a suite, given
// as one input split at lines "---" (case, then robot, then suite). Each part is written to a
// scratch directory laid out as data/ is (cases/, robots/, suites/) and parsed as the command line
// parses it; a case that parses is then built (the inverse kinematics, the box) and the model
// evaluated from it: direct kinematics started at the nominal solution must stay there.
// InputError (bad input: exit 2) and ModelError (no solution: exit 1) are answers; any other
// exception, a crash, a hang or a sanitizer report is a finding.
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include "io/CaseFile.hpp"
#include "io/SuiteFile.hpp"
#include "kinematics/DirectKinematics.hpp"
#include "model/ModelError.hpp"
#include "problem/BuildProblem.hpp"
#include "problem/InputError.hpp"

namespace {

using namespace cdpr;

const std::string& scratch() {
  static const std::string root = [] {
    char pattern[] = "/tmp/cdpr-fuzz-XXXXXX";
    const char* made = mkdtemp(pattern);
    if (!made) std::abort();
    const std::string r = made;
    for (const char* sub : {"/cases", "/robots", "/suites"})
      if (mkdir((r + sub).c_str(), 0700) != 0) std::abort();
    return r;
  }();
  return root;
}

std::vector<std::string> parts(const std::string& input) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t at; out.size() < 2 && (at = input.find("\n---\n", start)) != std::string::npos;
       start = at + 5)
    out.push_back(input.substr(start, at - start));
  out.push_back(input.substr(start));
  return out;
}

std::string write(const std::string& relative, const std::string& text) {
  const std::string path = scratch() + "/" + relative;
  std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
  return path;
}

// Direct kinematics from the nominal solution stays at it.
void checkNominal(const ExtremaProblem& p) {
  const SquareSystem system(p.robot, p.nominal.scaling);
  Eigen::VectorXd u = system.toScaled(p.nominal.configuration);
  const Eigen::VectorXd u0 = u;
  if (!solveDirectKinematics(system, p.nominal.parameters, u).converged) return;
  const double moved = (u - u0).lpNorm<Eigen::Infinity>();
  if (!(moved <= 1e-6 * (1 + u0.lpNorm<Eigen::Infinity>()))) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> text =
      parts(std::string(reinterpret_cast<const char*>(data), size));
  const std::string casePath = write("cases/fuzz.json", text[0]);
  write("robots/fuzz.json", text.size() > 1 ? text[1] : "");
  const std::string suitePath = write("suites/fuzz.json", text.size() > 2 ? text[2] : "");
  try {
    checkNominal(buildProblem(loadCase(casePath)));
  } catch (const InputError&) {
  } catch (const ModelError&) {
  }
  if (text.size() > 2) {
    try {
      loadSuite(suitePath);
    } catch (const InputError&) {
    }
  }
  return 0;
}
