// The Kantorovich test of model.md section 4a, in the infinity norm of the scaled variables.
//
// Classical form: beta >= |H_u(u0)^-1|, eta >= |H_u(u0)^-1 H(u0)|, gamma a Lipschitz constant of
// H_u on a ball around u0, h = beta gamma eta <= 1/2. The test below uses its affine-covariant
// form (Deuflhard and Heindl, 1979): with omega a Lipschitz constant of H_u(u0)^-1 H_u,
// h = omega eta <= 1/2 proves the same (Newton from u0 converges to a solution, unique in the
// ball of radius uniquenessRadius). Since omega <= beta gamma it accepts every step the classical
// test accepts, and it does not depend on how the equations are scaled, which matters for stiff
// cables whose force unknowns are nearly undetermined by lengths.
#pragma once

#include <Eigen/Core>

namespace cdpr {

struct KantorovichTest {
  double beta = 0, eta = 0;  // the classical constants
  double omega = 0;          // affine-covariant Lipschitz constant, <= beta gamma
  double h = 0;                         // omega eta
  bool passed() const { return h <= 0.5; }
  // Radius around u0 containing the solution, and the radius within which it is unique.
  double existenceRadius() const;
  double uniquenessRadius() const;
};

// inverse = H_u(u0)^-1, H = H(u0), omega as above (SquareSystem::newtonLipschitzEstimate, times a
// safety factor while it is an estimate).
KantorovichTest kantorovichTest(const Eigen::MatrixXd& inverse, const Eigen::VectorXd& H,
                                double omega);

}  // namespace cdpr
