// One cable's forces at B enclosed over a box of its end point and its data, without a Krawczyk
// test: what holds however far the forces range over the box (a stiff cable passing from taut to
// hanging on its own weight across a few millimetres).
//
// Frame and units as IrvineCable.hpp: the cable's vertical plane, x horizontal from the winch A
// towards the platform's point B, z up; (h, v) B's offset from A [m]; (Fx, Fz) the force the
// platform applies to the cable at B [N].
//
// Two facts make the bounds tight:
// - Fx is monotone in each of h, v, L0 and the compliance 1/EA on Fx > 0: it grows with h, with
//   v where v > 0 and falls with it where v < 0 (the sign of the stiffness' cross entry), and
//   falls with L0 and with 1/EA. So over a box it lies between its values at two corners, each a
//   one-cable inverse proven at a point.
// - The force's component across the chord is the cable's weight moment about A over the chord
//   length: c n = w L0 x_g, with x_g in (0, h) the horizontal position of the cable's centre of
//   gravity (x grows along the arc where Fx > 0). So n lies in [0, w L0 h / c] whatever the
//   tension, and the force's component along the chord follows Fx.
// Where the cable hangs on its own weight (w L0 / Fx above 1) that moment bound is loose, and a
// third fact takes over: B's height grows with Fz at every Fx, L0, EA (dz/dFz = L0 / EA +
// (Fz / T_B - (Fz - w L0) / T_A) / w, and u / sqrt(Fx^2 + u^2) grows with u), so the height
// equation bounds Fz given Fx's bounds, and, expanded about the box's centre, ties Fz to Fx
// (LinkedForces): over a box of lengths both forces fall together.
#pragma once

#include <optional>

#include "interval/Interval.hpp"
#include "model/IrvineCableInverse.hpp"

namespace cdpr {

// For a cable hanging on its own weight, Fz tied to Fx over the box: Fz lies in
// Fz0 + slope (Fx - Fx0) + rest for every state, rest narrow where slope carries what the
// cable's length changes in both forces together.
struct LinkedForces {
  double Fx0, Fz0;  // [N]
  Interval slope;   // [1]
  Interval rest;    // [N]
};

// The span of slopes along the arc, w L0 / Fx, above which a cable hangs on its own weight: its
// weight moment no longer places its force across the chord, nor do mean forms its flexibility.
constexpr double kHangingSpan = 1;

// The span of slopes w L0 / Fx of every state with these lengths and horizontal forces, at most.
inline double slopeSpan(const Interval& L0, double w, const Interval& Fx) {
  return (w * L0 / Fx.lo).hi;
}

struct CableForceBounds {
  Interval Fx, Fz;  // [N]
  // Components along the chord (h, v) / c and across it, (-v, h) / c [N].
  Interval along, across;
  Interval chordX, chordZ;             // (h, v) / c over the box
  std::optional<LinkedForces> linked;  // where the cable hangs (w L0 / Fx above kHangingSpan)
};

// Bounds over every (h, v, L0, EA) of the box, w [N/m] the weight per metre. nullopt when the box
// reaches h <= 0, L0 <= 0 or EA <= 0, or when a corner's inverse cannot be proven.
std::optional<CableForceBounds> cableForceBounds(const Interval& h, const Interval& v,
                                                 const Interval& L0, const Interval& EA, double w);

// b narrowed to the states whose force along the chord lies in `along` (the equilibrium's, say):
// Fx follows, and with it the bound of the force across the chord. False when nothing is left.
bool narrowAlong(CableForceBounds& b, const Interval& along, const Interval& L0, double w);
// b, linked, narrowed to the states whose Fx lies in Fx; the other forces follow the link.
bool narrowLinked(CableForceBounds& b, const Interval& Fx);

// The one-cable inverse over a small box (h, v, L0, EA), proven by Krawczyk's test around the
// solution at the box's centre: an enclosure of (Fx, Fz) holding, for every point of the box, its
// only solution with Fx > 0. nullopt when the test fails (a box too wide for one linearization).
// start: forces for a nearby box, where the floating-point inverse begins.
struct ProvenCableForces {
  Interval Fx, Fz;
};
std::optional<ProvenCableForces> provenCableForces(const Interval& h, const Interval& v,
                                                   const Interval& L0, const Interval& EA, double w,
                                                   const CableForces* start = nullptr);

}  // namespace cdpr
