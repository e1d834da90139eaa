// Errors raised by the model and the kinematics: a message a person can act on, never a NaN.
#pragma once

#include <stdexcept>
#include <string>

namespace cdpr {

class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cdpr
