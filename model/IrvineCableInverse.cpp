#include "model/IrvineCableInverse.hpp"

#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <vector>

#include "model/IrvineCable.hpp"
#include "model/ModelError.hpp"

namespace cdpr {
namespace {

struct Guess {
  double Fx, Fz;
};

// Residual scaled by the cable length, so that the tolerance is relative.
double residualNorm(const Guess& g, double x, double z, double L0, double EA, double w) {
  const auto p = irvineEndPoint(g.Fx, g.Fz, L0, EA, w);
  return std::hypot(p.x - x, p.z - z) / L0;
}

std::string describe(double x, double z, double L0, double EA, double w) {
  std::ostringstream s;
  s.precision(10);
  s << "cable with end point (x=" << x << ", z=" << z << ") m, L0=" << L0 << " m, EA=" << EA
    << " N, w=" << w << " N/m";
  return s.str();
}

std::vector<Guess> startingGuesses(double x, double z, double L0, double EA, double w) {
  std::vector<Guess> guesses;
  const double chord = std::hypot(x, z), c = x / chord, s = z / chord;
  // Taut cable: stretched elastically and sagging like a parabola, its chord is
  //   L0 (1 + T / EA) - L0 (w L0 c)^2 / (24 T^2),
  // increasing in the tension T; solved by bisection on log T. Exact for w = 0.
  auto chordAt = [&](double T) {
    const double sag = w * L0 * c / T;
    return L0 * (1.0 + T / EA) - L0 * sag * sag / 24.0;
  };
  double lo = -40.0, hi = 40.0;  // log T [N]
  if (chordAt(std::exp(lo)) < chord && chordAt(std::exp(hi)) > chord) {
    for (int k = 0; k < 100; ++k) {
      const double mid = 0.5 * (lo + hi);
      (chordAt(std::exp(mid)) < chord ? lo : hi) = mid;
    }
    const double T = std::exp(0.5 * (lo + hi));
    guesses.push_back({T * c, T * s + 0.5 * w * L0});
  }
  // Inextensible catenary estimate (Peyrot and Goulois), good when the cable sags.
  if (w > 0) {
    const double excess = (L0 * L0 - z * z) / (x * x) - 1.0;
    const double lambda = excess > 0 ? std::sqrt(3.0 * excess) : 0.2;
    guesses.push_back({w * x / (2.0 * lambda), 0.5 * w * (z / std::tanh(lambda) + L0)});
  }
  return guesses;
}

// Newton from `best`; nullopt when it stalls before the residual is small, *residual the last
// one (relative to L0).
std::optional<CableForces> newtonFrom(const Guess& best, double x, double z, double L0, double EA,
                                      double w, double* residual) {
  // Newton in polar coordinates of the force at B: tau = log |F|, phi its angle above the
  // horizontal. Fx > 0 is |phi| < pi/2, kept by a fraction-to-the-boundary rule; and a stiff
  // cable's two behaviours separate: the end point moves little with |F| (stretch) and much with
  // phi (rotation), which in (Fx, Fz) would be mixed and mislead the iteration. A step is
  // accepted by the natural monotonicity test: the simplified Newton correction at the trial
  // point must shrink (the residual is a poor guide for the same reason).
  using D = Dual<double, 2>;
  double tau = std::log(std::hypot(best.Fx, best.Fz)), phi = std::atan2(best.Fz, best.Fx);
  auto forces = [](double t, double f) {
    return Guess{std::exp(t) * std::cos(f), std::exp(t) * std::sin(f)};
  };
  double norm = residualNorm(best, x, z, L0, EA, w);
  constexpr int kMaxIterations = 100;
  for (int it = 0; it < kMaxIterations; ++it) {
    const Guess g = forces(tau, phi);
    if (norm < 1e-14) return CableForces{g.Fx, g.Fz, it};
    const D t = D::variable(tau, 0), f = D::variable(phi, 1);
    const D magnitude = chain(t, std::exp(tau), std::exp(tau));
    const D Fx = magnitude * chain(f, std::cos(phi), -std::sin(phi));
    const D Fz = magnitude * chain(f, std::sin(phi), std::cos(phi));
    const auto p = irvineEndPoint(Fx, Fz, D(L0), D(EA), D(w));
    const double j00 = p.x.d[0], j01 = p.x.d[1], j10 = p.z.d[0], j11 = p.z.d[1];
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) break;
    auto correction = [&](double r0, double r1, double& dt, double& df) {
      dt = -(j11 * r0 - j01 * r1) / det;
      df = -(-j10 * r0 + j00 * r1) / det;
      return std::max(std::abs(dt), std::abs(df));
    };
    double dt, df;
    const double size = correction(p.x.v - x, p.z.v - z, dt, df);
    // Stay inside |phi| < pi/2, and keep exp(tau) finite.
    double step = 1.0;
    const double room = 0.5 * M_PI - std::abs(phi);
    if (std::abs(df) > 0.9 * room && df * phi > 0) step = 0.9 * room / std::abs(df);
    if (std::abs(dt) > 5.0) step = std::min(step, 5.0 / std::abs(dt));
    bool accepted = false;
    for (; step > 1e-10; step *= 0.5) {
      const Guess trial = forces(tau + step * dt, phi + step * df);
      const auto q = irvineEndPoint(trial.Fx, trial.Fz, L0, EA, w);
      double dt2, df2;
      const double simplified = correction(q.x - x, q.z - z, dt2, df2);
      if (std::isfinite(simplified) && simplified <= (1.0 - 0.25 * step) * size) {
        tau += step * dt;
        phi += step * df;
        norm = residualNorm(trial, x, z, L0, EA, w);
        accepted = true;
        break;
      }
    }
    if (!accepted) break;
    if (size < 1e-15) {
      const Guess r = forces(tau, phi);
      return CableForces{r.Fx, r.Fz, it + 1};
    }
  }
  const Guess g = forces(tau, phi);
  if (norm < 1e-12) return CableForces{g.Fx, g.Fz, kMaxIterations};
  *residual = norm;
  return std::nullopt;
}

}  // namespace

CableForces solveCableForces(double x, double z, double L0, double EA, double w,
                             const CableForces* start) {
  if (!(x > 0) || !std::isfinite(x) || !std::isfinite(z))
    throw ModelError("no cable force with Fx > 0 exists for a vertical or invalid end point: " +
                     describe(x, z, L0, EA, w));
  if (!(L0 > 0) || !(EA > 0) || !(w >= 0))
    throw ModelError("invalid cable data: " + describe(x, z, L0, EA, w));
  const double chord = std::hypot(x, z);
  if (!std::isfinite(EA) && chord >= L0)
    throw ModelError("an inextensible cable cannot reach a point at or beyond its length: " +
                     describe(x, z, L0, EA, w));
  if (w == 0 && chord <= L0)
    throw ModelError("a massless cable no longer than the chord is slack (Fx = 0): " +
                     describe(x, z, L0, EA, w));

  // A nearby solution is the better start when there is one (the corners of neighbouring boxes).
  double residual = 0;
  if (start && start->Fx > 0)
    if (const auto f = newtonFrom({start->Fx, start->Fz}, x, z, L0, EA, w, &residual)) return *f;
  const auto guesses = startingGuesses(x, z, L0, EA, w);
  Guess best = guesses.front();
  for (const auto& g : guesses)
    if (residualNorm(g, x, z, L0, EA, w) < residualNorm(best, x, z, L0, EA, w)) best = g;

  if (const auto f = newtonFrom(best, x, z, L0, EA, w, &residual)) return *f;
  throw ModelError("no cable force with Fx > 0 found (residual " + messageNumber(residual) +
                   " of the length) for the " + describe(x, z, L0, EA, w));
}

}  // namespace cdpr
