// The robot's branch over the whole uncertainty box, as proven tubes on sub-boxes that are all
// connected to the nominal solution (model.md 4: the real pose is the branch reached from the
// nominal one, not any other solution of H = 0).
//
// Cover: a proof (BranchProof: a tube, else a pose-only cell) is tried on the box; where it
// fails, the box is bisected along the side that weighed most in the failed Krawczyk test (the
// tube says which: a modulus box with soft cables is cut in E, not in the lengths that cost it
// little), else along its widest side (relative to the whole box), down to a depth limit; a proof
// that failed far from holding asks for several halvings at once.
// Connection: the leaf holding the nominal parameters is linked when the nominal solution's own
// proven enclosure lies in the leaf's slice there; two leaves sharing a face are linked when the
// proven solution at the centre of the shared part lies in both slices (each slice holds one
// solution only, so both follow it). A leaf not reached this way is unresolved: no claim is made on
// it.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "certify/BranchAndBound.hpp"
#include "certify/BranchProof.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/Reference.hpp"

namespace cdpr {

// The square system's parameters over a sub-box of the problem's box (its coordinates in
// intervals): the box's own map, the other parameters at their nominal values.
// With an IK family its lengths are enclosed over the box's closure values (FamilyEnclosure.hpp;
// FamilyNotEnclosed when they cannot be).
IntervalParameters parametersOf(const ExtremaProblem& problem, const std::vector<Interval>& box);
// The family's slope d L0 / d c over the box (ParameterBox::movesOf's), empty without a family.
std::vector<Interval> familySlopeOver(const ExtremaProblem& problem,
                                      const std::vector<Interval>& box);
struct CoverOptions {
  int maxDepth = 24;
  long maxBoxes = 4096;  // boxes tried, proven or not, before the budget grows
  // Tries the budget gains for every cell proven: a finished cover tried at most two boxes per
  // cell. Where failed boxes are halved, the boxes tried and waiting are 1 + 2 x the failed
  // tries, so with 2 the budget stops a cover only once its failures outnumber its proven cells
  // by half of maxBoxes: a cover that proves as much as it fails goes on to its time and depth
  // limits, one that does not stops soon. 0: a fixed budget.
  long triesPerCell = 2;
  double seconds = 60;  // then every box still waiting is unresolved
};

struct BranchCover {
  std::vector<SearchCell> cells;                  // proven and connected
  std::vector<std::vector<Interval>> unresolved;  // everything else
  std::string reason;                             // why the first unresolved box is
  long tubesTried = 0;                            // boxes a proof was tried on
  long poseCells = 0;  // cells proven in the pose alone, pose cells or monotone cells (the others
                       // are tubes)
  int depth = 0;
  double seconds = 0;
};

BranchCover coverBranch(const ExtremaProblem& problem, const SquareSystem& system,
                        const CoverOptions& options = {});

}  // namespace cdpr
