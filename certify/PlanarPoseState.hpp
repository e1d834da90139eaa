// What a planar robot's cables can do over a box of poses and parameters: every cable's forces
// bounded (CableForceBounds.hpp), the wrench of each, and whether the equilibrium can hold there.
// The pieces the monotone cell (MonotoneCell.hpp) is proven with.
//
// Poses (x, z, theta) [m, m, rad] as Pose.hpp; wrenches (f_x, f_z, m_y) [N, N, N m] in
// CableTerms' order, but about the platform's origin P (not its centre of mass), so that their
// rates in the pose are the robot's stiffness.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "certify/CableForceBounds.hpp"
#include "certify/IntervalSystem.hpp"
#include "model/Pose.hpp"

namespace cdpr {

using PoseBox = std::array<Interval, 3>;
using Wrench = std::array<Interval, 3>;

struct CableState {
  CableForceBounds forces;
  Vec3<Interval> rb;  // R b_i [m]
  double ex;          // the horizontal direction from A towards B: +1 or -1 along world x
  Interval L0, EA;
  double w;
  Wrench along, across;  // the wrench of a unit force along the chord, across it
  Interval h;            // the horizontal span from A to B [m]
};

struct PoseState {
  std::vector<CableState> cables;
  Wrench load;                      // the platform's weight and the external wrench, about P
  Vec3<Interval> rg;                // R g [m]
  Interval loadFx = 0, loadFz = 0;  // the load's force [N]
};

// a + s b.
Wrench plus(Wrench a, const Wrench& b, const Interval& s);

// Every cable's state for the poses of X and the parameters of P; nullopt where a cable's forces
// cannot be bounded (a vertical cable, a failed corner).
std::optional<PoseState> poseState(const Robot& robot, const PoseBox& X,
                                   const IntervalParameters& P);

// The states narrowed to those where the pose's equilibrium can hold (the forces along the chords
// that balance the load and the forces across them; a sagging cable's Fx, its Fz tied to it);
// nullopt when none can.
std::optional<PoseState> inEquilibrium(PoseState s);

// Whether no equilibrium lies in the pose box X for any parameters of P.
bool excluded(const Robot& robot, const PoseBox& X, const IntervalParameters& P);

// The equilibrium's residual, the sum of the wrenches about P, over the states.
Wrench residual(const PoseState& s);

}  // namespace cdpr
