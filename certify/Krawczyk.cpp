#include "certify/Krawczyk.hpp"

#include <Eigen/LU>

#include "certify/PreconditionedJacobian.hpp"

namespace cdpr {

KrawczykResult krawczykTest(const SquareSystem& system, const IntervalVector& U,
                            const IntervalParameters& P) {
  const int N = system.size();
  KrawczykResult result;
  result.box = U;
  const Eigen::VectorXd center = midpoint(U);
  Eigen::VectorXd h;
  Eigen::MatrixXd J;
  system.linearize(center, midpoint(P), h, J);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(J);
  if (!(lu.rcond() > 1e-15)) return result;
  const Eigen::MatrixXd C = lu.inverse();

  const IntervalVector CH = preconditionedResidual(system, center, P, C);
  const IntervalMatrix M = contractionEnclosure(system, U, P, C);  // I - C H_u(U, P)
  IntervalVector offset(N);
  for (int j = 0; j < N; ++j) offset[j] = U[j] - center[j];

  result.enclosure.resize(N);
  bool inside = true;
  for (int i = 0; i < N; ++i) {
    Interval k = Interval(center[i]) - CH[i];
    for (int j = 0; j < N; ++j) k += M(i, j) * offset[j];
    if (!(k.lo <= k.hi) || !U[i].containsInInterior(k)) inside = false;
    const Interval both = intersect(k, U[i]);
    if (both.lo > both.hi) {
      result.outcome = KrawczykResult::Outcome::NoSolution;
      return result;
    }
    result.enclosure[i] = both;
  }
  if (inside) result.outcome = KrawczykResult::Outcome::Proven;
  return result;
}

std::optional<KrawczykResult> encloseSolutions(const SquareSystem& system,
                                               const Eigen::VectorXd& uStar,
                                               const IntervalParameters& P) {
  const int N = system.size(), n = system.cableCount();
  // First radius: the change du = -H_u^-1 H_p dp over half the box, with a margin and a floor.
  Eigen::VectorXd h;
  Eigen::MatrixXd J, Jp;
  system.linearize(uStar, midpoint(P), h, J, &Jp);
  const Eigen::MatrixXd S = -J.partialPivLu().solve(Jp);
  Eigen::VectorXd halfWidths(Jp.cols());
  for (int i = 0; i < n; ++i) {
    halfWidths[i] = 0.5 * P.L0[i].width();
    halfWidths[n + i] = 0.5 * P.E[i].width();
  }
  for (int k = 0; k < offsetCount(P); ++k) halfWidths[2 * n + k] = 0.5 * offsetAt(P, k).width();
  Eigen::VectorXd radius = 1.5 * (S.cwiseAbs() * halfWidths);
  for (int j = 0; j < N; ++j) radius[j] = std::max(radius[j], 1e-12 * (1.0 + std::abs(uStar[j])));

  constexpr int kInflations = 10;
  for (int attempt = 0; attempt < kInflations; ++attempt) {
    IntervalVector U(N);
    for (int j = 0; j < N; ++j) U[j] = Interval(uStar[j] - radius[j], uStar[j] + radius[j]);
    KrawczykResult r = krawczykTest(system, U, P);
    if (r.proven()) {
      // Tighten: K(U) holds the solutions, so Krawczyk may be applied to it again.
      for (int refine = 0; refine < 4; ++refine) {
        KrawczykResult tighter = krawczykTest(system, r.enclosure, P);
        if (!tighter.proven()) break;
        r = std::move(tighter);
      }
      return r;
    }
    if (r.outcome == KrawczykResult::Outcome::NoSolution) return std::nullopt;
    // Inflate: cover what K reached, and a little more.
    for (int j = 0; j < N; ++j) {
      const Interval& k = r.enclosure[j];
      const double reach = std::max(std::abs(k.lo - uStar[j]), std::abs(k.hi - uStar[j]));
      radius[j] = std::max(1.5 * radius[j], 1.1 * reach);
    }
  }
  return std::nullopt;
}

std::optional<IntervalMatrix> linearKrawczyk(const IntervalMatrix& M, const IntervalMatrix& CB,
                                             const Eigen::MatrixXd& guess) {
  const int N = CB.rows, np = CB.cols;
  IntervalMatrix Y(N, np);
  for (int j = 0; j < N; ++j)
    for (int k = 0; k < np; ++k) {
      const double r = 0.1 * std::abs(guess(j, k)) + 1e-300;
      Y(j, k) = Interval(guess(j, k) - r, guess(j, k) + r);
    }
  constexpr int kIterations = 30;
  for (int it = 0; it < kIterations; ++it) {
    IntervalMatrix next(N, np);
    bool inside = true;
    for (int k = 0; k < np; ++k)
      for (int i = 0; i < N; ++i) {
        Interval y = -CB(i, k);
        for (int j = 0; j < N; ++j) y += M(i, j) * Y(j, k);
        next(i, k) = y;
        if (!Y(i, k).containsInInterior(y)) inside = false;
      }
    if (inside) return next;
    for (std::size_t e = 0; e < Y.a.size(); ++e) {
      const Interval h = hull(Y.a[e], next.a[e]);
      const double m = h.mid(), r = 0.55 * h.width() + 1e-300;
      Y.a[e] = Interval(m - r, m + r);
    }
  }
  return std::nullopt;
}

}  // namespace cdpr
