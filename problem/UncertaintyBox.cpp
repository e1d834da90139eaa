#include "problem/UncertaintyBox.hpp"

#include <cmath>

namespace cdpr {

const char* parameterKey(ParameterKind kind) { return kind == ParameterKind::E ? "E" : "L0"; }

UncertaintyBox::UncertaintyBox(std::vector<UncertainParameter> parameters)
    : parameters_(std::move(parameters)) {}

Eigen::VectorXd UncertaintyBox::nominalPoint() const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j) p[j] = parameters_[j].nominal;
  return p;
}

Eigen::VectorXd UncertaintyBox::vertex(const std::vector<int>& signs) const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j)
    p[j] = signs[j] > 0 ? parameters_[j].upper : parameters_[j].lower;
  return p;
}

std::vector<int> UncertaintyBox::signsAt(const Eigen::VectorXd& point, double tolerance) const {
  std::vector<int> s;
  if (point.size() != size()) return s;
  for (int j = 0; j < size(); ++j) {
    const auto& q = parameters_[j];
    const double slack = tolerance * (q.upper - q.lower);
    if (std::abs(point[j] - q.upper) <= slack)
      s.push_back(1);
    else if (std::abs(point[j] - q.lower) <= slack)
      s.push_back(-1);
    else
      return {};
  }
  return s;
}

CableParameters UncertaintyBox::at(const CableParameters& nominal,
                                   const Eigen::VectorXd& point) const {
  CableParameters p = nominal;
  for (int j = 0; j < size(); ++j) {
    const auto& q = parameters_[j];
    (q.kind == ParameterKind::E ? p.E : p.L0)[q.cable] = point[j];
  }
  return p;
}

std::vector<ParameterKind> UncertaintyBox::kinds() const {
  std::vector<ParameterKind> k;
  for (ParameterKind kind : {ParameterKind::E, ParameterKind::L0})
    for (const auto& q : parameters_)
      if (q.kind == kind) {
        k.push_back(kind);
        break;
      }
  return k;
}

}  // namespace cdpr
