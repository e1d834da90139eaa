#include "problem/ParameterBox.hpp"

#include <cmath>

namespace cdpr {

const char* parameterKey(ParameterKind kind) { return kind == ParameterKind::E ? "E" : "L0"; }

ParameterBox::ParameterBox(std::vector<BoxCoordinate> coordinates, int cables)
    : coordinates_(std::move(coordinates)), cables_(cables) {
  for (const BoxCoordinate& c : coordinates_)
    columns_.push_back(parameterColumn(
        c.kind == ParameterKind::E ? CableParameter::E : CableParameter::L0, c.cable, cables_));
}

Eigen::VectorXd ParameterBox::nominalPoint() const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j) p[j] = coordinates_[j].nominal;
  return p;
}

Eigen::VectorXd ParameterBox::vertex(const std::vector<int>& signs) const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j)
    p[j] = signs[j] > 0 ? coordinates_[j].upper : coordinates_[j].lower;
  return p;
}

std::vector<int> ParameterBox::signsAt(const Eigen::VectorXd& point, double tolerance) const {
  std::vector<int> s;
  if (point.size() != size()) return s;
  for (int j = 0; j < size(); ++j) {
    const BoxCoordinate& q = coordinates_[j];
    const double slack = tolerance * q.width();
    if (std::abs(point[j] - q.upper) <= slack)
      s.push_back(1);
    else if (std::abs(point[j] - q.lower) <= slack)
      s.push_back(-1);
    else
      return {};
  }
  return s;
}

std::vector<ParameterKind> ParameterBox::kinds() const {
  std::vector<ParameterKind> k;
  for (ParameterKind kind : {ParameterKind::E, ParameterKind::L0})
    for (const BoxCoordinate& q : coordinates_)
      if (q.kind == kind) {
        k.push_back(kind);
        break;
      }
  return k;
}

int ParameterBox::coordinateOfColumn(int column) const {
  for (int j = 0; j < size(); ++j)
    if (columns_[j] == column) return j;
  return -1;
}

Eigen::VectorXd ParameterBox::fromUnit(const double* x) const {
  Eigen::VectorXd p(size());
  for (int j = 0; j < size(); ++j) p[j] = coordinates_[j].lower + x[j] * coordinates_[j].width();
  return p;
}

std::vector<double> ParameterBox::toUnit(const Eigen::VectorXd& point) const {
  std::vector<double> x(point.size());
  for (int j = 0; j < size(); ++j) {
    const BoxCoordinate& c = coordinates_[j];
    x[j] = c.width() > 0 ? (point[j] - c.lower) / c.width() : 0;
  }
  return x;
}

}  // namespace cdpr
