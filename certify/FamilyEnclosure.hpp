// The IK family of a redundant robot enclosed over a box of closure values: every member's rest
// lengths and their slope d L0 / d c, proven by the parametric Krawczyk operator on the inverse
// kinematics system (model.md section 4b, the closure values as its parameters):
//   K(V, C) = v~ - P G(v~; C) + (I - P G_v(V)) (V - v~),  v~ the member at mid C.
// K inside the interior of V proves exactly one solution in V for every c in C; since v~ is the
// family's (reached by continuation) and the solutions in V form one continuous curve, they are
// the family's members over C.
#pragma once

#include <optional>
#include <stdexcept>
#include <vector>

#include "certify/IntervalSystem.hpp"
#include "kinematics/ClosureFamily.hpp"
#include "problem/ExtremaProblem.hpp"

namespace cdpr {

struct FamilyEnclosure {
  std::vector<Interval> lengths;  // L0_i over the box [m]
  std::vector<Interval> slope;    // d L0_i / d c_k, cables x family size, column-major
};

// values: one interval per varying entry (ClosureFamily::entry order). A box too wide for one
// Krawczyk proof is halved (up to kFamilySplits times along each path) and the parts' enclosures
// joined. nullopt when a part still fails, or holds a member the continuation does not reach.
std::optional<FamilyEnclosure> encloseFamily(const ClosureFamily& family,
                                             const std::vector<Interval>& values);
constexpr int kFamilySplits = 6;

// What a proof over a box that no enclosure of the family holds throws: the box is to be cut.
struct FamilyNotEnclosed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The family's enclosure over a sub-box of the problem's box (its IkClosure sides). Throws
// FamilyNotEnclosed when it fails; a logic error without a family.
FamilyEnclosure familyOver(const ExtremaProblem& problem, const std::vector<Interval>& box);

}  // namespace cdpr
