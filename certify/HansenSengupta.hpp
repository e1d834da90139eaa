// An interval linear system A y = fixed (A preconditioned, fixed its right-hand side) solved
// over a box R one row after the other, each row's unknown from its own equation with the
// others over R or over what their rows already proved: the Hansen-Sengupta step (interval
// Gauss-Seidel). Where the rows' quotients all land inside R, a continuous map whose rows are
// those quotients takes the box of the solved rows into itself, so that it holds a solution for
// every A and fixed of the enclosures, and so of a nonlinear system whose slopes A encloses.
// A Krawczyk image fixed + (I - A) R takes (1 - A_ii) R_i in each row instead of dividing by
// A_ii, and loses where A's diagonal is far from 1 (a cable whose tension ranges widely).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "certify/IntervalSystem.hpp"

namespace cdpr {

// The rows in `order`: y_r in (fixed_r - sum_{m != r} A_rm y_m) / A_rr, each y_m already solved
// taken within R_m. Empty where a diagonal entry of A is not certainly positive.
std::optional<IntervalVector> solvedRowByRow(const IntervalMatrix& A, const IntervalVector& fixed,
                                             const IntervalVector& R,
                                             const std::vector<int>& order);
// The same in the rows' own order.
std::optional<IntervalVector> solvedRowByRow(const IntervalMatrix& A, const IntervalVector& fixed,
                                             const IntervalVector& R);

// The Krawczyk image fixed + E R, E = I - A (identityMinus).
IntervalVector krawczykImage(const IntervalVector& fixed, const IntervalMatrix& E,
                             const IntervalVector& R);
IntervalMatrix identityMinus(const IntervalMatrix& A);
IntervalVector negated(const IntervalVector& v);
// Whether <A> u > 0 for u the magnitudes of R (<A> the comparison matrix below), rounded
// outwards: then <A> is a nonsingular M-matrix, every matrix in A is nonsingular, and a system
// whose slopes over R lie in A has at most one solution there.
bool certainlyHMatrix(const IntervalMatrix& A, const IntervalVector& R);

// A's comparison matrix: its diagonal's lower bounds, minus its other entries' magnitudes.
Eigen::MatrixXd comparisonMatrix(const IntervalMatrix& A);

}  // namespace cdpr
