#include "certify/CertifiedContinuation.hpp"

#include <sstream>

#include "certify/Krawczyk.hpp"
#include "kinematics/Continuation.hpp"

namespace cdpr {

namespace {

bool inside(const IntervalVector& inner, const IntervalVector& outer) {
  for (std::size_t j = 0; j < inner.size(); ++j)
    if (!outer[j].contains(inner[j])) return false;
  return true;
}

// The parameters on the segment [t0, t1] of the path: E is monotone in t (linear in 1/E), L0
// and the offsets linear, so the hull of the two ends holds them all (the ends share the path's
// layout: interpolate's).
IntervalParameters segment(const CableParameters& a, const CableParameters& b) {
  IntervalParameters P = pointParameters(a);
  for (std::size_t i = 0; i < a.L0.size(); ++i) {
    P.L0[i] = hull(Interval(a.L0[i]), Interval(b.L0[i]));
    P.E[i] = hull(Interval(a.E[i]), Interval(b.E[i]));
  }
  for (int k = 0; k < offsetCount(P); ++k)
    offsetAt(P, k) = hull(Interval(offsetAt(a, k)), Interval(offsetAt(b, k)));
  return P;
}

}  // namespace

CertifiedPath certifiedContinuation(const SquareSystem& system, const Eigen::VectorXd& start,
                                    const CableParameters& from, const CableParameters& to,
                                    double minimumStep, const StopClock* clock) {
  CertifiedPath path;
  const auto first = encloseSolutions(system, start, pointParameters(from));
  if (!first) throw BranchLost("the start could not be proven to be a solution");
  IntervalVector here = first->enclosure;  // holds the branch's solution at t
  Eigen::VectorXd u = start;
  double t = 0, dt = 1.0 / 16;
  while (t < 1.0) {
    if (clock && clock->expired())
      throw BranchLost(std::string("the proven continuation stopped at t = ") + std::to_string(t) +
                       ": " + clock->reached());
    const double step = std::min(dt, 1.0 - t);
    if (step < minimumStep) {
      std::ostringstream s;
      s << "no proven box for a step of " << step << " at t = " << t;
      throw BranchLost(s.str());
    }
    const double tNew = t + step >= 1.0 ? 1.0 : t + step;
    const CableParameters p0 = interpolate(from, to, t), p1 = interpolate(from, to, tNew);
    const IntervalParameters P = segment(p0, p1);
    // Floating-point solutions at the segment's middle (the box's centre) and end.
    const Eigen::VectorXd uMid = continueBranch(system, u, p0, midpoint(P));
    const auto proof = encloseSolutions(system, uMid, P);
    if (!proof || !inside(here, proof->box)) {
      ++path.rejected;
      dt = 0.5 * step;
      continue;
    }
    const Eigen::VectorXd uEnd = continueBranch(system, uMid, midpoint(P), p1);
    // The solution at t_new in the proven box: tightly, if its own point proof lies in the box.
    const auto atEnd = encloseSolutions(system, uEnd, pointParameters(p1));
    here = atEnd && inside(atEnd->enclosure, proof->box) ? atEnd->enclosure : proof->enclosure;
    u = uEnd;
    t = tNew;
    ++path.steps;
    if (step == dt) dt *= 1.5;
  }
  path.end = here;
  path.endPoint = u;
  return path;
}

}  // namespace cdpr
