// The box P of uncertain parameters (model.md section 4): each coordinate is one cable's E or L0
// between two bounds.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "model/SquareSystem.hpp"

namespace cdpr {

enum class ParameterKind { E, L0 };

const char* parameterKey(ParameterKind kind);  // "E" or "L0", as in case files and JSON

struct UncertainParameter {
  ParameterKind kind = ParameterKind::E;
  int cable = 0;     // 0-based
  double lower = 0;  // [Pa] or [m]
  double upper = 0;
  double nominal = 0;  // the value of the nominal solution
};

class UncertaintyBox {
 public:
  UncertaintyBox() = default;
  explicit UncertaintyBox(std::vector<UncertainParameter> parameters);

  int size() const { return static_cast<int>(parameters_.size()); }
  const UncertainParameter& operator[](int j) const { return parameters_[j]; }
  const std::vector<UncertainParameter>& parameters() const { return parameters_; }

  Eigen::VectorXd nominalPoint() const;
  // The vertex of sign vector s (+1: upper bound, -1: lower bound).
  Eigen::VectorXd vertex(const std::vector<int>& signs) const;
  // The sign vector of a point that is a vertex (each coordinate within tolerance * width of a
  // bound), else empty.
  std::vector<int> signsAt(const Eigen::VectorXd& point, double tolerance = 0) const;
  // The cable parameters at a point of the box; the others stay at their nominal values.
  CableParameters at(const CableParameters& nominal, const Eigen::VectorXd& point) const;
  // The kinds present, in a fixed order (E before L0).
  std::vector<ParameterKind> kinds() const;

 private:
  std::vector<UncertainParameter> parameters_;
};

}  // namespace cdpr
