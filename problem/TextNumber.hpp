// A number written on the command line: the whole text must be one finite number.
#pragma once

#include <cmath>
#include <optional>
#include <string>

namespace cdpr {

inline std::optional<double> wholeNumber(const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace cdpr
