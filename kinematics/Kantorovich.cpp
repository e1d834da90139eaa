#include "kinematics/Kantorovich.hpp"

#include <cmath>
#include <limits>

namespace cdpr {

double KantorovichTest::existenceRadius() const {
  if (!passed()) return std::numeric_limits<double>::infinity();
  if (omega == 0) return eta;
  return (1.0 - std::sqrt(1.0 - 2.0 * h)) / omega;
}

double KantorovichTest::uniquenessRadius() const {
  if (!passed()) return 0;
  if (omega == 0) return std::numeric_limits<double>::infinity();
  return (1.0 + std::sqrt(1.0 - 2.0 * h)) / omega;
}

KantorovichTest kantorovichTest(const Eigen::MatrixXd& inverse, const Eigen::VectorXd& H,
                                double omega) {
  KantorovichTest t;
  // Infinity norm of a matrix: the largest absolute row sum.
  t.beta = inverse.cwiseAbs().rowwise().sum().maxCoeff();
  t.omega = omega;
  t.eta = (inverse * H).lpNorm<Eigen::Infinity>();
  t.h = t.omega * t.eta;
  if (!std::isfinite(t.h)) t.h = std::numeric_limits<double>::infinity();
  return t;
}

}  // namespace cdpr
