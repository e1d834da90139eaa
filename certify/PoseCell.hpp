// The robot's branch over a box of parameters, proven in the pose alone: the cables' forces are
// eliminated through each cable's inverse, so that the proof sees the robot's stiffness (a sum of
// the cables' bounded, positive stiffnesses) instead of their flexibilities, which grow without
// bound as a stiff cable passes from taut to sagging.
//
//   X(p) in X~ + S d + X''(d) + W,   F_i(p) in Q_i (A_i + S_i d + F_i''(d) + T_i W + Y_i),
//
// X the pose [m, rad], F_i = (Fx_i, Fz_i) [N] = Q_i (a, n) in the cable's chord frame Q_i,
// p = (L0 [m], kappa = 1/E [1/Pa]) per cable (a cable is linear in its compliance), d = p - p~,
// S and S_i the branch's tangent at the box's centre p~, X''(d) and F_i''(d) its second-order
// terms there (on an axis cell; none on a slice), T_i the forces' rate in the pose. Two levels of
// parametric tests prove it, each preconditioned system's rows solved one after the other
// (certify/HansenSengupta; a Krawczyk image where a diagonal is not proven positive):
// - every cable: for every p in P and every offset w in W, exactly one force in its slice solves
//   the cable's two equations (in its chord frame, where a stiff cable's flexibility is not a
//   difference of large numbers); Y_i encloses it;
// - the pose: with those forces, exactly one w in W solves the equilibrium, G(X; p) = 0 (one
//   where C G_X is an H-matrix over W, or the Krawczyk image lies inside W), whose
//   Jacobian is the stiffness G_X = sum_i (d wrench_i / dX + d wrench_i / dF_i K_i dq_i/dX),
//   K_i = D_i^-1 the cable's stiffness over its slice.
// Uniqueness needs no box in the forces: a cable's end point e(F) has the symmetric, positive
// definite Jacobian D (the Irvine flexibility: L0/EA I plus a Gram matrix of the slopes), so e is
// strictly monotone on Fx > 0 and the forces that put a cable's end at a point are unique. A
// solution of the robot whose pose lies in the slice is therefore the proven one.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "certify/BranchTube.hpp"
#include "certify/IntervalSystem.hpp"

namespace cdpr {

// Where a pose cell proves the branch: the parameters p~ + M t for every t in T, in the
// coordinates (L0 [m], kappa [1/Pa]) of every cable (2n of them). An axis-aligned box is M = the
// unit vectors of its sides that are not points; a parallelotope (M's columns along the robot's
// self-stress) lets a cell be thin where the forces change fast and wide where they do not.
struct ParameterCell {
  IntervalParameters hull;        // encloses the cell; the other parameters are points
  CableParameters centre;         // p~, where the branch is solved
  Eigen::MatrixXd directions;     // M: 2n x m
  std::vector<Interval> extents;  // T (m), around 0
  // The cell is the part of p~ + M T inside its hull (a slice of a box): M's columns may then be
  // redundant (the thin directions and the box's own offsets projected off them), and the proof
  // encloses what is linear in the parameters both along M and over the hull.
  bool sliced = false;
};
// The box P as a cell, centred at mid P.
ParameterCell axisCell(const IntervalParameters& P);
// The part of the parallelotope p~ + M T inside the box `within` (a slice of it), the other
// parameters as there; invalid_argument when it misses the box.
ParameterCell parallelotopeCell(const IntervalParameters& within, const CableParameters& centre,
                                const Eigen::MatrixXd& M, const std::vector<Interval>& T);

// A quadratic form in the offsets d of some parameter coordinates, 1/2 sum_kl V_kl d_k d_l (k, l
// over `along`): V's columns are the pairs k <= l in the order (0, 0), (0, 1), ..., (1, 1), ...
// (a pair k != l stands for both its orders), its rows the form's components. None when V has no
// columns.
struct PairForm {
  std::vector<int> along;
  Eigen::MatrixXd V;
  bool empty() const { return V.cols() == 0; }
  // Encloses the form over the offsets d (every coordinate's; those not along are ignored).
  IntervalVector over(const std::vector<Interval>& d) const;
  // The same at point offsets.
  Eigen::VectorXd at(const Eigen::VectorXd& d) const;
};

struct PoseCell {
  IntervalParameters box;           // P, the hull of the cell it was proven on (ParameterCell)
  std::vector<double> coordinates;  // p~ in (L0, kappa), kappa~ = 1 / E~
  Eigen::VectorXd X;                // X~, the pose at p~ [m, rad]
  Eigen::MatrixXd S;                // dX/dp at p~: dof x 2n, columns L0_1..L0_n, kappa_1..kappa_n
  // The branch's second derivatives at p~ along the cell's coordinates [m, rad per unit^2], when
  // the cell predicts the branch to second order (an axis cell): X~ + S d + curve(d) + W.
  PairForm curve;
  IntervalVector W;         // proven remainder: every pose of the slice lies here
  IntervalVector uniqueIn;  // the remainder the pose's test was applied to
  Eigen::MatrixXd C;        // ~ G_X(X~, p~)^-1
  // Every cable's forces in its chord frame: (Fx, Fz) = Q (a, n),
  //   (a, n)(p) in A + S (p - p~) + curve(p - p~) + T W + Y.
  struct Cable {
    Eigen::Matrix2d Q;  // the chord frame at p~
    Eigen::Vector2d A;  // (a, n) at p~ [N]
    Eigen::MatrixXd S;  // d(a, n)/dp at p~: 2 x 2n
    PairForm curve;     // its second derivatives at p~ along the same coordinates as the pose's
    Eigen::MatrixXd T;  // d(a, n)/dX at p~: 2 x dof
    IntervalVector Y;   // proven remainder (2)
  };
  std::vector<Cable> cables;

  // p - p~ over the sub-box Q, in (L0, kappa).
  std::vector<Interval> offsets(const IntervalParameters& Q) const;
  // Encloses the pose [m, rad] and every cable's forces [N] for every p in the sub-box Q.
  IntervalVector pose(const IntervalParameters& Q) const;
  std::vector<std::array<Interval, 2>> forces(const IntervalParameters& Q) const;
  // The same as scaled unknowns of the square system (SquareSystem's order).
  IntervalVector enclosure(const SquareSystem& system, const IntervalParameters& Q) const;
  // The cell's prediction of the scaled unknowns at p (the tangent and curve).
  Eigen::VectorXd predict(const SquareSystem& system, const CableParameters& p) const;
  // Whether every solution in the scaled box U at the point q of the cell's box is the cell's:
  // U's pose lies where the cell proved its pose unique and U's horizontal forces are positive.
  bool uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                const IntervalVector& U) const;
};

// Proves the branch over P around uTilde (the scaled solution at mid P); nullopt with the
// reason in *failure when a cable's or the pose's test does not contract, the slice
// takes a cable's Fx to 0, or the stiffness is singular.
std::optional<PoseCell> provePoseCell(const SquareSystem& system, const IntervalParameters& P,
                                      const Eigen::VectorXd& uTilde,
                                      TubeFailure* failure = nullptr);
// The same over a cell of parameters; box() is then the cell's hull, where it holds only on the
// cell itself.
std::optional<PoseCell> provePoseCell(const SquareSystem& system, const ParameterCell& cell,
                                      const Eigen::VectorXd& uTilde,
                                      TubeFailure* failure = nullptr);

// Encloses du/dp (N x 2n, scaled unknowns per parameter unit, H_p's columns) over the sub-box Q
// of the cell's box: the linear Krawczyk iteration on the pose's stiffness, the forces by their
// cables' stiffnesses; nullopt if it does not contract.
std::optional<IntervalMatrix> poseSensitivity(const SquareSystem& system, const PoseCell& cell,
                                              const IntervalParameters& Q);

}  // namespace cdpr
