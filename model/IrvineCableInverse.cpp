#include "model/IrvineCableInverse.hpp"

#include <cmath>
#include <limits>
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
  const double chord = std::hypot(x, z);
  // Straight elastic cable: chord = L0 (1 + T / EA), the weight shared equally by both ends.
  if (std::isfinite(EA) && chord > L0) {
    const double t = EA * (chord / L0 - 1.0);
    guesses.push_back({t * x / chord, t * z / chord + 0.5 * w * L0});
  }
  // Inextensible catenary estimate (Peyrot and Goulois), good when the cable sags.
  if (w > 0) {
    const double excess = (L0 * L0 - z * z) / (x * x) - 1.0;
    const double lambda = excess > 0 ? std::sqrt(3.0 * excess) : 0.2;
    guesses.push_back({w * x / (2.0 * lambda), 0.5 * w * (z / std::tanh(lambda) + L0)});
  }
  return guesses;
}

}  // namespace

CableForces solveCableForces(double x, double z, double L0, double EA, double w) {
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

  const auto guesses = startingGuesses(x, z, L0, EA, w);
  Guess best = guesses.front();
  for (const auto& g : guesses)
    if (residualNorm(g, x, z, L0, EA, w) < residualNorm(best, x, z, L0, EA, w)) best = g;

  // Newton in (s, Fz) with s = log Fx; backtracking on the residual norm.
  using D = Dual<double, 2>;
  double s = std::log(best.Fx), fz = best.Fz;
  double norm = residualNorm(best, x, z, L0, EA, w);
  constexpr int kMaxIterations = 100;
  for (int it = 0; it < kMaxIterations; ++it) {
    if (norm < 1e-14) return {std::exp(s), fz, it};
    D fxs(std::exp(s));
    fxs.d[0] = fxs.v;  // d Fx / d s = Fx
    const D fzd = D::variable(fz, 1);
    const auto p = irvineEndPoint(fxs, fzd, D(L0), D(EA), D(w));
    const double r0 = p.x.v - x, r1 = p.z.v - z;
    const double j00 = p.x.d[0], j01 = p.x.d[1], j10 = p.z.d[0], j11 = p.z.d[1];
    const double det = j00 * j11 - j01 * j10;
    if (!(std::abs(det) > 0) || !std::isfinite(det)) break;
    const double ds = -(j11 * r0 - j01 * r1) / det;
    const double dfz = -(-j10 * r0 + j00 * r1) / det;
    double step = 1.0;
    bool improved = false;
    for (int k = 0; k < 40; ++k, step *= 0.5) {
      // Limit the change of log Fx so that exp() stays finite and the step stays local.
      const double sNew = s + step * std::max(-5.0, std::min(5.0, ds));
      const Guess trial{std::exp(sNew), fz + step * dfz};
      const double n = residualNorm(trial, x, z, L0, EA, w);
      if (std::isfinite(n) && n < norm) {
        s = sNew;
        fz = trial.Fz;
        norm = n;
        improved = true;
        break;
      }
    }
    if (!improved) {
      if (norm < 1e-12) return {std::exp(s), fz, it};
      break;
    }
  }
  if (norm < 1e-12) return {std::exp(s), fz, kMaxIterations};
  throw ModelError("no cable force with Fx > 0 found (residual " + std::to_string(norm) +
                   " of the length) for the " + describe(x, z, L0, EA, w));
}

}  // namespace cdpr
