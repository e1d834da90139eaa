// Branch and bound for the global maximum or minimum of one quantity over a box (model.md 4b):
// monotonicity fixes a parameter on a face, pruning drops a box that cannot beat the best
// certified point by more than alpha, bisection (Bisector.hpp) splits the rest.
//
// Written against SearchModel, so that the robot's branch (Certifier.cpp) and small synthetic
// functions (the tests) go through the same search. Soundness rests on the model's enclosures:
// the search itself only compares interval bounds. The result's [lower, upper] encloses the
// global extremum over the union of the cells it was given; it is at most alpha wide when the
// search completes.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "certify/Bisector.hpp"
#include "interval/Interval.hpp"

namespace cdpr {

// Whatever a model proved about a cell (for the robot: the tube of its branch).
struct CellProof {
  virtual ~CellProof() = default;
};

struct SearchCell {
  std::vector<Interval> box;  // search coordinates (the uncertain parameters)
  std::shared_ptr<const CellProof> proof;
  int depth = 0;
};

class SearchModel {
 public:
  virtual ~SearchModel() = default;
  // Encloses dq/dp_j over the cell; nullopt when it cannot.
  virtual std::optional<std::vector<Interval>> gradient(const SearchCell& cell) const = 0;
  // Encloses q over the cell; gradient, when given, is the one above.
  virtual Interval bound(const SearchCell& cell, const std::vector<Interval>* gradient) const = 0;
  // Encloses q at a point cell (every side of its box a point).
  virtual Interval valueAt(const SearchCell& point) const = 0;
  // A proof for a sub-cell: a tighter one if it can, else the parent's, which still holds.
  // holdsBest: the child holds the best point found so far, so that the search cuts it again
  // unless its derivatives fix it on a face; a proof that only narrows its bound is not needed.
  virtual std::shared_ptr<const CellProof> refine(const SearchCell& child, const SearchCell& parent,
                                                  bool holdsBest) const = 0;
};

struct SearchOptions {
  double alpha = 1e-6;
  long maxBoxes = 100000;
  double seconds = 60;
  int maxDepth = 64;
};

struct SearchStats {
  long boxes = 0;          // cells taken from the queue
  long monotoneFixes = 0;  // parameters fixed on a face by a proven derivative sign
  long pruned = 0;         // cells dropped against the best point
  long bisections = 0;
  long points = 0;  // point evaluations
  int maxDepth = 0;
  double seconds = 0;
};

struct SearchResult {
  bool certified = false;
  std::string reason;                    // why not, when not certified
  double lower = 0, upper = 0;           // enclosure of the global extremum (+-inf when unbounded)
  bool found = false;                    // a point was certified (best may be empty: a 0-d box)
  std::vector<double> best;              // the point of the best certified value
  Interval bestValue;                    // enclosure of q there
  long unresolved = 0;                   // cells left when a limit stopped the search
  std::vector<Interval> unresolvedHull;  // their hull (empty when none)
  SearchStats stats;
};

// seeds: points (for instance the vertex enumeration's candidates) evaluated first, in the first
// cell that holds them. bisector: how a cell is cut.
SearchResult searchExtremum(const SearchModel& model, std::vector<SearchCell> cells,
                            const Bisector& bisector, bool maximize, const SearchOptions& options,
                            const std::vector<std::vector<double>>& seeds = {});

}  // namespace cdpr
