// The Kantorovich test of model.md section 4a.
//
// Classical form: beta >= |H_u(u0)^-1|, eta >= |H_u(u0)^-1 H(u0)|, gamma a Lipschitz constant of
// H_u on a ball around u0, h = beta gamma eta <= 1/2. The test below uses its affine-covariant
// form (Deuflhard and Heindl, 1979): with omega a Lipschitz constant of H_u(u0)^-1 H_u,
// h = omega eta <= 1/2 proves the same (Newton from u0 converges to a solution, unique in the
// ball of radius uniquenessRadius). Since omega <= beta gamma it accepts every step the classical
// test accepts, and it does not depend on how the equations are scaled.
//
// The theorem holds in any norm. The one used is |T^-1 du|_inf for a NormFrame T that measures
// each unknown by how much the step is expected to change it (see Continuation.cpp).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/SquareSystem.hpp"

namespace cdpr {

// A block-diagonal frame T of the scaled unknowns: a diagonal pose block, then one invertible
// 2x2 block per cable's (Fx, Fz).
struct NormFrame {
  Eigen::VectorXd poseWeights;
  std::vector<Eigen::Matrix2d> forceBlocks;

  Eigen::VectorXd toFrame(const Eigen::VectorXd& du) const;  // T^-1 du
  Eigen::MatrixXd toFrame(const Eigen::MatrixXd& M) const;   // T^-1 M
};

struct KantorovichTest {
  double beta = 0, eta = 0;  // the classical constants (beta reported only)
  double omega = 0;          // affine-covariant Lipschitz constant, <= beta gamma
  double h = 0;              // omega eta
  bool passed() const { return h <= 0.5; }
  // Radius around u0 (in the frame's norm) containing the solution, and the radius within
  // which it is unique.
  double existenceRadius() const;
  double uniquenessRadius() const;
};

// The part of omega that does not depend on the frame: for every row l of M = H_u(u0)^-1 and
// every cable c, G(l, c) = sum_o M(l, row(c, o)) hessian(c, o).
struct ContractedHessians {
  int dof = 0, cables = 0;
  std::vector<double> G;  // block l * cables + c: (dof + 2)^2 entries, row-major
};
ContractedHessians contractHessians(const CableHessians& h, const Eigen::MatrixXd& M);

// omega = max_i sum_j sum_k |sum_r Mw_ir d^2 H_r / dw_j dw_k| in the coordinates w = T^-1 du,
// Mw = T^-1 H_u(u0)^-1: the Lipschitz constant of Mw H_u in the limit of a small ball.
double newtonLipschitzEstimate(const ContractedHessians& g, const NormFrame& T);

// Mw = T^-1 H_u(u0)^-1, H = H(u0), omega in the same norm (newtonLipschitzEstimate, times a
// safety factor while it is an estimate).
KantorovichTest kantorovichTest(const Eigen::MatrixXd& Mw, const Eigen::VectorXd& H, double omega);

}  // namespace cdpr
