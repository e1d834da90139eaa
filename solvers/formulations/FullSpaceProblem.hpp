// The full-space description of one extremum, built from the model, for the backends that take
// equality constraints (Ipopt, NLopt SLSQP): variables x = (u, y), u the scaled unknowns of
// SquareSystem and y the box coordinates scaled to [0, 1]; objective s q(u, p(y)) with s = +1 for
// a minimum and -1 for a maximum (both backends minimise); constraints H(u; p(y)) = 0; bounds
// Fx >= kPullingForce on the cables' horizontal forces and 0 <= y <= 1. With a region of nominal
// states the reference's unknowns join them, x = (u, u_ref, y), with H(u_ref; p_ref(y)) = 0
// (p_ref: the region's lengths, the rest nominal) and a pose error q = X_k(u) - X_k(u_ref).
// Every derivative is the model's own (forward AD): the gradient, the dense Jacobian and the
// Hessian of the Lagrangian. Evaluations are counted into the solution the backend returns.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/SquareSystem.hpp"
#include "solvers/Solver.hpp"

namespace cdpr {

constexpr double kPullingForce = 1e-9;  // scaled: the lower bound of every Fx

class FullSpaceProblem {
 public:
  FullSpaceProblem(const ExtremumQuery& query, ExtremumSolution& counts);

  int variables() const { return Y_ + np_; }
  int constraints() const { return Y_; }
  // Bounds of x; an unbounded side is +-infinity.
  void bounds(std::vector<double>& lower, std::vector<double>& upper) const;
  // The start: the query's point and the branch's unknowns there (a feasible start).
  std::vector<double> start();

  // The objective and, if asked, its gradient; counted as an objective evaluation unless only
  // the gradient is wanted.
  double objective(const double* x, double* gradient, bool valueWanted = true);
  void constraintValues(const double* x, double* g);
  // The Jacobian of the constraints, dense, row-major (constraints x variables).
  void constraintJacobian(const double* x, double* jacobian);
  // sigma * Hessian of the objective + sum_i lambda_i Hessian of H_i, dense. Not assembled over
  // an IK family (its lengths' second derivatives are not the model's): exactHessian() is false.
  bool exactHessian() const { return exactHessianFor(problem_); }
  static bool exactHessianFor(const ExtremaProblem& problem) {
    return problem.box.family() == nullptr;
  }
  Eigen::MatrixXd lagrangianHessian(const double* x, double sigma, const double* lambda);

  // Fills the solution's point, unknowns and value from x.
  void finish(const double* x, ExtremumSolution& s) const;

 private:
  // The branch's unknowns and parameters at x; with a region, the reference's too.
  struct Point {
    Eigen::VectorXd u, uRef;
    CableParameters p, pRef;
    std::vector<double> slope;  // the IK family's at the point (ParameterBox::familySlope)
  };
  Point split(const double* x) const;
  // The second derivatives of one system's equations (the branch's, or the reference's) times
  // their multipliers, added into the Lagrangian: unknowns from column `first`, box coordinates
  // as `moves` says (each box coordinate moving that system's parameters).
  void addConstraintHessian(const Eigen::VectorXd& u, const CableParameters& p,
                            const double* lambda, int first, bool reference,
                            Eigen::MatrixXd& lagrangian) const;
  // Whether the quantity is measured from the reference (a pose error over a region), and the
  // pose it is measured from.
  bool fromReference() const;
  Eigen::VectorXd measuredFrom(const Point& at) const;
  // Whether box coordinate b moves the system's parameters (the reference moves with the
  // region's coordinates only).
  bool moves(int b, bool reference) const;
  Eigen::MatrixXd objectiveHessian(const Eigen::VectorXd& u, const CableParameters& p) const;
  // From (u, L0_1..n, E_1..n) to the variables x.
  Eigen::MatrixXd reduceToBox(const Eigen::MatrixXd& full) const;

  const ExtremumQuery& q_;
  ExtremumSolution& s_;
  const ExtremaProblem& problem_;
  SquareSystem system_;
  int N_, np_;
  bool region_;
  int Y_;  // where the box coordinates start in x: after u, and u_ref with a region
  double sign_;
};

}  // namespace cdpr
