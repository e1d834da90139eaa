// What the pose-only proof (PoseCell.hpp) evaluates in intervals: each cable's geometry and
// wrench over a box of poses and forces, its flexibility and stiffness in its chord frame, and
// the robot's stiffness with every cable's forces eliminated. Physical units: pose [m, rad],
// forces [N], wrench [N, N m] about the centre of mass in CableTerms' component order.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "certify/IntervalSystem.hpp"

namespace cdpr {

// Cable i's end point with the pose in X.
struct CableEnd {
  Interval h, v;     // from the winch: horizontal distance, height [m]
  IntervalMatrix J;  // 2 x dof: d(h, v)/dX
};

// Cable i with the pose in X and its forces at B in (Fx, Fz).
struct CableGeometry {
  CableEnd end;
  IntervalMatrix wrenchX;  // dof x dof: d(wrench)/dX at fixed forces
  IntervalMatrix wrenchF;  // dof x 2: d(wrench)/d(Fx, Fz)
  IntervalVector wrench;   // dof
};

// Every cable's geometry over one box X of poses. The platform's placement, whose rotation
// (interval sines and cosines with their derivatives) costs most of a cable's geometry, is made
// once for all cables and all their force boxes.
class PoseGeometry {
 public:
  // withHessians: also the placement's second derivatives, for hessians().
  PoseGeometry(const Robot& robot, const IntervalVector& X, bool withHessians = false);
  CableGeometry cable(int i, const Interval& Fx, const Interval& Fz) const;
  // Its end point alone (no wrench), which does not depend on the forces: for the cable's
  // tests, which try several force boxes at one box of poses.
  CableEnd end(int i) const;
  // Second derivatives of cable i's end-point geometry and wrench with respect to (X, Fx, Fz):
  // (dof + 2) x (dof + 2) matrices for h, v, then each wrench component.
  std::vector<IntervalMatrix> hessians(int i, const Interval& Fx, const Interval& Fz) const;

  // The placement's second derivatives along the columns of `directions` (dof x m, at most
  // maxDirections(dof) of them: the jets' size), for pairDerivatives().
  PoseGeometry(const Robot& robot, const IntervalVector& X, const Eigen::MatrixXd& directions);
  static int maxDirections(int dof) { return dof + 2; }
  // Cable i's second derivatives along every pair a <= b of those directions, its forces moving
  // along forceRates (2 x m [N per unit]): for h, v, then each wrench component, the pairs in the
  // order (0, 0), (0, 1), ..., (0, m - 1), (1, 1), ... Second-order jets seeded along the
  // directions give them directly: cheaper than the Hessians above, and narrower than those
  // contracted with the directions.
  std::vector<std::vector<Interval>> pairDerivatives(int i, const Interval& Fx, const Interval& Fz,
                                                     const Eigen::MatrixXd& forceRates) const;

  struct Placements;  // the placement in first- and second-order duals, per dof

 private:
  std::shared_ptr<const Placements> placements_;
};

// Cable i over a box of its forces (a, n) in the chord frame Q ((Fx, Fz) = Q (a, n)) and of its
// parameters:
// the derivatives of its rotated end point Q^T e(F; L0, E A) with respect to (a, n) (the
// flexibility D [m/N]), L0 [1] and the compliance kappa = 1/E [m Pa] (in which the cable is
// linear), and the stiffness K = D^-1 [N/m] by the Schur
// complement of D's large entry (no cancellation between its products). valid is false when a
// force box reaches Fx <= 0 or D is not proven positive definite.
struct RotatedCable {
  bool valid = false;
  IntervalMatrix D{2, 2}, K{2, 2};
  Interval dL0[2], dKappa[2];
};
// Without parameterRates, dL0 and dKappa are the whole line (rotatedIrvineGradient). direction
// encloses n / a over the forces where it is known tighter than from their box (a cell's forces
// are an affine form, rotatedForceDirection).
RotatedCable rotatedCable(const Robot& robot, int i, const Interval& a, const Interval& n,
                          const Interval& L0, const Interval& kappa, const Eigen::Matrix2d& Q,
                          bool parameterRates = true,
                          const Interval& direction = Interval::entire());

// The robot's stiffness over boxes, with the forces eliminated:
//   G_X = sum_i wrenchX_i + (wrenchF_i Q_i) K_i (Q_i^T J_i)              (dof x dof)
//   G_p = sum_i (wrenchF_i Q_i) K_i (-dL0_i, -dKappa_i) in columns i, n + i   (dof x 2n)
// and what each cable's force rates are made of (its rotated forces move by K_i Q_i^T J_i per
// unit of pose).
struct PoseStiffness {
  // G_X, and C G_X and C G_p for a point preconditioner C (dof x dof), formed on demand from the
  // cables kept below with C applied to each cable's wrench directions before their product with
  // its stiffness, an interval matrix: tighter than C times the sums over the cables.
  IntervalMatrix GX() const;
  IntervalMatrix preconditionedGX(const Eigen::MatrixXd& C) const;
  IntervalMatrix preconditionedGp(const Eigen::MatrixXd& C) const;
  // (G_X S + G_p) M for a point tangent S (dof x 2n) along the parameter directions M (2n x m,
  // a cell's), summed cable by cable as
  //   sum_i wrenchX_i S M + (wrenchF_i Q_i) K_i (Q_i^T J_i S M - the cable's own rates along M):
  // the product G_X S and G_p nearly cancel at the centre, and each cable's bracket is what
  // stays of the cable's stretch along the tangent, so the intervals widen a small term only.
  IntervalMatrix alongTangent(const Eigen::MatrixXd& S, const Eigen::MatrixXd& M) const;

  struct Cable {
    int index = 0;  // i
    IntervalMatrix wrenchX, wrenchFQ, K, QtJ;
    Interval dL0[2], dKappa[2];
    // The cable's rotated force rates along the parameters, K (Q^T J dX - its own rates in
    // columns i, n + i), for the pose's rates dX (dof x 2n).
    IntervalMatrix forceRates(const Eigen::MatrixXd& dX) const;
    IntervalMatrix forceRates(const IntervalMatrix& dX) const;

   private:
    friend struct PoseStiffness;
    // K (z - the cable's own rates), its own rates along the parameter directions (the unit
    // vectors where there are none: z has a column per parameter then).
    IntervalMatrix stretchRates(IntervalMatrix z, const Eigen::MatrixXd* directions) const;
  };
  std::vector<Cable> cables;
};
PoseStiffness poseStiffness(const std::vector<CableGeometry>& geometry,
                            const std::vector<RotatedCable>& cables,
                            const std::vector<Eigen::Matrix2d>& frames);

// The wrench that does not come from the cables (weight, external wrench), as points.
IntervalVector appliedWrenchOf(const Robot& robot);

// Interval matrix products, rounded outward.
IntervalMatrix product(const IntervalMatrix& A, const IntervalMatrix& B);
IntervalMatrix pointMatrix(const Eigen::MatrixXd& A);

}  // namespace cdpr
