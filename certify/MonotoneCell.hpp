// The planar robot's branch over a box C of its cables' lengths and moduli, proven in the pose
// alone and without a contraction test, so that it holds where the cables' forces range over
// orders of magnitude (stiff cables with length errors: a cable taut at one corner of C and
// hanging on its own weight at another). No Newton-type operator is involved: only bounds of
// the forces (CableForceBounds.hpp), exclusion, and a lower bound of the stiffness.
//
// With the pose X = (x, z, theta) [m, m, rad], the equilibrium is G(X; p) = 0, G the wrench about
// the platform's origin with every cable's force given by its end point through the one-cable
// inverse (PlanarPoseState.hpp). The cell is a pose box B with:
// - no zero on B's faces for any p in C: each face paved, a piece excluded where the
//   equilibrium has no solution in the cables' force ranges;
// - every zero in B x C regular, -G_X's symmetric part positive definite there
//   (PlanarStiffness.hpp): B paved, each piece either excluded or bounded over the states its
//   equilibrium allows, those cut along the self-stress (the force of the cable that ranges
//   most) until the bound holds;
// - exactly one zero in B at one point of C, the tautest corner: near Newton's point a box where
//   G is strongly monotone holds it (the ball |G| / mu), and every piece of B outside that box
//   is excluded there.
// Each zero then has the same index, the Brouwer degree of G on B is the same for every p in C
// (no zero crosses a face), so every p of C has exactly one zero in B: the branch over C is
// unique in B, and continuous.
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
  // The least lower bound of -G_X's symmetric part over the pieces of B x C that may hold a
  // zero, in the Euclidean norm of (x, z, theta).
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

// The outer cell over its sub-box Q, u (scaled) the branch at mid Q: the same proof, for a cell's
// branch is unique in B over every part of it, with B narrowed to what Q's equilibria can reach
// (the slabs along B's faces where none holds for any p in Q shaved off).
MonotoneCell narrowedCell(const SquareSystem& system, const MonotoneCell& outer,
                          const IntervalParameters& Q, const Eigen::VectorXd& u);

// The cell over P around u (scaled, the branch at mid P); nullopt with the reason when not proven.
std::optional<MonotoneCell> proveMonotoneCell(const SquareSystem& system,
                                              const IntervalParameters& P, const Eigen::VectorXd& u,
                                              std::string* reason = nullptr);

}  // namespace cdpr
