#include "certify/BranchCover.hpp"

#include <chrono>
#include <cstdio>
#include <deque>

#include "kinematics/Continuation.hpp"
#include "parallel/ParallelFor.hpp"

namespace cdpr {

IntervalParameters parametersOf(const ExtremaProblem& problem, const std::vector<Interval>& box) {
  return problem.box.at<Interval>(problem.nominal.parameters, box);
}

namespace {

// The common part of two boxes; empty when a side does not meet.
std::optional<std::vector<Interval>> common(const std::vector<Interval>& a,
                                            const std::vector<Interval>& b) {
  std::vector<Interval> c(a.size());
  for (std::size_t j = 0; j < a.size(); ++j) {
    c[j] = intersect(a[j], b[j]);
    if (c[j].lo > c[j].hi) return std::nullopt;
  }
  return c;
}

// Two tubes follow the same solution at q when one's slice there lies in the other's: each
// slice holds exactly one solution.
bool slicesNest(const BranchTube& a, const BranchTube& b, const IntervalParameters& q) {
  const IntervalVector sa = a.enclosure(q), sb = b.enclosure(q);
  bool aInB = true, bInA = true;
  for (std::size_t j = 0; j < sa.size(); ++j) {
    aInB = aInB && sb[j].contains(sa[j]);
    bInA = bInA && sa[j].contains(sb[j]);
  }
  return aInB || bInA;
}

// What a failed proof owes to a cable going slack: a cable whose horizontal force at the box's
// centre has fallen below kSlackFraction of its nominal value hangs rather than pulls, and the
// sagging branch turns too fast for a proof.
constexpr double kSlackFraction = 0.1;

std::string slackness(const SquareSystem& system, const ExtremaProblem& problem,
                      const Eigen::VectorXd& u) {
  const Configuration c = system.fromScaled(u);
  const auto& nominal = problem.nominal.configuration.forces;
  for (int i = 0; i < system.cableCount(); ++i) {
    const double share = c.forces(i, 0) / nominal(i, 0);
    if (share < kSlackFraction) {
      char text[160];
      std::snprintf(text, sizeof text,
                    "; cable %d goes slack there (its horizontal force falls to %.3g N, %.1f %% "
                    "of nominal)",
                    i + 1, c.forces(i, 0), 100 * share);
      return text;
    }
  }
  return "";
}

// An unresolved box and why. The reason reported: a slack cable if any box met one (the user can
// act on it), else the first.
void giveUp(BranchCover& cover, const std::vector<Interval>& box, const std::string& why) {
  const bool slack = why.find("slack") != std::string::npos;
  if (cover.unresolved.empty() || (slack && cover.reason.find("slack") == std::string::npos))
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
    std::deque<Pending> todo{{problem_.box.sides<Interval>(), 0}};
    while (!todo.empty()) {
      const std::vector<Pending> wave(todo.begin(), todo.end());
      todo.clear();
      std::vector<Attempt> results(wave.size());
      parallelFor(wave.size(), [&](std::size_t k) { results[k] = attempt(wave[k]); });
      cover_.tubesTried += static_cast<long>(wave.size());
      for (std::size_t k = 0; k < wave.size(); ++k) settle(wave[k], results[k], todo);
    }
    return std::move(leaves_);
  }

 private:
  struct Pending {
    std::vector<Interval> box;
    int depth;
  };
  struct Attempt {
    std::optional<BranchTube> tube;
    std::string why;
  };

  // One tube around the branch's solution at the box's centre.
  Attempt attempt(const Pending& c) const {
    Attempt a;
    const IntervalParameters P = parametersOf(problem_, c.box);
    try {
      const Eigen::VectorXd u =
          continueBranch(system_, u0_, problem_.nominal.parameters, midpoint(P));
      a.tube = proveTube(system_, P, u, &a.why);
      if (!a.tube) a.why += slackness(system_, problem_, u);
    } catch (const ModelError& e) {
      a.why = std::string("the branch was lost: ") + e.what();
    }
    return a;
  }

  // In the wave's order, each box is a leaf, given up at a limit, or cut in two.
  void settle(const Pending& c, Attempt& result, std::deque<Pending>& todo) {
    cover_.depth = std::max(cover_.depth, c.depth);
    if (result.tube) {
      leaves_.push_back({c.box, std::make_shared<TubeProof>(std::move(*result.tube)), c.depth});
      return;
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    const char* limit = c.depth >= options_.maxDepth ? "depth limit"
                        : cover_.tubesTried + static_cast<long>(todo.size()) + 2 > options_.maxBoxes
                            ? "box budget"
                        : elapsed > options_.seconds ? "time limit"
                                                     : nullptr;
    if (limit) {
      giveUp(cover_, c.box,
             std::string("no proof of the branch on part of the box (") + limit +
                 " of the cover reached): " + result.why);
      return;
    }
    auto [low, high] = bisector_.bisect(c.box);
    todo.push_back({std::move(low), c.depth + 1});
    todo.push_back({std::move(high), c.depth + 1});
  }

  const ExtremaProblem& problem_;
  const SquareSystem& system_;
  const CoverOptions& options_;
  BranchCover& cover_;
  const Bisector bisector_;
  const Eigen::VectorXd u0_;
  const std::chrono::steady_clock::time_point started_ = std::chrono::steady_clock::now();
  std::vector<SearchCell> leaves_;
};

// The cover's second phase: the leaves linked to the nominal solution, then across shared
// faces; the linked ones are the cover's cells, the others unresolved.
void linkToNominal(const ExtremaProblem& problem, const SquareSystem& system,
                   std::vector<SearchCell> leaves, BranchCover& cover) {
  std::vector<char> linked(leaves.size(), 0);
  std::vector<std::size_t> frontier;
  std::vector<Interval> nominalPoint;
  for (const BoxCoordinate& q : problem.box.coordinates()) nominalPoint.emplace_back(q.nominal);
  const auto nominalTube = proveTube(system, pointParameters(problem.nominal.parameters),
                                     system.toScaled(problem.nominal.configuration));
  for (std::size_t a = 0; a < leaves.size() && nominalTube; ++a)
    if (common(leaves[a].box, nominalPoint) && followsBranch(*nominalTube, tubeOf(leaves[a]))) {
      linked[a] = 1;
      frontier.push_back(a);
    }
  while (!frontier.empty()) {
    const std::size_t a = frontier.back();
    frontier.pop_back();
    for (std::size_t b = 0; b < leaves.size(); ++b) {
      if (linked[b]) continue;
      const auto shared = common(leaves[a].box, leaves[b].box);
      if (!shared) continue;
      const IntervalParameters q = pointParameters(midpoint(parametersOf(problem, *shared)));
      if (slicesNest(tubeOf(leaves[a]), tubeOf(leaves[b]), q) || [&] {
            const auto at = proveWithin(system, tubeOf(leaves[a]), q);
            return at && followsBranch(*at, tubeOf(leaves[b]));
          }()) {
        linked[b] = 1;
        frontier.push_back(b);
      }
    }
  }
  for (std::size_t a = 0; a < leaves.size(); ++a) {
    if (linked[a])
      cover.cells.push_back(std::move(leaves[a]));
    else
      giveUp(cover, leaves[a].box, "a proven part of the box is not linked to the nominal branch");
  }
}

}  // namespace

BranchCover coverBranch(const ExtremaProblem& problem, const SquareSystem& system,
                        const CoverOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  BranchCover cover;
  std::vector<SearchCell> leaves = CoverWaves(problem, system, options, cover).run();
  linkToNominal(problem, system, std::move(leaves), cover);
  cover.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return cover;
}

}  // namespace cdpr
