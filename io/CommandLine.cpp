#include "io/CommandLine.hpp"

#include <cmath>
#include <set>
#include <sstream>
#include <stdexcept>

#include "problem/InputError.hpp"
#include "problem/TextNumber.hpp"
#include "solvers/Starts.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {

std::vector<std::string> commaList(const std::string& text, const std::string& option) {
  std::vector<std::string> items;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) throw InputError(option, "", "an empty item in \"" + text + "\"");
    items.push_back(item);
  }
  if (!text.empty() && text.back() == ',')
    throw InputError(option, "", "an empty item in \"" + text + "\"");
  return items;
}

const Solver& solverNamed(const std::string& name, const std::string& option) {
  const Solver* backend = findSolver(name);
  if (backend && backend->available()) return *backend;
  std::string names;
  for (const Solver* b : allSolvers())
    if (b->available()) names += (names.empty() ? "" : ", ") + b->name();
  throw InputError(option, "",
                   (backend ? "backend \"" + name + "\" is not in this build"
                            : "unknown backend \"" + name + "\"") +
                       " (this build has: " + names + ")");
}

RunSettings runSettings(const RunOptions& o, const std::vector<const Solver*>& backends) {
  RunSettings r;
  try {
    r.start = parseStartRule(o.start);
  } catch (const std::invalid_argument& e) {
    throw InputError("--start", "", e.what());
  }
  if (!(o.maxIterations >= 1)) throw InputError("--max-iterations", "", "must be at least 1");
  r.limits = {o.maxIterations, positiveOption(o.seconds, "--time-limit")};
  std::map<std::string, std::string> given;
  for (const std::string& kv : o.opts) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--opt", "", "expected key=value, not \"" + kv + "\"");
    given[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  for (const Solver* b : backends) {
    try {
      r.options = b->parseOptions(given);
    } catch (const std::invalid_argument& e) {
      throw InputError("--opt", "", e.what());
    }
  }
  return r;
}

QuantityChoice parseQuantities(const std::string& text) {
  QuantityChoice q;
  for (const std::string& item : commaList(text, "--quantities")) {
    if (item == "pose")
      q.pose = true;
    else if (item == "tensions")
      q.tensions = true;
    else
      throw InputError("--quantities", "",
                       "unknown quantity \"" + item + "\" (known: pose, tensions)");
  }
  if (!q.pose && !q.tensions)
    throw InputError("--quantities", "", "names no quantity (known: pose, tensions)");
  return q;
}

void applyAt(const std::vector<std::string>& specs, const Robot& robot, CableParameters& p) {
  const int cables = robot.cableCount(), dof = robot.dof();
  std::set<std::string> seen;
  for (const std::string& spec : specs) {
    const auto eq = spec.find('=');
    const std::string kind = spec.substr(0, eq);
    const bool mass = kind == "platform_mass", wrench = kind == "external_wrench";
    if (eq == std::string::npos || (kind != "E" && kind != "L0" && !mass && !wrench))
      throw InputError("--at", kind,
                       "expected E=v1,...,vn, L0=v1,...,vn, platform_mass=m or "
                       "external_wrench=w1,...,w" +
                           std::to_string(dof) + ", found \"" + spec + "\"");
    if (!seen.insert(kind).second) throw InputError("--at", kind, "given twice");
    std::vector<double> values;
    for (const std::string& item : commaList(spec.substr(eq + 1), "--at")) {
      const std::optional<double> v = wholeNumber(item);
      // Lengths and moduli are positive, a mass not negative, a wrench any finite number.
      if (!v || !(wrench || (mass ? *v >= 0 : *v > 0)))
        throw InputError("--at", kind,
                         "\"" + item + "\" is not a " +
                             (wrench ? "number"
                              : mass ? "non-negative number"
                                     : "positive number"));
      if (kind == "E" && !acceptedModulus(*v)) throw InputError("--at", kind, modulusProblem(*v));
      values.push_back(*v);
    }
    const int count = mass ? 1 : wrench ? dof : cables;
    if (static_cast<int>(values.size()) != count)
      throw InputError("--at", kind,
                       "needs " + std::to_string(count) +
                           (mass     ? " value"
                            : wrench ? " values (one per wrench component)"
                                     : " values (one per cable)") +
                           ", found " + std::to_string(values.size()));
    if (mass || wrench) {
      // The load is what the platform carries beyond the robot's own mass and wrench.
      if (p.load.empty()) p.load.assign(kLoadMass + dof, 0.0);
      if (mass) p.load[0] = values[0] - robot.mass;
      for (int k = 0; wrench && k < dof; ++k)
        p.load[kLoadMass + k] = values[k] - robot.externalWrenchComponent(k);
    } else {
      (kind == "E" ? p.E : p.L0) = values;
    }
  }
}

double positiveOption(double value, const std::string& option) {
  if (!(value > 0 && std::isfinite(value)))
    throw InputError(option, "",
                     option == "--time-limit" ? "must be a positive number of seconds"
                                              : "must be a positive number");
  return value;
}

}  // namespace cdpr
