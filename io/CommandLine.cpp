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

namespace {

// What `--at KIND=...` accepts for each kind: how many values and which numbers.
struct AtKind {
  const char* name;
  enum class Sign { Positive, NonNegative, Any } sign;
  int count;
  const char* per;  // what the count counts, for messages
};

std::vector<AtKind> atKinds(int cables, int dof, int positions) {
  using Sign = AtKind::Sign;
  return {
      {"E", Sign::Positive, cables, "one per cable"},
      {"L0", Sign::Positive, cables, "one per cable"},
      {"platform_mass", Sign::NonNegative, 1, ""},
      {"external_wrench", Sign::Any, dof, "one per wrench component"},
      {"winches", Sign::Any, cables * positions, "the coordinates of every winch in turn"},
      {"attachments", Sign::Any, cables * positions, "the coordinates of every attachment in turn"},
      {"center_of_mass", Sign::Any, positions, "its coordinates"},
      {"linear_density", Sign::NonNegative, cables, "one per cable"},
      {"ik_closure", Sign::Any, cables - dof, "one per closure entry"}};
}

}  // namespace

void applyAt(const std::vector<std::string>& specs, const Robot& robot, CableParameters& p,
             std::vector<double>* closure) {
  const int cables = robot.cableCount(), dof = robot.dof(), positions = robot.positionCount();
  const std::vector<AtKind> kinds = atKinds(cables, dof, positions);
  // The world (platform) coordinates a point's values give: planar x and z, spatial x, y, z.
  const std::vector<int> axes = positions == 2 ? std::vector<int>{0, 2} : std::vector<int>{0, 1, 2};
  std::set<std::string> seen;
  for (const std::string& spec : specs) {
    const auto eq = spec.find('=');
    const std::string name = spec.substr(0, eq);
    const AtKind* kind = nullptr;
    for (const AtKind& k : kinds)
      if (name == k.name) kind = &k;
    if (eq == std::string::npos || !kind)
      throw InputError("--at", name,
                       "expected E=v1,...,vn, L0=v1,...,vn, platform_mass=m, "
                       "external_wrench=w1,...,w" +
                           std::to_string(dof) +
                           ", winches=..., attachments=..., center_of_mass=..., "
                           "linear_density=mu1,...,mun or ik_closure=..., found \"" +
                           spec + "\"");
    if (!seen.insert(name).second) throw InputError("--at", name, "given twice");
    std::vector<double> values;
    for (const std::string& item : commaList(spec.substr(eq + 1), "--at")) {
      const std::optional<double> v = wholeNumber(item);
      const bool ok = v && (kind->sign == AtKind::Sign::Any ||
                            (kind->sign == AtKind::Sign::Positive ? *v > 0 : *v >= 0));
      if (!ok)
        throw InputError("--at", name,
                         "\"" + item + "\" is not a " +
                             (kind->sign == AtKind::Sign::Any        ? "number"
                              : kind->sign == AtKind::Sign::Positive ? "positive number"
                                                                     : "non-negative number"));
      if (name == "E" && !acceptedModulus(*v)) throw InputError("--at", name, modulusProblem(*v));
      values.push_back(*v);
    }
    if (static_cast<int>(values.size()) != kind->count)
      throw InputError("--at", name,
                       "needs " + std::to_string(kind->count) +
                           (kind->count == 1 ? " value" : " values") +
                           (*kind->per ? std::string(" (") + kind->per + ")" : "") + ", found " +
                           std::to_string(values.size()));
    // The load and the geometry are what the platform carries, and where the robot differs,
    // beyond the robot's own.
    if (name == "ik_closure") {
      if (!closure || kind->count == 0)
        throw InputError("--at", name, "the case's nominal solution has no IK closure");
      *closure = values;
    } else if (name == "E" || name == "L0") {
      (name == "E" ? p.E : p.L0) = values;
    } else if (name == "platform_mass" || name == "external_wrench") {
      if (p.load.empty()) p.load.assign(kLoadMass + dof, 0.0);
      if (name == "platform_mass") p.load[0] = values[0] - robot.mass;
      for (int k = 0; name == "external_wrench" && k < dof; ++k)
        p.load[kLoadMass + k] = values[k] - robot.externalWrenchComponent(k);
    } else {
      GeometryLayout layout = p.layout;
      layout.cables = cables;
      layout.winches = layout.winches || name == "winches";
      layout.attachments = layout.attachments || name == "attachments";
      layout.centerOfMass = layout.centerOfMass || name == "center_of_mass";
      layout.densities = layout.densities || name == "linear_density";
      p = inLayout(p, layout);
      auto set = [&](int entry, double offset) {
        p.geometry[static_cast<std::size_t>(entry)] = offset;
      };
      const bool points = name == "winches" || name == "attachments";
      for (int i = 0; points && i < cables; ++i)
        for (int k = 0; k < positions; ++k) {
          const double v = values[static_cast<std::size_t>(i * positions + k)];
          if (name == "winches") set(layout.winch(i, axes[k]), v - robot.winches[i][axes[k]]);
          if (name == "attachments")
            set(layout.attachment(i, axes[k]), v - robot.attachments[i][axes[k]]);
        }
      for (int k = 0; name == "center_of_mass" && k < positions; ++k)
        set(layout.centerOfMassEntry(axes[k]), values[k] - robot.centerOfMass[axes[k]]);
      for (int i = 0; name == "linear_density" && i < cables; ++i)
        set(layout.density(i), values[i] - robot.cables[i].linearDensity);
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
