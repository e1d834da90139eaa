#include "certify/CableFrames.hpp"

#include <cmath>

#include "model/CableTerms.hpp"

namespace cdpr {

CableFrames CableFrames::at(const SquareSystem& system, const Eigen::VectorXd& u,
                            const CableParameters& p) {
  const int N = system.size(), dof = system.dof();
  const Configuration c = system.fromScaled(u);
  CableFrames f;
  f.T = Eigen::MatrixXd::Identity(N, N);
  f.R = Eigen::MatrixXd::Identity(N, N);
  for (int i = 0; i < system.cableCount(); ++i) {
    const double w = weightPerLength(system.robot(), i, p);
    const double slope = (c.forces(i, 1) - 0.5 * w * p.L0[i]) / c.forces(i, 0);
    const double r = std::sqrt(1 + slope * slope);
    Eigen::Matrix2d Q;
    Q << 1 / r, -slope / r, slope / r, 1 / r;
    f.Q.push_back(Q);
    f.T.block(dof + 2 * i, dof + 2 * i, 2, 2) = Q;
    f.R.block(2 * i, 2 * i, 2, 2) = Q.transpose();
  }
  return f;
}

}  // namespace cdpr
