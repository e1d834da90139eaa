// Errors raised by the model and the kinematics: a message a person can act on, never a NaN.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>

namespace cdpr {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A number as a message shows it: 6 significant digits, "inf" or "nan" spelled out, never 300
// digits or a rounded-away "0.000000".
inline std::string messageNumber(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", x);
  return text;
}

}  // namespace cdpr
