// Every cable in its own frame: its forces and its two equations rotated onto the chord of its
// mean slope (a along, n across). Stiff cables make H_u nearly singular along their chords, and
// in (Fx, Fz) that direction is a cancellation between large entries, which no entrywise
// enclosure keeps: measured on the example over E boxes 5 % / 20 % wide, even the exact hull of
// H_u's entries over the solution sheet gives |I - C H| = 7.3 / 31 for nylon (0.56 / 2.6
// aramid, 0.29 / 1.3 nitrile), and 0.067 / 0.31 in the cables' frames (0.005 / 0.024, 0.14 /
// 0.62). The rotation is a point matrix chosen at a box's centre: any invertible one is valid.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "model/SquareSystem.hpp"

namespace cdpr {

struct CableFrames {
  std::vector<Eigen::Matrix2d> Q;  // (Fx, Fz) = Q (a, n), columns (1, c)/r and (-c, 1)/r
  Eigen::MatrixXd T;               // unknowns: u = T v; the identity on the pose
  Eigen::MatrixXd R;               // rows: Q^T on each cable's two equations, else the identity

  // The frames of the mean slopes c = (Fz - w L0 / 2) / Fx at the scaled configuration u.
  static CableFrames at(const SquareSystem& system, const Eigen::VectorXd& u,
                        const CableParameters& p);
};

}  // namespace cdpr
