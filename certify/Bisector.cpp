#include "certify/Bisector.hpp"

namespace cdpr {

Bisector::Bisector(std::vector<Interval> root, std::vector<Scale> scales)
    : root_(std::move(root)), scales_(std::move(scales)) {}

Bisector Bisector::linear(std::vector<Interval> root) {
  const std::size_t n = root.size();
  return Bisector(std::move(root), std::vector<Scale>(n, Scale::Linear));
}

Bisector Bisector::inCompliance(const ParameterBox& box) {
  std::vector<Scale> scales;
  for (const BoxCoordinate& c : box.coordinates())
    scales.push_back(c.kind == ParameterKind::E ? Scale::Reciprocal : Scale::Linear);
  return Bisector(box.sides<Interval>(), std::move(scales));
}

double Bisector::share(const std::vector<Interval>& cell, int j) const {
  const Interval& x = cell[j];
  const Interval& whole = root_[j];
  if (scales_[j] == Scale::Reciprocal)
    return (1.0 / x.lo - 1.0 / x.hi) / (1.0 / whole.lo - 1.0 / whole.hi);
  return x.width() / whole.width();
}

int Bisector::side(const std::vector<Interval>& cell) const {
  int best = -1;
  double widest = 0;
  for (int j = 0; j < static_cast<int>(cell.size()); ++j) {
    const double s = share(cell, j);
    if (s > widest) {
      widest = s;
      best = j;
    }
  }
  return best;
}

int Bisector::side(const std::vector<Interval>& cell, const std::vector<int>& preferred) const {
  // A preferred side this much narrower than the widest one is not worth halving first.
  constexpr double kNarrowerShare = 1.0 / 64;
  const int widest = side(cell);
  int best = -1;
  for (int j : preferred)
    if (!cell[j].isPoint() && (best < 0 || share(cell, j) > share(cell, best))) best = j;
  if (best < 0 || widest < 0 || share(cell, best) < kNarrowerShare * share(cell, widest))
    return widest;
  return best;
}

double Bisector::cut(const std::vector<Interval>& cell, int side) const {
  const Interval& x = cell[side];
  return scales_[side] == Scale::Reciprocal ? 2.0 / (1.0 / x.lo + 1.0 / x.hi) : x.mid();
}

std::pair<std::vector<Interval>, std::vector<Interval>> Bisector::bisect(
    const std::vector<Interval>& cell) const {
  return bisect(cell, side(cell));
}

std::pair<std::vector<Interval>, std::vector<Interval>> Bisector::bisect(
    const std::vector<Interval>& cell, int j) const {
  const double m = cut(cell, j);
  std::pair<std::vector<Interval>, std::vector<Interval>> halves{cell, cell};
  halves.first[j].hi = m;
  halves.second[j].lo = m;
  return halves;
}

}  // namespace cdpr
