// The inverse problem of one Irvine cable: the force at B that puts B at a given point.
#pragma once

namespace cdpr {

struct CableForces {
  double Fx;  // horizontal force at B [N], > 0
  double Fz;  // vertical force at B [N], up positive
  int iterations;
};

// Finds (Fx > 0, Fz) such that irvineEndPoint(Fx, Fz, L0, EA, w) = (x, z), for x > 0 [m], z [m],
// L0 > 0 [m], EA > 0 [N] (may be infinite), w >= 0 [N/m]. Newton on (log Fx, Fz), so Fx stays
// positive, started from the better of a taut-cable estimate (elastic stretch and parabolic
// sag) and a catenary estimate; or first from `start`, a solution for a nearby end point.
// Throws ModelError when no solution with Fx > 0 exists or none was found.
CableForces solveCableForces(double x, double z, double L0, double EA, double w,
                             const CableForces* start = nullptr);

}  // namespace cdpr
