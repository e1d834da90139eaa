// The square system H(u; p) evaluated in intervals: enclosures of H and of its Jacobians over a
// box of unknowns U (scaled, as SquareSystem) and a box of cable parameters P. Every translation
// unit that evaluates the model in intervals includes this header, so that it sees the cable's
// tight enclosures (IrvineEnclosure.hpp) and the interval model has one definition.
#pragma once

#include <vector>

#include "certify/IrvineEnclosure.hpp"
#include "interval/Interval.hpp"
#include "model/SquareSystem.hpp"

namespace cdpr {

using IntervalVector = std::vector<Interval>;

// Column-major interval matrix.
struct IntervalMatrix {
  int rows = 0, cols = 0;
  std::vector<Interval> a;
  IntervalMatrix() = default;
  IntervalMatrix(int r, int c) : rows(r), cols(c), a(static_cast<std::size_t>(r) * c) {}
  Interval& operator()(int r, int c) { return a[r + static_cast<std::size_t>(c) * rows]; }
  const Interval& operator()(int r, int c) const {
    return a[r + static_cast<std::size_t>(c) * rows];
  }
};

// One interval per cable parameter: L0 [m], E [Pa].
using IntervalParameters = CableParametersOf<Interval>;
IntervalParameters pointParameters(const CableParameters& p);
// Whether P varies the parameter of H_p's column c (an interval wider than a point).
bool variesColumn(const IntervalParameters& P, int c);
// Whether P varies none of them: a point of the parameters.
bool isPoint(const IntervalParameters& P);
CableParameters midpoint(const IntervalParameters& P);

IntervalVector pointBox(const Eigen::VectorXd& u);
Eigen::VectorXd midpoint(const IntervalVector& U);
Eigen::MatrixXd midpoint(const IntervalMatrix& M);

// Encloses H(u; p) for all u in U, p in P.
IntervalVector residualEnclosure(const SquareSystem& system, const IntervalVector& U,
                                 const IntervalParameters& P);
// Encloses H_u (and, if Hp is given, H_p: parameterColumns(P) columns) over U x P.
IntervalMatrix jacobianEnclosure(const SquareSystem& system, const IntervalVector& U,
                                 const IntervalParameters& P, IntervalMatrix* Hp = nullptr);

}  // namespace cdpr
