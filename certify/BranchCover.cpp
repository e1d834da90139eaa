#include "certify/BranchCover.hpp"

#include <chrono>
#include <cstdio>
#include <deque>

#include "parallel/ParallelFor.hpp"
#include "kinematics/Continuation.hpp"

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

}  // namespace

BranchCover coverBranch(const ExtremaProblem& problem, const SquareSystem& system,
                        const CoverOptions& options) {
  const auto started = std::chrono::steady_clock::now();
  BranchCover cover;
  const std::vector<Interval> root = problem.box.sides<Interval>();
  const Eigen::VectorXd u0 = system.toScaled(problem.nominal.configuration);
  const CableParameters& p0 = problem.nominal.parameters;

  struct Pending {
    std::vector<Interval> box;
    int depth;
  };
  std::deque<Pending> todo{{root, 0}};
  std::vector<SearchCell> leaves;
  // The reason reported: a slack cable if any box met one (the user can act on it), else the
  // first.
  auto giveUp = [&](const std::vector<Interval>& box, const std::string& why) {
    const bool slack = why.find("slack") != std::string::npos;
    if (cover.unresolved.empty() || (slack && cover.reason.find("slack") == std::string::npos))
      cover.reason = why;
    cover.unresolved.push_back(box);
  };
  // One tube per box, a wave of boxes at a time on every core; then, in order, each box is a
  // leaf, given up or split.
  struct Attempt {
    std::optional<BranchTube> tube;
    std::string why;
  };
  auto attempt = [&](const Pending& c) {
    Attempt a;
    const IntervalParameters P = parametersOf(problem, c.box);
    try {
      const Eigen::VectorXd u = continueBranch(system, u0, p0, midpoint(P));
      a.tube = proveTube(system, P, u, &a.why);
      if (!a.tube) a.why += slackness(system, problem, u);
    } catch (const ModelError& e) {
      a.why = std::string("the branch was lost: ") + e.what();
    }
    return a;
  };
  while (!todo.empty()) {
    const std::vector<Pending> wave(todo.begin(), todo.end());
    todo.clear();
    std::vector<Attempt> results(wave.size());
    parallelFor(wave.size(), [&](std::size_t k) { results[k] = attempt(wave[k]); });
    cover.tubesTried += static_cast<long>(wave.size());
    for (std::size_t k = 0; k < wave.size(); ++k) {
      const Pending& c = wave[k];
      cover.depth = std::max(cover.depth, c.depth);
      if (results[k].tube) {
        leaves.push_back(
            {c.box, std::make_shared<TubeProof>(std::move(*results[k].tube)), c.depth});
        continue;
      }
      const double elapsed =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
      const char* limit = c.depth >= options.maxDepth ? "depth limit"
                          : cover.tubesTried + static_cast<long>(todo.size()) + 2 > options.maxBoxes
                              ? "box budget"
                          : elapsed > options.seconds ? "time limit"
                                                      : nullptr;
      if (limit) {
        giveUp(c.box, std::string("no proof of the branch on part of the box (") + limit +
                          " of the cover reached): " + results[k].why);
        continue;
      }
      // The widest side relative to the whole box, a modulus measured and halved in its
      // compliance 1/E: the tubes' own coordinate.
      auto isModulus = [&](std::size_t j) {
        return problem.box[static_cast<int>(j)].kind == ParameterKind::E;
      };
      auto share = [&](std::size_t j) {
        const Interval& x = c.box[j];
        const Interval& whole = root[j];
        return isModulus(j) ? (1.0 / x.lo - 1.0 / x.hi) / (1.0 / whole.lo - 1.0 / whole.hi)
                            : x.width() / whole.width();
      };
      int split = 0;
      for (std::size_t j = 1; j < c.box.size(); ++j)
        if (share(j) > share(split)) split = static_cast<int>(j);
      const Interval& side = c.box[split];
      const double m = isModulus(split) ? 2.0 / (1.0 / side.lo + 1.0 / side.hi) : side.mid();
      Pending a = {c.box, c.depth + 1}, b = a;
      a.box[split].hi = m;
      b.box[split].lo = m;
      todo.push_back(a);
      todo.push_back(b);
    }
  }

  // Connection: from the nominal solution, then across shared faces.
  std::vector<char> linked(leaves.size(), 0);
  std::vector<std::size_t> frontier;
  const std::vector<Interval> nominalPoint = [&] {
    std::vector<Interval> p;
    for (const BoxCoordinate& q : problem.box.coordinates()) p.emplace_back(q.nominal);
    return p;
  }();
  const IntervalParameters nominalBox = pointParameters(p0);
  const auto nominalTube = proveTube(system, nominalBox, u0);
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
      giveUp(leaves[a].box, "a proven part of the box is not linked to the nominal branch");
  }
  cover.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return cover;
}

}  // namespace cdpr
