// The parametric Krawczyk operator of model.md section 4b:
//   K(U, P) = u~ - C H(u~, P) + (I - C H_u(U, P)) (U - u~),  u~ = mid U, C ~ H_u(u~, mid P)^-1.
// K inside the interior of U proves that for every p in P the system has exactly one solution
// in U, and that it lies in K. K not meeting U proves that U holds no solution for any p in P.
#pragma once

#include <Eigen/Core>
#include <optional>

#include "certify/IntervalSystem.hpp"

namespace cdpr {

struct KrawczykResult {
  enum class Outcome { Proven, NoSolution, Inconclusive };
  Outcome outcome = Outcome::Inconclusive;
  IntervalVector box;        // U: when proven, each p in P has exactly one solution in it
  IntervalVector enclosure;  // K(U) ∩ U: every solution in U for p in P lies here
  bool proven() const { return outcome == Outcome::Proven; }
};

KrawczykResult krawczykTest(const SquareSystem& system, const IntervalVector& U,
                            const IntervalParameters& P);

// A box around uStar (a solution at mid P, scaled) that Krawczyk proves for all of P, found by
// epsilon-inflation from a first radius predicted by the sensitivity du/dp, then tightened by
// applying Krawczyk to its own enclosure; nullopt when none of the boxes tried is proven.
std::optional<KrawczykResult> encloseSolutions(const SquareSystem& system,
                                               const Eigen::VectorXd& uStar,
                                               const IntervalParameters& P);

// Encloses the solution Y of A Y = B for every A, B in their boxes, given as M = I - C A and
// CB = C B (C a point preconditioner): the linear Krawczyk iteration Y <- -CB + M Y from
// `guess` widened by 10 %, inflated while it does not map into its interior; nullopt when it
// does not within 30 iterations. The sensitivities du/dp of the branch's proofs.
std::optional<IntervalMatrix> linearKrawczyk(const IntervalMatrix& M, const IntervalMatrix& CB,
                                             const Eigen::MatrixXd& guess);

}  // namespace cdpr
