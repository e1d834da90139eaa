// Bad input: which file, which field, what is wrong. The command line prints it as one line and
// exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace cdpr {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(file + ": " + (field.empty() ? "" : "field \"" + field + "\": ") +
                           problem) {}
};

}  // namespace cdpr
