// Suite files (data/suites/NAME.json): {"name": ..., "cases": [...]}, each case either a path to
// a case file (relative to the suite) or a case written inline (its robot path relative to the
// suite); optional "backends" (registry names) for `bench` when the command line gives none.
#pragma once

#include <string>
#include <vector>

#include "io/CaseFile.hpp"

namespace cdpr {

struct Suite {
  std::string file;
  std::string name;
  std::vector<CaseDefinition> cases;
  std::vector<std::string> backends;
};

// Throws InputError naming the suite file (or the case file) and the field.
Suite loadSuite(const std::string& file);

}  // namespace cdpr
