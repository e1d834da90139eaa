// The planar robot's branch over a box C of its cables' lengths and moduli, proven in the pose
// alone and without a contraction test, so that it holds where the cables' forces range over
// orders of magnitude (stiff cables with length errors: a cable taut at one corner of C and
// hanging on its own weight at another).
//
// With the pose X = (x, z, theta) [m, m, rad], the equilibrium is G(X; p) = 0, G the generalized
// force (the wrench about the platform's origin P, every cable's force given by its end point
// through the one-cable inverse). The robot is conservative, so -G_X is the Hessian of its
// potential energy: sum_i J_i^T K_i J_i, K_i the cable's stiffness (the inverse of its symmetric
// positive definite flexibility), plus sum of f . (R b) over the forces on the platform, from the
// platform's turning. The cell is a pose box B with:
// - -G_X's symmetric part >= mu I > 0 on B x C (mu from a Loewner lower bound of every K_i over
//   its forces' range, which a force range of orders of magnitude only lowers): G(., p) is then
//   strongly monotone on B, with at most one zero, for every p in C;
// - no zero on B's faces for any p in C (each face paved; a piece is excluded when the
//   equilibrium has no solution in the cables' force ranges, CableForceBounds.hpp);
// - a zero inside B at C's centre (within |G(X*)| / mu of the point X* Newton finds).
// The zeros' count in B is then the same for every p in C (Brouwer degree, no zero crosses a
// face), so each p has exactly one: the branch over C is unique in B and continuous.
#pragma once

#include <Eigen/Core>
#include <array>
#include <optional>
#include <string>

#include "certify/IntervalSystem.hpp"

namespace cdpr {

struct MonotoneCell {
  IntervalParameters box;        // C: lengths [m] and moduli [Pa]
  std::array<Interval, 3> pose;  // B: (x, z, theta) [m, m, rad]
  // Lower bound of -G_X's symmetric part over B x C, in the Euclidean norm of (x, z, theta).
  double stiffness = 0;
  Eigen::VectorXd centre;  // scaled u at mid C
  Eigen::MatrixXd slope;   // du/dp there: scaled u per unit of (L0 [m], E [Pa])
  long facePieces = 0;     // pieces of B's faces excluded

  // A point estimate of u (scaled) at p: the branch followed from the centre, else first order.
  Eigen::VectorXd predict(const SquareSystem& system, const CableParameters& p) const;
  Eigen::VectorXd firstOrder(const CableParameters& p) const;
  // Encloses u (scaled) for every p in Q, a sub-box of C: at a point, tightly (the branch's point
  // found by Newton and the ball |G| / mu around it); else B with the forces it allows.
  IntervalVector enclosure(const SquareSystem& system, const IntervalParameters& Q) const;
  // Whether every solution in U (scaled) at the point q of C is this cell's: U's pose lies in B.
  bool uniqueAt(const SquareSystem& system, const IntervalParameters& q,
                const IntervalVector& U) const;
};

// Whether the cell applies: a planar robot, a box of lengths and moduli alone.
bool monotoneCellApplies(const SquareSystem& system, const IntervalParameters& P);

// The cell over P around u (scaled, the branch at mid P); nullopt with the reason when not proven.
std::optional<MonotoneCell> proveMonotoneCell(const SquareSystem& system,
                                              const IntervalParameters& P, const Eigen::VectorXd& u,
                                              std::string* reason = nullptr);

}  // namespace cdpr
