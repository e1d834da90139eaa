#include "certify/CableForceBounds.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "certify/IrvineEnclosure.hpp"
#include "model/IrvineCableInverse.hpp"
#include "model/ModelError.hpp"

namespace cdpr {

std::optional<ProvenCableForces> provenCableForces(const Interval& h, const Interval& v,
                                                   const Interval& L0, const Interval& EA,
                                                   double w) {
  CableForces f;
  try {
    f = solveCableForces(h.mid(), v.mid(), L0.mid(), EA.mid(), w);
  } catch (const ModelError&) {
    return std::nullopt;
  }
  const Interval iw(w);
  const CableEndPoint<Interval> e = cableEndPoint(Interval(f.Fx), Interval(f.Fz), L0, EA, iw);
  const Interval residual[2] = {e.x - h, e.z - v};
  // Krawczyk's preconditioner: the inverse flexibility at the centre.
  using Point = Dual<double, 2>;
  const CableEndPoint<Point> at = cableEndPoint(Point::variable(f.Fx, 0), Point::variable(f.Fz, 1),
                                                Point(L0.mid()), Point(EA.mid()), Point(w));
  Eigen::Matrix2d D;
  D << at.x.d[0], at.x.d[1], at.z.d[0], at.z.d[1];
  const Eigen::Matrix2d C = D.inverse();
  if (!C.allFinite()) return std::nullopt;
  Interval step[2];
  for (int k = 0; k < 2; ++k) step[k] = C(k, 0) * residual[0] + C(k, 1) * residual[1];
  const double floor = 1e-13 * (std::abs(f.Fx) + std::abs(f.Fz));
  double radius[2] = {std::max(4 * step[0].magnitude(), floor),
                      std::max(4 * step[1].magnitude(), floor)};
  using Box = Dual<Interval, 2>;
  for (int attempt = 0; attempt < 4; ++attempt) {
    const Interval offset[2] = {Interval(-radius[0], radius[0]), Interval(-radius[1], radius[1])};
    const Interval Fx = f.Fx + offset[0], Fz = f.Fz + offset[1];
    if (!certainlyPositive(Fx)) return std::nullopt;
    const CableEndPoint<Box> over =
        cableEndPoint(Box::variable(Fx, 0), Box::variable(Fz, 1), Box(L0), Box(EA), Box(iw));
    const Interval flexibility[2][2] = {{over.x.d[0], over.x.d[1]}, {over.z.d[0], over.z.d[1]}};
    Interval image[2];
    bool inside = true;
    for (int k = 0; k < 2; ++k) {
      image[k] = -step[k];
      for (int j = 0; j < 2; ++j) {
        const Interval m =
            (k == j ? 1.0 : 0.0) - (C(k, 0) * flexibility[0][j] + C(k, 1) * flexibility[1][j]);
        image[k] += m * offset[j];
      }
      inside = inside && -radius[k] < image[k].lo && image[k].hi < radius[k];
    }
    if (inside) return ProvenCableForces{f.Fx + image[0], f.Fz + image[1]};
    radius[0] *= 8;
    radius[1] *= 8;
  }
  return std::nullopt;
}

namespace {

// Relative width below which a box is a point's rounding rather than a range of states.
constexpr double kThinBox = 1e-9;

// s / sqrt(1 + s^2) over an interval of slopes: increasing, so its value at the two ends.
Interval sineOfSlope(const Interval& s) {
  auto at = [](double x) { return Interval(x) / sqrt(1.0 + sqr(Interval(x))); };
  return Interval(at(s.lo).lo, at(s.hi).hi);
}

// x_g / h, the share of the span at which the cable's weight acts, for a cable whose slopes along
// its arc span at most `span` (w L0 / Fx). With s the unstretched arc length from A, x_g / h is
// the mean of 1 - s / L0 weighted by dx/ds = Fx / EA + cos(psi), which changes along the arc by a
// factor r of at most exp(span / 2) (|d ln cos(psi) / d tan(psi)| <= 1/2), so it lies in
// [1 / (2 r), r / 2].
Interval centreOfGravityShare(double span) {
  if (!(span >= 0 && span <= 1)) return Interval(0.0, 1.0);
  const Interval x = Interval(span) / 2.0;
  const Interval ratio = 1.0 + x + sqr(x);  // >= exp(x) for 0 <= x <= 1
  return intersect(Interval((1.0 / (2.0 * ratio)).lo, (ratio / 2.0).hi), Interval(0.0, 1.0));
}

}  // namespace

std::optional<CableForceBounds> cableForceBounds(const Interval& h, const Interval& v,
                                                 const Interval& L0, const Interval& EA, double w) {
  if (!(h.lo > 0 && L0.lo > 0 && EA.lo > 0)) return std::nullopt;
  // Fx grows with h and with |v|, and falls with L0 and with the compliance.
  const double nearest = v.lo > 0 ? v.lo : (v.hi < 0 ? v.hi : 0.0);
  const double farthest = -v.lo > v.hi ? v.lo : v.hi;
  CableForceBounds b;
  const Interval slope = v / h;
  b.chordX = intersect(1.0 / sqrt(1.0 + sqr(slope)), Interval(0.0, 1.0));
  b.chordZ = intersect(sineOfSlope(slope), Interval(-1.0, 1.0));
  const Interval weightMoment = Interval(0.0, 1.0) * (w * L0 * b.chordX);
  // A box as thin as a point's rounding: one Krawczyk test holds both forces tightly.
  const double chord = std::hypot(h.mid(), v.mid());
  if (h.width() + v.width() < kThinBox * chord && L0.width() < kThinBox * L0.mid() &&
      EA.width() < kThinBox * EA.mid()) {
    if (const auto F = provenCableForces(h, v, L0, EA, w)) {
      b.Fx = F->Fx;
      b.Fz = F->Fz;
      b.along = b.Fx * b.chordX + b.Fz * b.chordZ;
      b.across = intersect(b.Fz * b.chordX - b.Fx * b.chordZ, weightMoment);
      if (b.across.lo <= b.across.hi) return b;
    }
  }
  auto corner = [&](double hc, double vc, double Lc, double EAc) {
    return provenCableForces(Interval(hc), Interval(vc), Interval(Lc), Interval(EAc), w);
  };
  const auto least = corner(h.lo, nearest, L0.hi, EA.lo);
  const auto most = corner(h.hi, farthest, L0.lo, EA.hi);
  if (!least || !most) return std::nullopt;
  b.Fx = Interval(least->Fx.lo, most->Fx.hi);
  b.across = centreOfGravityShare((w * L0 / b.Fx.lo).hi) * (w * L0 * b.chordX);
  b.along = (b.Fx + b.across * b.chordZ) / b.chordX;
  b.Fz = b.along * b.chordZ + b.across * b.chordX;
  return b;
}

}  // namespace cdpr
