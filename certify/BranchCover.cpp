#include "certify/BranchCover.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <optional>

#include "certify/CertifiedContinuation.hpp"
#include "certify/FamilyEnclosure.hpp"
#include "interval/IntervalBox.hpp"
#include "kinematics/Continuation.hpp"
#include "parallel/ParallelFor.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

IntervalParameters parametersOf(const ExtremaProblem& problem, const std::vector<Interval>& box) {
  if (!problem.box.family()) return problem.box.at<Interval>(problem.nominal.parameters, box);
  const FamilyEnclosure family = familyOver(problem, box);
  return problem.box.at<Interval>(problem.nominal.parameters, box, &family.lengths);
}

std::vector<Interval> familySlopeOver(const ExtremaProblem& problem,
                                      const std::vector<Interval>& box) {
  if (!problem.box.family()) return {};
  return familyOver(problem, box).slope;
}

namespace {

// What a failed proof owes to a sagging cable: a cable whose horizontal force has fallen below
// kSagFraction of its nominal value hangs on its own weight rather than pulls (its Fx stays
// positive: sag-dominated is not slack), and the branch turns too fast there for a tube.
constexpr double kSagFraction = 0.1;

// The slackest cable of a scaled solution, relative to its nominal force: index and share.
std::pair<int, double> slackestShare(const SquareSystem& system, const ExtremaProblem& problem,
                                     const Eigen::VectorXd& u) {
  const Configuration c = system.fromScaled(u);
  const auto& nominal = problem.nominal.configuration.forces;
  int worst = 0;
  for (int i = 1; i < system.cableCount(); ++i)
    if (c.forces(i, 0) / nominal(i, 0) < c.forces(worst, 0) / nominal(worst, 0)) worst = i;
  return {worst, c.forces(worst, 0) / nominal(worst, 0)};
}

std::string forceText(const char* what, int cable, double force, double share) {
  char text[200];
  std::snprintf(text, sizeof text,
                "; cable %d %s (its horizontal force falls to %.3g N, %.1f %% of nominal)",
                cable + 1, what, force, 100 * share);
  return text;
}

// Tells a slack cable from a box too wide for a tube, on the branch itself: at the box's centre
// (the solution u) the slackest cable; where the tube's tangent took a cable's force to 0, the
// branch at the corner where the tangent put it lowest, reached by continuation from the centre.
std::string slackness(const SquareSystem& system, const ExtremaProblem& problem,
                      const CableParameters& centre, const Eigen::VectorXd& u,
                      const TubeFailure& failure) {
  const auto [cable, share] = slackestShare(system, problem, u);
  if (share < kSagFraction)
    return forceText("sags at the box's centre", cable,
                     share * problem.nominal.configuration.forces(cable, 0), share);
  if (failure.cable < 0) return "";
  const int i = failure.cable;
  const double nominal = problem.nominal.configuration.forces(i, 0);
  try {
    const Eigen::VectorXd corner = continueBranch(system, u, centre, failure.lowestCorner);
    const double fx = system.fromScaled(corner).forces(i, 0);
    return forceText(fx / nominal < kSagFraction
                         ? "sags at the corner where the tangent put it lowest"
                         : "keeps pulling at the corner where the tangent put it lowest: the "
                           "box is too wide",
                     i, fx, fx / nominal);
  } catch (const BranchLost& e) {
    return "; the branch is lost towards that corner: " + std::string(e.what());
  }
}

// An unresolved box and why. The reason reported: a sagging or slack cable if any box met one
// (the user can act on it), else the first.
void giveUp(BranchCover& cover, const std::vector<Interval>& box, const std::string& why) {
  auto namesCable = [](const std::string& s) {
    return s.find(" sags ") != std::string::npos || s.find("slack") != std::string::npos;
  };
  if (cover.unresolved.empty() || (namesCable(why) && !namesCable(cover.reason)))
    cover.reason = why;
  cover.unresolved.push_back(box);
}

// The cover's first phase: tubes tried on the whole box, then on the halves of every box whose
// proof failed, a wave of boxes at a time on every core, until every box is proven or a limit
// gives it up.
class CoverWaves {
 public:
  CoverWaves(const ExtremaProblem& problem, const SquareSystem& system, const CoverOptions& options,
             BranchCover& cover)
      : problem_(problem),
        system_(system),
        options_(options),
        cover_(cover),
        bisector_(Bisector::inCompliance(problem.box)),
        u0_(system.toScaled(problem.nominal.configuration)) {}

  // The proven leaves, not yet linked to the nominal branch.
  std::vector<SearchCell> run() {
    std::deque<Pending> todo{
        {problem_.box.sides<Interval>(), 0, {}, false, {u0_, problem_.nominal.parameters}}};
    while (!todo.empty()) {
      const std::vector<Pending> wave(todo.begin(), todo.end());
      todo.clear();
      std::vector<Attempt> results(wave.size());
      parallelFor(wave.size(), [&](std::size_t k) { results[k] = attempt(wave[k]); });
      for (const Attempt& a : results) cover_.tubesTried += a.late ? 0 : 1;
      // The wave's cells first, so that the budget its failed boxes meet counts all of them.
      std::vector<std::size_t> order;
      for (const bool proven : {true, false})
        for (std::size_t k = 0; k < wave.size(); ++k)
          if ((results[k].proof != nullptr) == proven) order.push_back(k);
      for (const std::size_t k : order) settle(wave[k], results[k], todo);
    }
    return std::move(leaves_);
  }

 private:
  // A solution on the branch, where the continuation to a box's centre starts.
  struct BranchPoint {
    Eigen::VectorXd u;
    CableParameters parameters;
  };
  struct Pending {
    std::vector<Interval> box;
    int depth;
    RemainderHint hint;  // from the failed tube of the box it was cut from
    bool cellAlone;      // that box's failure was tubeSpent
    BranchPoint start;   // the centre of that box (a short path), else the nominal solution
  };
  struct Attempt {
    std::shared_ptr<const BranchProof> proof;
    std::string why;
    bool late = false;    // not tried: the cover's time was up
    TubeFailure failure;  // where the proof failed: the side it weighed, its predicted cuts
    bool family = false;  // the IK family was not enclosed over the box
    std::optional<BranchPoint> centre;  // the branch at the box's centre, once reached
  };

  // One tube around the branch's solution at the box's centre.
  Attempt attempt(const Pending& c) const {
    Attempt a;
    // The clock is read before every tube, so that a wave stops within one tube of the limit.
    if (clock_.expired()) {
      a.late = true;
      return a;
    }
    try {
      const IntervalParameters P = parametersOf(problem_, c.box);
      const CableParameters centre = midpoint(P);
      const Eigen::VectorXd u = continueBranch(system_, c.start.u, c.start.parameters, centre,
                                               c.depth > 0 ? fromParent_ : ContinuationOptions{});
      a.centre = BranchPoint{u, centre};
      a.proof = proveBranch(system_, P, u, &a.failure, &c.hint, c.cellAlone);
      if (!a.proof)
        a.why = a.failure.reason + slackness(system_, problem_, midpoint(P), u, a.failure);
    } catch (const ModelError& e) {
      a.why = std::string("the branch was lost: ") + e.what();
    } catch (const FamilyNotEnclosed& e) {
      a.why = e.what();
      a.family = true;
    }
    return a;
  }

  // Each box is a leaf, given up at a limit, or cut.
  void settle(const Pending& c, Attempt& result, std::deque<Pending>& todo) {
    cover_.depth = std::max(cover_.depth, c.depth);
    if (result.proof) {
      leaves_.push_back({c.box, std::move(result.proof), c.depth});
      return;
    }
    if (result.late) {
      giveUp(cover_, c.box,
             std::string("no proof of the branch on part of the box (") + clock_.why() +
                 " of the cover reached before it was tried)");
      return;
    }
    const std::vector<std::vector<Interval>> pieces = cut(c.box, result);
    const int depth = c.depth + static_cast<int>(std::log2(pieces.size()) + 0.5);
    // The limit reached, with its value where raising it is the user's remedy.
    std::string limit;
    if (depth > options_.maxDepth)
      limit = "depth limit of the cover reached, " + std::to_string(options_.maxDepth);
    else if (cover_.tubesTried + static_cast<long>(todo.size() + pieces.size()) > budget())
      limit = "box budget of the cover reached, " + budgetText();
    else if (clock_.expired())
      limit = std::string(clock_.why()) + " of the cover reached";
    if (!limit.empty()) {
      giveUp(cover_, c.box,
             "no proof of the branch on part of the box (" + limit + "): " + result.why);
      return;
    }
    // The pieces continue the branch from the failed box's centre; where it was lost on the way
    // there, from where that box started.
    const BranchPoint& start = result.centre ? *result.centre : c.start;
    for (std::vector<Interval> piece : pieces)
      todo.push_back({std::move(piece),
                      depth,
                      {result.failure.residual, depth - c.depth},
                      result.failure.tubeSpent,
                      start});
  }

  // The tries allowed so far: the base budget and what the cells proven have earned.
  long budget() const {
    return options_.maxBoxes + options_.triesPerCell * static_cast<long>(leaves_.size());
  }
  std::string budgetText() const {
    std::string text = std::to_string(budget()) + " tubes";
    if (options_.triesPerCell == 0) return text;
    if (leaves_.empty())
      return text + " (it grows by " + std::to_string(options_.triesPerCell) +
             " for each cell proven; none was)";
    return text + " (" + std::to_string(options_.maxBoxes) + ", and " +
           std::to_string(options_.triesPerCell) + " for each of the " +
           std::to_string(leaves_.size()) + " cells proven by then)";
  }

  // Where a failed box is cut: into the pieces its proof predicted would prove (halved that many
  // times where it failed far from holding, first along the side that hurt it most and then
  // along the widest sides, or each side a predicted column moves halved that many times), else
  // in two along the side that hurt the proof most (halving the others would cost cells for
  // nothing).
  std::vector<std::vector<Interval>> cut(const std::vector<Interval>& box,
                                         const Attempt& result) const {
    std::vector<std::vector<Interval>> pieces{box};
    auto halveAll = [&](auto side) {
      std::vector<std::vector<Interval>> halved;
      for (const std::vector<Interval>& p : pieces) {
        auto [low, high] = bisector_.bisect(p, side(p));
        halved.push_back(std::move(low));
        halved.push_back(std::move(high));
      }
      pieces = std::move(halved);
    };
    const std::vector<int> heaviest = sidesMoving(result.failure.heaviestColumn);
    for (int h = 0; h < result.failure.widestHalvings; ++h)
      halveAll([&](const std::vector<Interval>& p) {
        return h == 0 ? bisector_.side(p, heaviest) : bisector_.side(p);
      });
    if (pieces.size() > 1) return pieces;
    const std::vector<int>& halvings = result.failure.halvings;
    for (int column = 0; column < static_cast<int>(halvings.size()); ++column) {
      const int side = bisector_.side(box, sidesMoving(column));
      for (int h = 0; h < halvings[column]; ++h)
        halveAll([side](const std::vector<Interval>&) { return side; });
    }
    if (pieces.size() > 1) return pieces;
    std::vector<int> hurting;
    if (result.family) {
      for (int j = 0; j < problem_.box.size(); ++j)
        if (problem_.box[j].kind == ParameterKind::IkClosure) hurting.push_back(j);
    } else {
      hurting = sidesMoving(result.failure.heaviestColumn);
    }
    auto [low, high] = bisector_.bisect(box, bisector_.side(box, hurting));
    return {std::move(low), std::move(high)};
  }

  // The box's sides that move H_p's column (none for -1, an unknown column).
  std::vector<int> sidesMoving(int column) const {
    std::vector<int> sides;
    for (int j = 0; j < problem_.box.size(); ++j)
      if (column >= 0 && problem_.box.moves(j, column)) sides.push_back(j);
    return sides;
  }

  const ExtremaProblem& problem_;
  const SquareSystem& system_;
  const CoverOptions& options_;
  BranchCover& cover_;
  const Bisector bisector_;
  const Eigen::VectorXd u0_;
  const StopClock clock_{options_.seconds};
  std::vector<SearchCell> leaves_;
  // A box's centre is only where its proof starts: the proof and the links across shared faces
  // tie each cell to the nominal branch. So the short continuation from the centre of the box a
  // piece was cut from skips its Kantorovich tests (the whole box's, from the nominal solution,
  // keeps them).
  const ContinuationOptions fromParent_ = [] {
    ContinuationOptions o;
    o.kantorovichSteps = false;
    return o;
  }();
};

// When no proven leaf holds the nominal parameters (a box that does not contain them: worn
// cables, a length offset), the branch is followed from the nominal solution by a continuation
// whose every step is proven (CertifiedContinuation.hpp) to the point of the nearest leaf closest
// to the nominal; the leaf is on the branch when the path's enclosure there lies where the leaf's
// solution is unique.
// Tries the nearest few leaves; returns the one linked.
std::optional<std::size_t> linkByContinuation(const ExtremaProblem& problem,
                                              const SquareSystem& system,
                                              const std::vector<SearchCell>& leaves,
                                              const std::vector<Interval>& nominalPoint,
                                              const StopClock& clock) {
  constexpr std::size_t kTried = 4;
  const std::vector<Interval> root = problem.box.sides<Interval>();
  // The nominal point clamped into a leaf, and its distance from the nominal (each side relative
  // to the whole box's).
  struct Nearest {
    double distance;
    std::size_t leaf;
    Eigen::VectorXd point;
  };
  std::vector<Nearest> order;
  for (std::size_t a = 0; a < leaves.size(); ++a) {
    const std::vector<Interval>& box = leaves[a].box;
    Nearest n{0.0, a, Eigen::VectorXd(static_cast<int>(box.size()))};
    for (std::size_t j = 0; j < box.size(); ++j) {
      const double x = nominalPoint[j].lo;
      n.point[static_cast<int>(j)] = std::clamp(x, box[j].lo, box[j].hi);
      const double scale = root[j].width() > 0 ? root[j].width() : 1.0;
      n.distance = std::max(n.distance, std::abs(n.point[static_cast<int>(j)] - x) / scale);
    }
    order.push_back(std::move(n));
  }
  std::sort(order.begin(), order.end(), [](const Nearest& a, const Nearest& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.leaf < b.leaf);
  });
  const CableParameters p0 = nominalOfBox(problem);
  for (std::size_t k = 0; k < std::min(kTried, order.size()) && !clock.expired(); ++k) {
    const SearchCell& leaf = leaves[order[k].leaf];
    const CableParameters target = problem.box.at(p0, order[k].point);
    try {
      const CertifiedPath path = certifiedContinuation(
          system, system.toScaled(problem.nominal.configuration), p0, target, 1.0 / 1024, &clock);
      if (proofOf(leaf).uniqueAt(system, pointParameters(target), path.end)) return order[k].leaf;
    } catch (const ModelError&) {
      // No proven path to this leaf: try the next one.
    }
  }
  return std::nullopt;
}

// The cover's second phase: the leaves linked to the nominal solution, then across shared
// faces; the linked ones are the cover's cells, the others unresolved. It runs on the cover's
// clock: once that expires, the leaves not yet linked stay unresolved.
void linkToNominal(const ExtremaProblem& problem, const SquareSystem& system,
                   std::vector<SearchCell> leaves, BranchCover& cover, const StopClock& clock) {
  std::vector<char> linked(leaves.size(), 0);
  std::vector<std::size_t> frontier;
  std::vector<Interval> nominalPoint;
  for (const BoxCoordinate& q : problem.box.coordinates()) nominalPoint.emplace_back(q.nominal);
  const auto nominal = proveBranch(system, pointParameters(nominalOfBox(problem)),
                                   system.toScaled(problem.nominal.configuration));
  for (std::size_t a = 0; a < leaves.size() && nominal; ++a)
    if (common(leaves[a].box, nominalPoint) &&
        followsBranch(system, *nominal, proofOf(leaves[a]))) {
      linked[a] = 1;
      frontier.push_back(a);
    }
  if (frontier.empty()) {
    const std::optional<std::size_t> reached =
        linkByContinuation(problem, system, leaves, nominalPoint, clock);
    if (reached) {
      linked[*reached] = 1;
      frontier.push_back(*reached);
    }
  }
  while (!frontier.empty() && !clock.expired()) {
    const std::size_t a = frontier.back();
    frontier.pop_back();
    for (std::size_t b = 0; b < leaves.size(); ++b) {
      if (linked[b]) continue;
      const auto shared = common(leaves[a].box, leaves[b].box);
      if (!shared) continue;
      const IntervalParameters q = pointParameters(midpoint(parametersOf(problem, *shared)));
      if (sameBranchAt(system, proofOf(leaves[a]), proofOf(leaves[b]), q) || [&] {
            const auto at = proveWithin(system, proofOf(leaves[a]), q);
            return at && followsBranch(system, *at, proofOf(leaves[b]));
          }()) {
        linked[b] = 1;
        frontier.push_back(b);
      }
    }
  }
  for (std::size_t a = 0; a < leaves.size(); ++a) {
    if (linked[a]) {
      const CellProof* proof = leaves[a].proof.get();
      cover.poseCells +=
          dynamic_cast<const PoseProof*>(proof) || dynamic_cast<const MonotoneProof*>(proof) ? 1
                                                                                             : 0;
      cover.cells.push_back(std::move(leaves[a]));
    } else {
      giveUp(
          cover, leaves[a].box,
          std::string("a proven part of the box is not linked to the nominal branch") +
              (clock.expired() ? std::string(" (") + clock.why() + " of the cover reached)" : ""));
    }
  }
}

}  // namespace

BranchCover coverBranch(const ExtremaProblem& problem, const SquareSystem& system,
                        const CoverOptions& options) {
  const StopClock clock(options.seconds);
  BranchCover cover;
  std::vector<SearchCell> leaves = CoverWaves(problem, system, options, cover).run();
  linkToNominal(problem, system, std::move(leaves), cover, clock);
  cover.seconds = clock.elapsed();
  return cover;
}

}  // namespace cdpr
