// The inverse-kinematics system of model.md section 3 at a given pose: unknowns
// v = (Fx_1, Fz_1, ..., Fx_n, Fz_n, L0_1, ..., L0_n), scaled as in SquareSystem (forces / Fs,
// lengths / Ls); equations: the 2n Irvine equations, the dof equilibrium equations and one
// equation per closure condition (scaled like the quantity it fixes).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/Closure.hpp"
#include "model/Robot.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

class InverseKinematicsSystem {
 public:
  // The closure must have robot.redundancy() entries; E gives each cable's Young modulus [Pa].
  InverseKinematicsSystem(const Robot& robot, Eigen::VectorXd pose,
                          std::vector<ClosureCondition> closure, std::vector<double> E,
                          Scaling scaling);

  int size() const { return 3 * robot_.cableCount(); }
  std::vector<int> positiveVariables() const;  // every Fx_i and every L0_i
  void residual(const Eigen::VectorXd& v, Eigen::VectorXd& H) const;
  void linearize(const Eigen::VectorXd& v, Eigen::VectorXd& H, Eigen::MatrixXd& J) const;

  const Scaling& scaling() const { return scaling_; }

 private:
  template <int Dof>
  void evaluate(const Eigen::VectorXd& v, Eigen::VectorXd& H, Eigen::MatrixXd* J) const;

  const Robot& robot_;
  Eigen::VectorXd pose_;
  std::vector<ClosureCondition> closure_;
  std::vector<double> E_;
  Scaling scaling_;
};

}  // namespace cdpr
