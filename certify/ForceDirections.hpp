// The directions of a box of parameters along which the cables' forces change fastest, and the
// slices of the box across them. A redundant robot with stiff cables changes its forces by
// orders of magnitude along its self-stress directions and barely along the others (which move
// the platform instead): a pose cell (PoseCell) proves a slice that is thin across the first and
// spans the box along the second, where it proves only a small axis-aligned box.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "certify/PoseCell.hpp"

namespace cdpr {

struct ForceDirections {
  ParameterCell box;        // the box as an axis-aligned cell
  Eigen::MatrixXd perHalf;  // its directions scaled to half its sides (2n x m)
  // Right singular vectors of the forces' rates relative to their size, per half side of the
  // box (orthonormal, m x m), by decreasing rate, and those rates.
  Eigen::MatrixXd V;
  Eigen::VectorXd rates;
  int thin = 0;  // the directions whose rate is within a factor 3 of the largest
  // How far the box reaches along each of V's directions: the sum of |V|'s column (in half sides).
  double reach(int a) const;
  // The parameters at p~ + perHalf (V_thin s + (I - V_thin V_thin^T) d): fast coordinates s,
  // the box's own offsets d (per half side) off them; nullopt where their lengths leave the box.
  std::optional<CableParameters> at(const Eigen::VectorXd& s, const Eigen::VectorXd& d) const;
};

// At the solution u (scaled unknowns) at the box's centre.
ForceDirections forceDirections(const SquareSystem& system, const IntervalParameters& P,
                                const Eigen::VectorXd& u);

// The part of the box where the thin coordinates s = V_thin^T (p - p~) (per half side) lie in
// S (one interval per thin direction): p~ + V_thin s + (I - V_thin V_thin^T) d, d over the box.
ParameterCell sliceOf(const ForceDirections& f, const std::vector<Interval>& S);

}  // namespace cdpr
