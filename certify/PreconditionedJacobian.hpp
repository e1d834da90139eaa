// The matrices of the Krawczyk operator, with the preconditioner C applied inside the centered
// (mean-value) forms:
//   I - C H_u(U, P)  in  I - C H_u(u~, p~) - sum_v [C d(H_u)/dv (U, P)] (V_v - v~_v),
//   C H(u~, P)       in  C H(u~, p~) + sum_p [C dH/dp (u~, P)] (P_p - p~_p),
// v running over the unknowns and the cable parameters. Multiplying first and enclosing after
// keeps what the rows of H share: a stiff cable's x and z equations change together, and C, an
// inverse of an ill-conditioned H_u, turns entrywise widths of H_u into widths |C| rad(H_u) that
// no single point of the box has. The second derivatives are interval duals; their
// overestimation is multiplied by the box's radius.
#pragma once

#include <Eigen/Core>

#include "certify/CableFrames.hpp"
#include "certify/IntervalSystem.hpp"

namespace cdpr {

// Second derivatives of H over U x P, one matrix per variable v (the N scaled unknowns, then
// L0_1..L0_n [m], then E_1..E_n [Pa]): dHu[v] = d(H_u)/dv (N x N), dHp[v] = d(H_p)/dv (N x 2n).
struct SecondDerivatives {
  std::vector<IntervalMatrix> dHu, dHp;
};
SecondDerivatives secondDerivatives(const SquareSystem& system, const IntervalVector& U,
                                    const IntervalParameters& P, bool withIrvine = true);

// The same in the cables' frames (CableFrames): rows R H, unknowns v with u = T v, and the cables'
// compliances kappa_i = 1/E_i [1/Pa] in place of E_i (the cable is linear in them); U is the box
// of the (unrotated) unknowns, P of the parameters; the variables' order as above.
// The tube's shape (BranchTube): its centre u~ and its offsets in the frames, v = S d + W; each
// cable's force box is cut in pieces along the cable's own axes, where the tube is long or thin.
struct TubeShape {
  Eigen::VectorXd center;
  IntervalVector offsets;
};
SecondDerivatives secondDerivativesInFrames(const SquareSystem& system, const IntervalVector& U,
                                            const IntervalParameters& P, const CableFrames& frames,
                                            const TubeShape& shape);

// C A for a point matrix C, rounded outward.
IntervalMatrix times(const Eigen::MatrixXd& C, const IntervalMatrix& A);
// A T for a point matrix T, rounded outward.
IntervalMatrix timesRight(const IntervalMatrix& A, const Eigen::MatrixXd& T);

// I - C H_u(U, P); the centre is (mid U, mid P).
IntervalMatrix contractionEnclosure(const SquareSystem& system, const IntervalVector& U,
                                    const IntervalParameters& P, const Eigen::MatrixXd& C);

// C H(u~, P) for the point u~.
IntervalVector preconditionedResidual(const SquareSystem& system, const Eigen::VectorXd& uTilde,
                                      const IntervalParameters& P, const Eigen::MatrixXd& C);

}  // namespace cdpr
