// The interval-certified global extrema (model.md 4b): the branch covered by proven tubes
// (BranchCover), then, for every target (quantity and sense), the branch and bound
// (BranchAndBound) seeded with the caller's candidate points (the vertex enumeration's, say).
#pragma once

#include <string>
#include <vector>

#include "certify/BranchAndBound.hpp"
#include "certify/BranchCover.hpp"
#include "certify/QuantityEnclosure.hpp"
#include "problem/ExtremaProblem.hpp"

namespace cdpr {

struct CertifyOptions {
  double alpha = 1e-6;         // pose errors [m] or [rad]
  double tensionAlpha = 1e-3;  // tensions [N]
  long maxBoxes = 20000;       // per extremum
  double seconds = 120;        // per extremum
  CoverOptions cover;
};

struct CertifiedExtremum {
  Quantity quantity;
  bool maximize = false;
  SearchResult search;  // lower, upper, best point (search coordinates), statistics
  // The quantity at the best point on the branch, by continuation from the nominal (what `dk`
  // gives there), when it lies in the proven enclosure there; else the enclosure's midpoint.
  double value = 0;
  bool certified = false;
  std::string reason;
};

struct Certification {
  std::vector<CertifiedExtremum> extrema;  // one per target, in their order
  BranchCover cover;                       // its cells are shared by every search
  double alpha = 0, tensionAlpha = 0;      // what was asked
  double seconds = 0;
};

// seeds: one point (box coordinates) per target, or none (empty vectors where a target has none).
Certification certifyExtrema(const ExtremaProblem& problem, const std::vector<Target>& targets,
                             const CertifyOptions& options,
                             const std::vector<Eigen::VectorXd>& seeds = {});

}  // namespace cdpr
