// Boxes as lists of intervals, one per coordinate: the questions the cover, the search and a
// region's reference proofs ask of them.
#pragma once

#include <optional>
#include <vector>

#include "interval/Interval.hpp"

namespace cdpr {

using IntervalBox = std::vector<Interval>;

// Whether every side is a point.
inline bool isPoint(const IntervalBox& box) {
  for (const Interval& x : box)
    if (!x.isPoint()) return false;
  return true;
}

// Whether the box holds the point (one coordinate per side).
inline bool holds(const IntervalBox& box, const std::vector<double>& p) {
  for (std::size_t j = 0; j < box.size(); ++j)
    if (!box[j].contains(p[j])) return false;
  return true;
}

// The common part of two boxes; empty when a side does not meet.
inline std::optional<IntervalBox> common(const IntervalBox& a, const IntervalBox& b) {
  IntervalBox c(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    c[j] = intersect(a[j], b[j]);
    if (c[j].lo > c[j].hi) return std::nullopt;
  }
  return c;
}

// Whether two boxes have the same sides, bound for bound.
inline bool sameBox(const IntervalBox& a, const IntervalBox& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t j = 0; j < a.size(); ++j)
    if (a[j].lo != b[j].lo || a[j].hi != b[j].hi) return false;
  return true;
}

}  // namespace cdpr
