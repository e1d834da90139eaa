// The interval-certified global extrema (model.md 4b; issue 3): the branch covered by proven
// tubes (BranchCover), then, for every quantity and sense, the branch and bound (BranchAndBound)
// seeded with the vertex enumeration's candidates.
#pragma once

#include <string>
#include <vector>

#include "certify/BranchAndBound.hpp"
#include "certify/BranchCover.hpp"
#include "certify/QuantityEnclosure.hpp"
#include "problem/ExtremaResult.hpp"

namespace cdpr {

struct CertifyOptions {
  double alpha = 1e-6;         // pose errors [m] or [rad]
  double tensionAlpha = 1e-3;  // tensions [N]
  bool pose = true;
  bool tensions = false;
  long maxBoxes = 20000;  // per extremum
  double seconds = 120;   // per extremum
  CoverOptions cover;
};

struct CertifiedExtremum {
  Quantity quantity;
  bool maximize = false;
  SearchResult search;  // lower, upper, best point (search coordinates), statistics
  bool certified = false;
  std::string reason;
};

struct Certification {
  std::vector<CertifiedExtremum> extrema;  // per quantity: min, then max
  BranchCover cover;                       // its cells are shared by every search
  ExtremaResult vertices;                  // the vertex enumeration that seeded the searches
  double seconds = 0;
};

Certification certifyExtrema(const ExtremaProblem& problem, const CertifyOptions& options);

}  // namespace cdpr
