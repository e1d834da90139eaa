#include "solvers/Solver.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include "problem/TextNumber.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/Starts.hpp"

namespace cdpr {

const char* statusName(SolveStatus s) {
  switch (s) {
    case SolveStatus::Converged:
      return "converged";
    case SolveStatus::IterationLimit:
      return "iteration limit";
    case SolveStatus::TimeLimit:
      return "time limit";
    case SolveStatus::Failed:
      break;
  }
  return "failed";
}

void Evaluations::add(const Evaluations& o) {
  objective += o.objective;
  gradient += o.gradient;
  constraints += o.constraints;
  jacobian += o.jacobian;
  hessian += o.hessian;
  branch += o.branch;
}

double OptionValues::number(const std::string& key, double fallback) const {
  const auto it = numbers_.find(key);
  return it == numbers_.end() ? fallback : it->second;
}

std::string OptionValues::choice(const std::string& key, const std::string& fallback) const {
  const auto it = choices_.find(key);
  return it == choices_.end() ? fallback : it->second;
}

Solver::Solver(std::string name, std::string description, Capabilities capabilities,
               std::vector<OptionSpec> options)
    : name_(std::move(name)),
      description_(std::move(description)),
      capabilities_(capabilities),
      options_(std::move(options)) {}

OptionValues Solver::parseOptions(const std::map<std::string, std::string>& given) const {
  OptionValues values;
  for (const auto& entry : given) {
    // Named references, not structured bindings: a lambda may not capture those before C++20.
    const std::string& key = entry.first;
    const std::string& value = entry.second;
    const auto spec = std::find_if(options_.begin(), options_.end(),
                                   [&](const OptionSpec& o) { return o.name == key; });
    if (spec == options_.end())
      throw std::invalid_argument("backend " + name_ + " has no option \"" + key + "\"" +
                                  (options_.empty() ? " (it takes none)" : ""));
    if (!spec->choices.empty()) {
      if (std::find(spec->choices.begin(), spec->choices.end(), value) == spec->choices.end()) {
        std::string list;
        for (const auto& c : spec->choices) list += (list.empty() ? "" : ", ") + c;
        throw std::invalid_argument(key + " must be one of " + list + ", not \"" + value + "\"");
      }
      values.setChoice(key, value);
      continue;
    }
    const std::optional<double> number = wholeNumber(value);
    if (!number) throw std::invalid_argument(key + " must be a number, not \"" + value + "\"");
    if (!(*number > 0))
      throw std::invalid_argument(key + " must be positive, not \"" + value + "\"");
    values.setNumber(key, *number);
  }
  return values;
}

ExtremaAnswer ExtremumSolver::solve(const ExtremaQuery& query) const {
  const auto started = std::chrono::steady_clock::now();
  ExtremaAnswer answer;
  if (query.problem->box.size() == 0) {
    // No uncertain parameter: the nominal point is the whole box, and no optimiser is asked (a
    // problem of no variables is an error to several of them).
    for (std::size_t t = 0; t < query.targets.size(); ++t) {
      ExtremumSolution s;
      s.status = SolveStatus::Converged;
      s.code = "empty box";
      s.hasPoint = true;
      s.point = Eigen::VectorXd(0);
      answer.solutions.push_back(std::move(s));
    }
    return answer;
  }
  for (std::size_t t = 0; t < query.targets.size(); ++t) {
    ExtremumQuery one;
    one.problem = query.problem;
    one.quantity = query.targets[t].quantity;
    one.maximize = query.targets[t].maximize;
    one.limits = query.run.limits;
    one.options = query.run.options;
    const Eigen::VectorXd candidate =
        t < query.candidates.size() ? query.candidates[t] : Eigen::VectorXd();
    ExtremumSolution s =
        solveFromStarts(*this, one, startingPoints(*query.problem, query.run.start, candidate));
    answer.evaluations += s.evaluations.branch + s.evaluations.objective;
    answer.solutions.push_back(std::move(s));
  }
  answer.seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return answer;
}

}  // namespace cdpr
