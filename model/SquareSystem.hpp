// The direct-kinematics square system H(u; p) = 0 of model.md section 3, and its derivatives.
//
// Unknowns u = (pose, Fx_1, Fz_1, ..., Fx_n, Fz_n); equations: the 2n Irvine equations (cable by
// cable, x then z) followed by the dof equilibrium equations (CableTerms.hpp component order).
// Both are scaled, so that Newton and the convergence tests behave alike for 1 N or 1e5 N forces:
//   u_s = (positions / Ls, angles, forces / Fs),  H_s = (lengths / Ls, forces / Fs, moments / (Fs
//   Ls)).
// Every method takes and returns scaled u and H; parameters p stay in physical units.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/CableParameters.hpp"
#include "model/Robot.hpp"

namespace cdpr {

struct Scaling {
  double length = 1.0;  // Ls [m]
  double force = 1.0;   // Fs [N]
};

// Pose and cable forces at B (model.md: Fx_i > 0 horizontal, Fz_i vertical), physical units.
struct Configuration {
  Eigen::VectorXd pose;
  Eigen::Matrix<double, Eigen::Dynamic, 2> forces;
};

// Second derivatives of the square system, cable by cable: entry (c, o) is the Hessian of output o
// of cable c (o = 0, 1: its Irvine residuals; then its wrench components) with respect to that
// cable's local variables (pose, then Fx_c, Fz_c, and with parameters also L0_c [m], E_c [Pa]
// and, when the parameters vary the geometry, the cable's mounting and the centre of mass: see
// SquareSystemAssembly.hpp), the unknowns scaled, divided by the row scale. Every other second
// derivative of H is zero.
struct CableHessians {
  int dof = 0;
  int cables = 0;
  int outputs = 0;              // dof + 2 outputs per cable
  int locals = 0;               // dof + 2 local unknowns, then the parameters' when asked
  std::vector<double> hessian;  // block e = c * outputs + o: locals^2 entries, row-major
  std::vector<int> row;         // the row of H of each block
  // With the parameters: cable by cable, the H_p column of each parameter local (locals from
  // dof + 2 on).
  std::vector<int> parameterColumn;
  int columnOf(int cable, int local) const {
    return parameterColumn[static_cast<std::size_t>(cable * (locals - dof - 2) + local - dof - 2)];
  }
};

class SquareSystem {
 public:
  SquareSystem(const Robot& robot, Scaling scaling);

  int size() const { return dof_ + 2 * cables_; }
  int dof() const { return dof_; }
  int cableCount() const { return cables_; }
  const Robot& robot() const { return robot_; }
  const Scaling& scaling() const { return scaling_; }

  Eigen::VectorXd toScaled(const Configuration& c) const;
  Configuration fromScaled(const Eigen::VectorXd& u) const;
  // Indices of u that must stay positive: the Fx_i.
  std::vector<int> positiveVariables() const;

  void residual(const Eigen::VectorXd& u, const CableParameters& p, Eigen::VectorXd& H) const;
  // H, H_u and, if Hp is given, H_p with respect to (L0_1..L0_n [m], E_1..E_n [Pa]), then the
  // offsets p has (CableParametersOf: the load's mass [kg] and wrench [N], [N m], the geometry's
  // points [m] and densities [kg/m]).
  void linearize(const Eigen::VectorXd& u, const CableParameters& p, Eigen::VectorXd& H,
                 Eigen::MatrixXd& Hu, Eigen::MatrixXd* Hp = nullptr) const;
  // H_p dp, the change of H along a direction dp of the parameters (H_p's columns, physical
  // units): one directional derivative, not the whole H_p.
  Eigen::VectorXd parameterDerivative(const Eigen::VectorXd& u, const CableParameters& p,
                                      const Eigen::VectorXd& dp) const;
  // Second derivatives of every cable's terms with respect to its local unknowns, in scaled
  // variables and scaled rows (see CableHessians).
  CableHessians cableHessians(const Eigen::VectorXd& u, const CableParameters& p,
                              bool withParameters = false) const;

  // Scale factors: physical = scaled * columnScale (u); scaled = physical / rowScale (H).
  double columnScale(int j) const;
  double rowScale(int i) const;

 private:
  template <int Dof, int Locals, bool WithGeometry>
  CableHessians cableHessiansImpl(const Eigen::VectorXd& u, const CableParameters& p) const;

  const Robot& robot_;
  Scaling scaling_;
  int dof_;
  int cables_;
};

}  // namespace cdpr
