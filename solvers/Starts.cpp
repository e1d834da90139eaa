#include "solvers/Starts.hpp"

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "problem/TextNumber.hpp"
#include "runtime/StopClock.hpp"
#include "solvers/Recheck.hpp"

namespace cdpr {

StartRule parseStartRule(const std::string& text) {
  if (text == "nominal") return {StartRule::Kind::Nominal, 1};
  if (text == "vertex") return {StartRule::Kind::Vertex, 1};
  const std::string prefix = "random:";
  if (text.compare(0, prefix.size(), prefix) == 0) {
    const std::string n = text.substr(prefix.size());
    const std::optional<double> count = wholeNumber(n);
    // Each start is a whole optimisation with its own time limit: 10000 of them is hours.
    if (count && *count >= 1 && *count == std::floor(*count) && *count <= 10000)
      return {StartRule::Kind::Random, static_cast<int>(*count)};
    throw std::invalid_argument("random:N needs a whole N from 1 to 10000, not \"" + n + "\"");
  }
  throw std::invalid_argument("expected nominal, vertex or random:N, not \"" + text + "\"");
}

std::vector<Eigen::VectorXd> startingPoints(const ExtremaProblem& problem, const StartRule& rule,
                                            const Eigen::VectorXd& vertexCandidate) {
  switch (rule.kind) {
    case StartRule::Kind::Nominal:
      return {problem.box.nominalPoint()};
    case StartRule::Kind::Vertex:
      return {vertexCandidate.size() ? vertexCandidate : problem.box.nominalPoint()};
    case StartRule::Kind::Random:
      break;
  }
  std::mt19937 rng(1);  // seeded: the same starts every run
  std::vector<Eigen::VectorXd> starts;
  for (int s = 0; s < rule.count; ++s) {
    Eigen::VectorXd p(problem.box.size());
    for (int j = 0; j < p.size(); ++j)
      p[j] =
          std::uniform_real_distribution<double>(problem.box[j].lower, problem.box[j].upper)(rng);
    starts.push_back(p);
  }
  return starts;
}

ExtremumSolution solveFromStarts(const ExtremumSolver& backend, ExtremumQuery query,
                                 const std::vector<Eigen::VectorXd>& starts) {
  auto usable = [](const ExtremumSolution& s) {
    return s.feasible && s.status != SolveStatus::Failed;
  };
  ExtremumSolution best;
  Evaluations total;
  double seconds = 0;
  const StopClock clock(query.limits.seconds);
  std::size_t run = 0;
  for (const Eigen::VectorXd& start : starts) {
    if (run > 0 && clock.expired()) break;
    query.start = start;
    // Positive always: a limit of 0 is no limit to some optimisers (NLopt).
    query.limits.seconds = std::max(clock.remaining(), 1e-9);
    ExtremumSolution s = solveExtremum(backend, query);
    total.add(s.evaluations);
    seconds += s.seconds;
    const bool better = !usable(best) || (query.maximize ? s.checkedValue > best.checkedValue
                                                         : s.checkedValue < best.checkedValue);
    if (run++ == 0 || (usable(s) && better)) best = std::move(s);
  }
  best.evaluations = total;
  best.seconds = seconds;
  if (run < starts.size()) {
    const std::string cut = std::to_string(run) + " of " + std::to_string(starts.size()) +
                            " starts run: " + clock.why();
    if (!usable(best)) best.status = SolveStatus::TimeLimit;
    best.message = best.message.empty() ? cut : cut + "; " + best.message;
  }
  return best;
}

}  // namespace cdpr
