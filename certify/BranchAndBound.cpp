#include "certify/BranchAndBound.hpp"

#include <limits>
#include <map>
#include <queue>

#include "interval/IntervalBox.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::vector<Interval> pointOf(const std::vector<double>& p) {
  return std::vector<Interval>(p.begin(), p.end());
}

struct Queued {
  SearchCell cell;
  double key;  // an upper bound of the (sign-adjusted) quantity on the cell
  bool operator<(const Queued& o) const { return key < o.key; }
};

// One search: it maximises s q, s = +1 for a maximum and -1 for a minimum. Its phases: the
// seeds, then for each cell taken from the queue (largest bound first) the cheap bound, the
// monotone faces, the bound with derivatives and a point, the cut; last, what is left open.
class Search {
 public:
  Search(const SearchModel& model, const Bisector& bisector, bool maximize,
         const SearchOptions& options)
      : model_(model), bisector_(bisector), maximize_(maximize), options_(options) {}

  SearchResult run(std::vector<SearchCell> cells, const std::vector<std::vector<double>>& seeds) {
    for (const auto& p : seeds)
      for (const SearchCell& c : cells)
        if (holds(c.box, p)) {
          evaluate(c, p);
          break;
        }
    for (SearchCell& c : cells) queue_.push({std::move(c), kInf});
    while (!queue_.empty() && withinLimits()) {
      Queued item = queue_.top();
      queue_.pop();
      process(std::move(item));
    }
    return finish();
  }

 private:
  Interval signed_(const Interval& v) const { return maximize_ ? v : -v; }
  bool withinLimits() {
    if (r_.stats.boxes >= options_.maxBoxes) {
      r_.reason = "box limit (" + std::to_string(options_.maxBoxes) + ") reached";
      return false;
    }
    if (clock_.expired()) {
      r_.reason = clock_.reached();
      return false;
    }
    return true;
  }

  void consider(const std::vector<double>& p, const Interval& v) {
    if (v.lo > bestLow_) {
      r_.found = true;
      bestLow_ = v.lo;
      r_.best = p;
      r_.bestValue = maximize_ ? v : -v;
    }
  }

  // s q at a point of the cell, enclosed (each point once: a seed is often the corner that
  // monotonicity leads to).
  Interval evaluate(const SearchCell& within, const std::vector<double>& p) {
    const auto known = evaluated_.find(p);
    if (known != evaluated_.end()) return known->second;
    SearchCell point{pointOf(p), within.proof, within.depth};
    ++r_.stats.points;
    const Interval v = signed_(model_.valueAt(point));
    consider(p, v);
    evaluated_.emplace(p, v);
    return v;
  }

  // Settled: the region's bound is accounted for, nothing of it is searched further.
  void settle(double bound, bool pruned) {
    accounted_ = std::max(accounted_, bound);
    if (pruned) ++r_.stats.pruned;
  }

  // A proven sign of ds q/dp_j puts the maximum on one face: the side becomes that face, as long
  // as new signs are proven. Returns the last gradient enclosure (signed), if any.
  std::optional<std::vector<Interval>> fixMonotoneSides(SearchCell& cell) {
    std::optional<std::vector<Interval>> g;
    for (;;) {
      g = model_.gradient(cell);
      if (!g) return g;
      for (Interval& x : *g) x = signed_(x);
      int fixed = 0;
      for (std::size_t j = 0; j < cell.box.size(); ++j) {
        Interval& side = cell.box[j];
        if (side.isPoint()) continue;
        if ((*g)[j].lo >= 0)
          side = Interval(side.hi);
        else if ((*g)[j].hi <= 0)
          side = Interval(side.lo);
        else
          continue;
        ++fixed;
      }
      r_.stats.monotoneFixes += fixed;
      if (fixed == 0) return g;
    }
  }

  void process(Queued item) {
    ++r_.stats.boxes;
    SearchCell& cell = item.cell;
    r_.stats.maxDepth = std::max(r_.stats.maxDepth, cell.depth);
    // The cheap bound first: most cells of a cover never need their derivatives.
    const double key = std::min(item.key, signed_(model_.bound(cell, nullptr)).hi);
    if (key <= bestLow_ + options_.alpha) return settle(key, true);

    const std::optional<std::vector<Interval>> g = fixMonotoneSides(cell);
    // The best guess in the cell: the corner the derivatives point to, else the centre.
    std::vector<double> corner(cell.box.size());
    for (std::size_t j = 0; j < cell.box.size(); ++j)
      corner[j] = g && (*g)[j].mid() < 0 ? cell.box[j].lo : g ? cell.box[j].hi : cell.box[j].mid();
    if (isPoint(cell.box)) return settle(evaluate(cell, corner).hi, false);
    std::vector<Interval> gUnsigned;
    if (g)
      for (const Interval& x : *g) gUnsigned.push_back(signed_(x));
    const Interval b = signed_(model_.bound(cell, g ? &gUnsigned : nullptr));
    evaluate(cell, corner);  // it may prune the cell itself
    if (b.hi <= bestLow_ + options_.alpha) return settle(b.hi, true);
    if (cell.depth >= options_.maxDepth) {
      left_.push_back(cell.box);
      leftBound_ = std::max(leftBound_, b.hi);
      return;
    }
    ++r_.stats.bisections;
    const auto halves = bisector_.bisect(cell.box);
    for (const std::vector<Interval>* half : {&halves.first, &halves.second}) {
      SearchCell child{*half, nullptr, cell.depth + 1};
      child.proof = model_.refine(child, cell, r_.found && holds(child.box, r_.best));
      queue_.push({std::move(child), b.hi});
    }
  }

  // Whatever is still queued or was given up is unresolved; its bounds still hold.
  SearchResult finish() {
    double open = leftBound_;
    r_.unresolved = static_cast<long>(left_.size() + queue_.size());
    auto widen = [&](const std::vector<Interval>& box) {
      if (r_.unresolvedHull.empty()) r_.unresolvedHull = box;
      for (std::size_t j = 0; j < box.size(); ++j)
        r_.unresolvedHull[j] = hull(r_.unresolvedHull[j], box[j]);
    };
    for (const auto& box : left_) widen(box);
    while (!queue_.empty()) {
      open = std::max(open, queue_.top().key);
      widen(queue_.top().cell.box);
      queue_.pop();
    }
    const double upper = std::max(accounted_, open);
    r_.stats.seconds = clock_.elapsed();
    if (!(bestLow_ > -kInf)) {  // no point was certified: nothing is known
      r_.lower = -kInf;
      r_.upper = kInf;
      if (r_.reason.empty()) r_.reason = "no point of the box was certified";
      return r_;
    }
    r_.certified = r_.unresolved == 0 && upper - bestLow_ <= options_.alpha;
    if (r_.unresolved > 0 && r_.reason.empty())
      r_.reason = "depth limit (" + std::to_string(options_.maxDepth) + ") reached";
    if (!r_.certified && r_.reason.empty()) r_.reason = "the bounds did not close to alpha";
    r_.lower = maximize_ ? bestLow_ : -upper;
    r_.upper = maximize_ ? upper : -bestLow_;
    return r_;
  }

  const SearchModel& model_;
  const Bisector& bisector_;
  const bool maximize_;
  const SearchOptions& options_;
  const StopClock clock_{options_.seconds};

  SearchResult r_;
  double bestLow_ = -kInf;    // a certified lower bound of max s q: s q at a point, from below
  double accounted_ = -kInf;  // max of the upper bounds of every region already settled
  std::map<std::vector<double>, Interval> evaluated_;
  std::priority_queue<Queued> queue_;
  std::vector<std::vector<Interval>> left_;  // cells given up at the depth limit
  double leftBound_ = -kInf;
};

}  // namespace

SearchResult searchExtremum(const SearchModel& model, std::vector<SearchCell> cells,
                            const Bisector& bisector, bool maximize, const SearchOptions& options,
                            const std::vector<std::vector<double>>& seeds) {
  return Search(model, bisector, maximize, options).run(std::move(cells), seeds);
}

}  // namespace cdpr
