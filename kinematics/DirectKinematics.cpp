#include "kinematics/DirectKinematics.hpp"

namespace cdpr {

NewtonSystem newtonSystem(const SquareSystem& system, const CableParameters& p) {
  return {[&system, &p](const Eigen::VectorXd& u, Eigen::VectorXd& H) { system.residual(u, p, H); },
          [&system, &p](const Eigen::VectorXd& u, Eigen::VectorXd& H, Eigen::MatrixXd& J) {
            system.linearize(u, p, H, J);
          },
          system.positiveVariables()};
}

NewtonReport solveDirectKinematics(const SquareSystem& system, const CableParameters& p,
                                   Eigen::VectorXd& u, const NewtonOptions& options) {
  return dampedNewton(newtonSystem(system, p), u, options);
}

}  // namespace cdpr
