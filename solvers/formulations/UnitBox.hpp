// The box coordinates scaled to [0, 1] and back: what every optimisation backend iterates on
// (moduli of ~1e10 Pa and lengths of ~1 m side by side would otherwise defeat their tolerances).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "problem/UncertaintyBox.hpp"

namespace cdpr {

struct UnitBox {
  Eigen::VectorXd lower, width;  // per box coordinate; a point coordinate has width 0

  explicit UnitBox(const UncertaintyBox& box) : lower(box.size()), width(box.size()) {
    for (int j = 0; j < box.size(); ++j) {
      lower[j] = box[j].lower;
      width[j] = box[j].upper - box[j].lower;
    }
  }
  int size() const { return static_cast<int>(lower.size()); }
  Eigen::VectorXd point(const double* x) const {
    Eigen::VectorXd p(lower.size());
    for (int j = 0; j < p.size(); ++j) p[j] = lower[j] + x[j] * width[j];
    return p;
  }
  std::vector<double> unit(const Eigen::VectorXd& p) const {
    std::vector<double> x(p.size());
    for (int j = 0; j < p.size(); ++j) x[j] = width[j] > 0 ? (p[j] - lower[j]) / width[j] : 0;
    return x;
  }
};

}  // namespace cdpr
