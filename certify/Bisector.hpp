// Where a cell of the parameter box is cut in two: the side widest relative to the whole box,
// each side measured on its own scale (the rule is a policy, as IBEX's bisectors are):
//   linear      width and midpoint as written,
//   reciprocal  measured and halved in 1/x: a modulus in its compliance 1/E, the coordinate in
//               which the cable is linear (and the tubes of the cover are made).
// Ties go to the first such side. The cover and the search share it.
#pragma once

#include <utility>
#include <vector>

#include "interval/Interval.hpp"
#include "problem/ParameterBox.hpp"

namespace cdpr {

class Bisector {
 public:
  enum class Scale { Linear, Reciprocal };

  Bisector(std::vector<Interval> root, std::vector<Scale> scales);
  // Every side linear.
  static Bisector linear(std::vector<Interval> root);
  // Moduli reciprocal, lengths linear.
  static Bisector inCompliance(const ParameterBox& box);

  // The side to cut; -1 when the cell is a point.
  int side(const std::vector<Interval>& cell) const;
  // Where that side is cut.
  double cut(const std::vector<Interval>& cell, int side) const;
  // The side to cut when a proof says which sides hurt it: the widest of `preferred`, unless
  // that is far narrower than side(cell) (then halving it would gain little) or none is given.
  int side(const std::vector<Interval>& cell, const std::vector<int>& preferred) const;
  // The two halves of the cell along side(cell), which must not be -1.
  std::pair<std::vector<Interval>, std::vector<Interval>> bisect(
      const std::vector<Interval>& cell) const;
  // The two halves along the given side.
  std::pair<std::vector<Interval>, std::vector<Interval>> bisect(const std::vector<Interval>& cell,
                                                                 int side) const;

 private:
  double share(const std::vector<Interval>& cell, int j) const;

  std::vector<Interval> root_;
  std::vector<Scale> scales_;
};

}  // namespace cdpr
