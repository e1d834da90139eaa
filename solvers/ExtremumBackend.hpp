// One extremum asked of an optimisation backend, and what comes back (issue 4): the min or max
// of one quantity (problem/Quantity.hpp) over the uncertainty box, on the robot's branch. A
// backend is a stateless function of the query; solveExtremum (Recheck.hpp) wraps it, times it,
// and re-checks the point it returns itself.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "problem/ExtremaProblem.hpp"
#include "problem/Quantity.hpp"

namespace cdpr {

struct SolveLimits {
  int iterations = 200;  // the backend's iterations (evaluations for derivative-free methods)
  double seconds = 10;   // wall time
};

struct ExtremumQuery {
  const ExtremaProblem* problem = nullptr;
  Quantity quantity;
  bool maximize = false;
  Eigen::VectorXd start;  // box coordinates (UncertaintyBox order)
  SolveLimits limits;
  std::map<std::string, std::string> options;  // --opt key=value, passed through
};

// Counted by the interface's own callbacks, never taken from the backend.
struct Evaluations {
  long objective = 0, gradient = 0, constraints = 0, jacobian = 0, hessian = 0;
  long branch = 0;  // solutions of the branch (direct kinematics by continuation)
};

enum class SolveStatus { Converged, IterationLimit, TimeLimit, Failed };
const char* statusName(SolveStatus s);

struct ExtremumSolution {
  SolveStatus status = SolveStatus::Failed;
  std::string code;     // the backend's own return code
  std::string message;  // why, when it failed
  bool hasPoint = false;
  Eigen::VectorXd point;  // box coordinates
  Eigen::VectorXd u;      // scaled unknowns, when the formulation carries them (full space)
  double value = 0;       // the backend's own value of the quantity there
  int iterations = 0;
  Evaluations evaluations;
  double seconds = 0;
  // The interface's re-check (Recheck.hpp): whatever the backend said.
  bool feasible = false;
  std::string recheck;      // why not feasible
  double checkedValue = 0;  // the quantity on the robot's branch at the point
};

// One --opt key a backend accepts: a number, or one of the choices.
struct OptionSpec {
  OptionSpec(std::string n, std::vector<std::string> c = {})  // NOLINT: {"key"} reads well
      : name(std::move(n)), choices(std::move(c)) {}
  std::string name;
  std::vector<std::string> choices;  // empty: the value is a number
};

// A numeric --opt value, or the backend's default (the command line has checked it is a number).
inline double numericOption(const ExtremumQuery& q, const std::string& key, double fallback) {
  const auto it = q.options.find(key);
  return it == q.options.end() ? fallback : std::stod(it->second);
}

struct ExtremumBackend {
  std::string name;
  std::string description;
  std::vector<OptionSpec> options;
  std::function<ExtremumSolution(const ExtremumQuery&)> solve;
};

}  // namespace cdpr
