#include "certify/CableForceBounds.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "certify/IrvineEnclosure.hpp"
#include "model/IrvineCableInverse.hpp"
#include "model/ModelError.hpp"

namespace cdpr {

std::optional<ProvenCableForces> provenCableForces(const Interval& h, const Interval& v,
                                                   const Interval& L0, const Interval& EA, double w,
                                                   const CableForces* start) {
  CableForces f;
  try {
    f = solveCableForces(h.mid(), v.mid(), L0.mid(), EA.mid(), w, start);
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

// The force across the chord of every state whose Fx is above b.Fx.lo: the weight moment
// w L0 x_g / c, x_g placed by the slopes' span w L0 / Fx.
Interval weightMomentAcross(const CableForceBounds& b, const Interval& L0, double w) {
  return centreOfGravityShare(slopeSpan(L0, w, b.Fx)) * (w * L0 * b.chordX);
}

// The corners' proofs, remembered: the pieces of a pose box cut in halves share many corners
// exactly (4 in 10 proofs repeat over Table III's searches), and a proof depends on its arguments
// alone. A table per thread, each corner in one slot by its hash: bounded, without locks.
struct Corner {
  double h, v, L0, EA, w;
  bool operator==(const Corner& o) const {
    return h == o.h && v == o.v && L0 == o.L0 && EA == o.EA && w == o.w;
  }
};
struct RememberedCorner {
  Corner at{NAN, NAN, NAN, NAN, NAN};  // NaN equals nothing: an empty slot
  std::optional<ProvenCableForces> forces;
};
constexpr std::size_t kRememberedCorners = 4096;

std::size_t slotOf(const Corner& c) {
  std::size_t seed = 0;
  for (double x : {c.h, c.v, c.L0, c.EA, c.w})
    seed = (seed ^ std::hash<double>{}(x)) * 0x100000001b3ull + 0x9e3779b97f4a7c15ull;
  return (seed ^ seed >> 29) % kRememberedCorners;
}

// The last corner proven for each cable's length, modulus and weight: the next one of the same
// cable is a neighbour, whose forces start the inverse's Newton near the solution.
constexpr std::size_t kCableStarts = 256;

std::optional<ProvenCableForces> cornerForces(const Corner& c) {
  thread_local std::vector<RememberedCorner> table(kRememberedCorners);
  thread_local std::vector<RememberedCorner> starts(kCableStarts);
  RememberedCorner& slot = table[slotOf(c)];
  if (slot.at == c) return slot.forces;
  RememberedCorner& start = starts[slotOf({0, 0, c.L0, c.EA, c.w}) % kCableStarts];
  std::optional<CableForces> guess;
  if (start.forces && start.at.L0 == c.L0 && start.at.EA == c.EA && start.at.w == c.w)
    guess = CableForces{start.forces->Fx.mid(), start.forces->Fz.mid(), 0};
  slot.at = c;
  slot.forces = provenCableForces(Interval(c.h), Interval(c.v), Interval(c.L0), Interval(c.EA), c.w,
                                  guess ? &*guess : nullptr);
  if (slot.forces) start = slot;
  return slot.forces;
}

// A bound of Fz on one side over the box, given Fx's: B's height z grows with Fz at every
// (Fx, L0, EA), so every Fz beyond a value where z over the box of Fx, L0, EA lies wholly beyond
// v (above v.hi for the upper side) is excluded. From the guess, steps of the height's gap over
// its rate at the guess, widened, until one excludes.
std::optional<double> verticalBound(const Interval& Fx, double guess, const Interval& v,
                                    const Interval& L0, const Interval& EA, double w, bool upper) {
  using Point = Dual<double, 1>;
  double F = guess;
  for (int attempt = 0; attempt < 4; ++attempt) {
    // Tight in intervals: Fx enters the height only through the two tensions.
    const Interval z = irvineHeight(Fx, Interval(F), L0, EA, Interval(w));
    const double gap = upper ? v.hi - z.lo : z.hi - v.lo;
    if (gap < 0) return F;
    const double rate = irvineHeight(Point(Fx.mid()), Point::variable(F, 0), Point(L0.mid()),
                                     Point(EA.mid()), Point(w))
                            .d[0];
    if (!(rate > 0)) return std::nullopt;
    const double step = 1.25 * gap / rate + 1e-12 * std::abs(F);
    F += upper ? step : -step;
  }
  return std::nullopt;
}

// Fz in terms of Fx over the box, from B's height: z(Fx, Fz, L0, EA) = v expanded about the
// box's centre (Fx0, Fz0, L0c, EAc), its rates enclosed over the whole box of forces and data.
std::optional<LinkedForces> linkedForces(const CableForceBounds& b, const Interval& v,
                                         const Interval& L0, const Interval& EA, double w) {
  using Point = Dual<double, 1>;
  LinkedForces link{b.Fx.mid(), b.Fz.mid(), Interval(), Interval()};
  const double L0c = L0.mid(), EAc = EA.mid();
  for (int step = 0; step < 3; ++step) {  // Newton on the height at the centre
    const Point z = irvineHeight(Point(link.Fx0), Point::variable(link.Fz0, 0), Point(L0c),
                                 Point(EAc), Point(w));
    if (!(z.d[0] > 0)) return std::nullopt;
    link.Fz0 -= (z.v - v.mid()) / z.d[0];
  }
  if (!std::isfinite(link.Fz0)) return std::nullopt;
  using Box = Dual<Interval, 4>;
  const Box z =
      irvineHeight(Box::variable(b.Fx, 0), Box::variable(hull(b.Fz, Interval(link.Fz0)), 1),
                   Box::variable(L0, 2), Box::variable(EA, 3), Box(w));
  const Interval& rate = z.d[1];
  if (!certainlyPositive(rate)) return std::nullopt;
  const Interval zc = irvineHeight(Interval(link.Fx0), Interval(link.Fz0), Interval(L0c),
                                   Interval(EAc), Interval(w));
  link.slope = -z.d[0] / rate;
  link.rest = -(zc - v + z.d[2] * (L0 - L0c) + z.d[3] * (EA - EAc)) / rate;
  if (!link.slope.isFinite() || !link.rest.isFinite()) return std::nullopt;
  return link;
}

}  // namespace

bool narrowAlong(CableForceBounds& b, const Interval& along, const Interval& L0, double w) {
  b.along = intersect(b.along, along);
  b.Fx = intersect(b.Fx, b.along * b.chordX - b.across * b.chordZ);
  if (!(b.along.lo <= b.along.hi && b.Fx.lo <= b.Fx.hi)) return false;
  if (b.Fx.lo > 0) b.across = intersect(b.across, weightMomentAcross(b, L0, w));
  b.Fz = intersect(b.Fz, b.along * b.chordZ + b.across * b.chordX);
  return b.across.lo <= b.across.hi && b.Fz.lo <= b.Fz.hi;
}

bool narrowLinked(CableForceBounds& b, const Interval& Fx) {
  const LinkedForces& k = *b.linked;
  b.Fx = intersect(b.Fx, Fx);
  if (!(b.Fx.lo <= b.Fx.hi)) return false;
  // In the offset d = Fx - Fx0, Fz - Fz0 = slope d + rest: the components along and across the
  // chord in terms of d once, so that the forces' falling together is kept.
  const Interval d = b.Fx - k.Fx0;
  const Interval& cx = b.chordX;
  const Interval& cz = b.chordZ;
  b.Fz = intersect(b.Fz, k.Fz0 + k.slope * d + k.rest);
  b.along = intersect(b.along, k.Fx0 * cx + k.Fz0 * cz + (cx + k.slope * cz) * d + k.rest * cz);
  b.across = intersect(b.across, k.Fz0 * cx - k.Fx0 * cz + (k.slope * cx - cz) * d + k.rest * cx);
  return b.Fz.lo <= b.Fz.hi && b.along.lo <= b.along.hi && b.across.lo <= b.across.hi;
}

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
  const auto least = cornerForces({h.lo, nearest, L0.hi, EA.lo, w});
  const auto most = cornerForces({h.hi, farthest, L0.lo, EA.hi, w});
  if (!least || !most) return std::nullopt;
  b.Fx = Interval(least->Fx.lo, most->Fx.hi);
  b.across = weightMomentAcross(b, L0, w);
  b.along = (b.Fx + b.across * b.chordZ) / b.chordX;
  b.Fz = b.along * b.chordZ + b.across * b.chordX;
  // Hanging, the weight moment bounds the force across the chord too loosely: the height does.
  if (slopeSpan(L0, w, b.Fx) > kHangingSpan) {
    const double lowGuess = std::min(least->Fz.lo, most->Fz.lo);
    const double highGuess = std::max(least->Fz.hi, most->Fz.hi);
    const auto low = verticalBound(b.Fx, lowGuess, v, L0, EA, w, false);
    const auto high = verticalBound(b.Fx, highGuess, v, L0, EA, w, true);
    if (low && high) {
      b.Fz = intersect(b.Fz, Interval(*low, *high));
      if (!(b.Fz.lo <= b.Fz.hi)) return std::nullopt;  // rounding only: states exist
      b.across = intersect(b.across, b.Fz * b.chordX - b.Fx * b.chordZ);
      b.along = intersect(b.along, b.Fx * b.chordX + b.Fz * b.chordZ);
      b.linked = linkedForces(b, v, L0, EA, w);
      if (b.linked && !narrowLinked(b, b.Fx)) return std::nullopt;
    }
  }
  return b;
}

}  // namespace cdpr
