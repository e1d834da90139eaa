// What several tests ask of a problem's box: random points of it, and the branch's gradients
// (as the optimisers get them) against central differences.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "problem/ExtremaProblem.hpp"
#include "problem/Quantity.hpp"
#include "solvers/formulations/BranchEvaluator.hpp"

namespace cdpr::test {

// A point drawn uniformly in the box, coordinate by coordinate.
inline Eigen::VectorXd randomPointOf(const ParameterBox& box, std::mt19937& rng) {
  Eigen::VectorXd x(box.size());
  for (int j = 0; j < box.size(); ++j)
    x[j] = std::uniform_real_distribution<double>(box[j].lower, box[j].upper)(rng);
  return x;
}

// Every pose and tension quantity's gradient at the point against central differences of steps
// relativeStep times each side of the box.
inline void expectGradientsMatchDifferences(const ExtremaProblem& p, const Eigen::VectorXd& at,
                                            double relativeStep) {
  std::vector<Quantity> quantities = poseQuantities(p.robot);
  for (const Quantity& q : tensionQuantities(p.robot)) quantities.push_back(q);
  for (const Quantity& q : quantities) {
    Evaluations counts;
    BranchEvaluator branch(p, q, counts);
    Eigen::VectorXd gradient;
    branch.value(at, &gradient);
    for (int j = 0; j < at.size(); ++j) {
      const double h = relativeStep * p.box[j].width();
      Eigen::VectorXd up = at, down = at;
      up[j] += h;
      down[j] -= h;
      const double fd = (branch.value(up) - branch.value(down)) / (2 * h);
      EXPECT_NEAR(gradient[j], fd, 1e-6 * (1 + std::abs(fd))) << q.name << ", coordinate " << j;
    }
  }
}

}  // namespace cdpr::test
