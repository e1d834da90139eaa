#include "certify/BranchAndBound.hpp"

#include <chrono>
#include <limits>
#include <map>
#include <queue>

namespace cdpr {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool isPoint(const std::vector<Interval>& box) {
  for (const Interval& x : box)
    if (!x.isPoint()) return false;
  return true;
}

bool holds(const std::vector<Interval>& box, const std::vector<double>& p) {
  for (std::size_t j = 0; j < box.size(); ++j)
    if (!box[j].contains(p[j])) return false;
  return true;
}

std::vector<Interval> pointOf(const std::vector<double>& p) {
  return std::vector<Interval>(p.begin(), p.end());
}

struct Queued {
  SearchCell cell;
  double key;  // an upper bound of the (sign-adjusted) quantity on the cell
  bool operator<(const Queued& o) const { return key < o.key; }
};

}  // namespace

SearchResult searchExtremum(const SearchModel& model, std::vector<SearchCell> cells,
                            const std::vector<Interval>& rootBox, bool maximize,
                            const SearchOptions& options,
                            const std::vector<std::vector<double>>& seeds) {
  const auto started = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  // The search maximises q or, for a minimum, -q.
  auto signed_ = [&](const Interval& v) { return maximize ? v : -v; };

  SearchResult r;
  double bestLow = -kInf;    // a certified lower bound of max s q: s q at a point, from below
  double accounted = -kInf;  // max of the upper bounds of every region already settled
  auto consider = [&](const std::vector<double>& p, const Interval& v) {
    if (v.lo > bestLow) {
      bestLow = v.lo;
      r.best = p;
      r.bestValue = maximize ? v : -v;
    }
  };
  // Points already evaluated (a seed is often the corner that monotonicity leads to).
  std::map<std::vector<double>, Interval> evaluated;
  auto evaluate = [&](const SearchCell& within, const std::vector<double>& p) {
    const auto known = evaluated.find(p);
    if (known != evaluated.end()) return known->second;
    SearchCell point{pointOf(p), within.proof, within.depth};
    ++r.stats.points;
    const Interval v = signed_(model.valueAt(point));
    consider(p, v);
    evaluated.emplace(p, v);
    return v;
  };

  for (const auto& p : seeds)
    for (const SearchCell& c : cells)
      if (holds(c.box, p)) {
        evaluate(c, p);
        break;
      }

  std::priority_queue<Queued> queue;
  for (SearchCell& c : cells) queue.push({std::move(c), kInf});
  std::vector<std::vector<Interval>> left;  // cells given up at the depth limit
  double leftBound = -kInf;

  while (!queue.empty()) {
    if (r.stats.boxes >= options.maxBoxes) {
      r.reason = "box limit (" + std::to_string(options.maxBoxes) + ") reached";
      break;
    }
    if (elapsed() > options.seconds) {
      r.reason = "time limit reached";
      break;
    }
    Queued item = queue.top();
    queue.pop();
    ++r.stats.boxes;
    SearchCell& cell = item.cell;
    r.stats.maxDepth = std::max(r.stats.maxDepth, cell.depth);
    // The cheap bound first: most cells of a cover never need their derivatives.
    const double key = std::min(item.key, signed_(model.bound(cell, nullptr)).hi);
    if (key <= bestLow + options.alpha) {
      accounted = std::max(accounted, key);
      ++r.stats.pruned;
      continue;
    }

    // Monotonicity: a proven sign of ds q/dp_j puts the maximum on one face.
    std::optional<std::vector<Interval>> g;
    for (;;) {
      g = model.gradient(cell);
      if (!g) break;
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
      r.stats.monotoneFixes += fixed;
      if (fixed == 0) break;
    }

    std::vector<double> corner(cell.box.size());
    for (std::size_t j = 0; j < cell.box.size(); ++j)
      corner[j] = g && (*g)[j].mid() < 0 ? cell.box[j].lo : g ? cell.box[j].hi : cell.box[j].mid();
    if (isPoint(cell.box)) {
      accounted = std::max(accounted, evaluate(cell, corner).hi);
      continue;
    }
    std::vector<Interval> gUnsigned;
    if (g)
      for (const Interval& x : *g) gUnsigned.push_back(signed_(x));
    const Interval b = signed_(model.bound(cell, g ? &gUnsigned : nullptr));
    evaluate(cell, corner);  // the best guess in the cell: it may prune the cell itself
    if (b.hi <= bestLow + options.alpha) {
      accounted = std::max(accounted, b.hi);
      ++r.stats.pruned;
      continue;
    }
    if (cell.depth >= options.maxDepth) {
      left.push_back(cell.box);
      leftBound = std::max(leftBound, b.hi);
      continue;
    }
    // Bisect the side widest relative to the whole box.
    int split = -1;
    double widest = 0;
    for (std::size_t j = 0; j < cell.box.size(); ++j) {
      const double w = cell.box[j].width() / rootBox[j].width();
      if (w > widest) {
        widest = w;
        split = static_cast<int>(j);
      }
    }
    ++r.stats.bisections;
    const double m = cell.box[split].mid();
    for (const Interval& half :
         {Interval(cell.box[split].lo, m), Interval(m, cell.box[split].hi)}) {
      SearchCell child{cell.box, nullptr, cell.depth + 1};
      child.box[split] = half;
      child.proof = model.refine(child, cell);
      queue.push({std::move(child), b.hi});
    }
  }

  // Whatever is still queued or was given up is unresolved; its bounds still hold.
  double open = leftBound;
  r.unresolved = static_cast<long>(left.size() + queue.size());
  auto widen = [&](const std::vector<Interval>& box) {
    if (r.unresolvedHull.empty()) r.unresolvedHull = box;
    for (std::size_t j = 0; j < box.size(); ++j)
      r.unresolvedHull[j] = hull(r.unresolvedHull[j], box[j]);
  };
  for (const auto& box : left) widen(box);
  while (!queue.empty()) {
    open = std::max(open, queue.top().key);
    widen(queue.top().cell.box);
    queue.pop();
  }
  const double upper = std::max(accounted, open);
  if (!(bestLow > -kInf)) {  // no point was certified: nothing is known
    r.lower = -kInf;
    r.upper = kInf;
    r.reason = r.reason.empty() ? "no point of the box was certified" : r.reason;
    r.stats.seconds = elapsed();
    return r;
  }
  r.certified = r.unresolved == 0 && upper - bestLow <= options.alpha;
  if (r.unresolved > 0 && r.reason.empty())
    r.reason = "depth limit (" + std::to_string(options.maxDepth) + ") reached";
  if (!r.certified && r.reason.empty()) r.reason = "the bounds did not close to alpha";
  r.lower = maximize ? bestLow : -upper;
  r.upper = maximize ? upper : -bestLow;
  r.stats.seconds = elapsed();
  return r;
}

}  // namespace cdpr
