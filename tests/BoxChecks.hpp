// What several tests ask of a problem's box: random points of it, the branch's gradients (as the
// optimisers get them) against central differences, and certified pose extrema against the
// vertices and errors computed by hand.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "certify/Certifier.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/ExtremaResult.hpp"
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

// Every certified pose extremum is certified, at most alpha wide, holds the best vertex's value
// (no extremum leaves the vertices in these boxes) and bounds every pose error sampled by hand;
// `what` names the case in messages.
inline void expectCertifiedHoldVerticesAndSamples(const Certification& c,
                                                  const ExtremaResult& vertices,
                                                  const std::vector<Eigen::VectorXd>& errors,
                                                  double alpha, const std::string& what) {
  for (const CertifiedExtremum& e : c.extrema) {
    ASSERT_TRUE(e.certified) << what << " " << e.quantity.name << ": " << e.reason;
    EXPECT_LE(e.search.upper - e.search.lower, alpha);
    const CoordinateExtrema& v = vertices.extrema[e.quantity.index];
    const double best = e.maximize ? v.max.value : v.min.value;
    EXPECT_LE(e.search.lower, best + 1e-12) << what << " " << e.quantity.name;
    EXPECT_GE(e.search.upper, best - 1e-12) << what << " " << e.quantity.name;
    for (const Eigen::VectorXd& x : errors) {
      if (e.maximize)
        EXPECT_LE(x[e.quantity.index], e.search.upper) << what << " " << e.quantity.name;
      else
        EXPECT_GE(x[e.quantity.index], e.search.lower) << what << " " << e.quantity.name;
    }
  }
}

}  // namespace cdpr::test
