// The robot's branch to second order over a cell of parameters, for a pose cell that predicts it
// so: the branch's second derivatives at the cell's centre, and a cable's elastic stretch along
// the predicted branch, taken as the polynomial in the offsets it is. An internal header of
// certify/.
#pragma once

#include <Eigen/Core>
#include <Eigen/LU>
#include <array>
#include <vector>

#include "certify/IntervalSystem.hpp"
#include "certify/PoseCell.hpp"

namespace cdpr {

// The branch's second derivatives U''_ab (system.size() x m(m+1)/2, scaled unknowns per unit of
// the directions squared, the pairs a <= b in pairColumn's order) at its solution u of the
// parameters `centre`, along the parameter directions M (2n x m, in (L0 [m], kappa [1/Pa])) whose
// tangent is Ut = du/dt (system.size() x m): H_u U''_ab = -H''(z_a, z_b) with z_a = (Ut_a, M_a),
// H'' by central differences of H's Jacobian along each z_b, steps of 1 % of each extent's
// half-width. Hu is H_u's factorization at (u, centre). In doubles: a prediction, not a proof.
Eigen::MatrixXd branchSecondDerivatives(const SquareSystem& system, const Eigen::VectorXd& u,
                                        const CableParameters& centre, const Eigen::MatrixXd& M,
                                        const std::vector<Interval>& extents,
                                        const Eigen::MatrixXd& Ut,
                                        const Eigen::PartialPivLU<Eigen::MatrixXd>& Hu);

// A cable's elastic stretch along a predicted branch in its chord frame Q, Q^T e_el [m] with
//   e_el = kappa / A (L0 Fx, L0 Fz - w L0^2 / 2),
// kappa = kappa~ + K t [1/Pa] and L0 = L0~ + L t [m] linear in the offsets t along the cell's m
// directions, and the forces at B F = F~ + F1 t + F2(t) [N] in the axes, F2 the curve's quadratic
// form: a polynomial of degree four in t. Its second-order terms are exact at every offset, so
// that a cell's pairs take them as points; the third and fourth are enclosed as products of the
// pieces' ranges.
struct ElasticStretch {
  Interval kappa, L0;           // at the centre
  double area = 0, weight = 0;  // A [m^2], w [N/m]
  Eigen::VectorXd K, L;         // m
  std::array<Interval, 2> F;    // F~
  Eigen::MatrixXd F1;           // 2 x m
  PairForm F2;                  // 2 rows, along the m directions
  Eigen::Matrix2d Q;

  // The second derivatives along every pair a <= b of the directions (pairColumn's order), those
  // of kappa~ L0~ F2 + kappa~ L1 F1 + L0~ K1 F1 + F~ K1 L1 and, in z, of
  // -w/2 (kappa~ L1^2 + 2 L0~ K1 L1) (K1 = K t, L1 = L t), over A, rotated.
  std::vector<IntervalVector> pairs() const;
  // The third- and fourth-order terms over the offsets t: (kappa~ L1 + L0~ K1 + K1 L1) F2 +
  // K1 L1 F1 and, in z, -w/2 K1 L1^2, over A, rotated.
  IntervalVector beyondSecondOrder(const std::vector<Interval>& t) const;
};

}  // namespace cdpr
