// Bad input: which file, which field, what is wrong. The command line prints it as one line and
// exits with status 2.
#pragma once

#include <stdexcept>
#include <string>

namespace cdpr {

class InputError : public std::runtime_error {
 public:
  InputError(const std::string& file, const std::string& field, const std::string& problem)
      : std::runtime_error(
            oneLine(file + ": " + (field.empty() ? "" : "field \"" + field + "\": ") + problem)) {}

 private:
  // Text echoed from the input may hold line breaks: the message stays one line.
  static std::string oneLine(std::string s) {
    for (std::size_t k = 0; (k = s.find_first_of("\r\n", k)) != std::string::npos;)
      s.replace(k, 1, s[k] == '\n' ? "\\n" : "\\r");
    return s;
  }
};

}  // namespace cdpr
