#include "cli/Commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>

#include "cli/Tables.hpp"
#include "io/BenchReport.hpp"
#include "io/CaseFile.hpp"
#include "problem/BuildProblem.hpp"
#include "io/CertificationJson.hpp"
#include "io/ComparisonJson.hpp"
#include "problem/InputError.hpp"
#include "io/ResultJson.hpp"
#include "io/SuiteFile.hpp"
#include "kinematics/Continuation.hpp"
#include "model/IrvineCable.hpp"
#include "model/IrvineCableInverse.hpp"
#include "model/ModelError.hpp"
#include "problem/TextNumber.hpp"
#include "solvers/BackendRegistry.hpp"

namespace cdpr {

namespace {

// --at KIND=v1,v2,...: one value per cable, applied over the nominal parameters.
void applyAt(const std::string& spec, int cables, CableParameters& p) {
  const auto eq = spec.find('=');
  const std::string kind = spec.substr(0, eq);
  if (eq == std::string::npos || (kind != "E" && kind != "L0"))
    throw InputError("--at", kind, "expected E=v1,...,vn or L0=v1,...,vn, found \"" + spec + "\"");
  std::vector<double> values;
  std::stringstream in(spec.substr(eq + 1));
  std::string item;
  while (std::getline(in, item, ',')) {
    const std::optional<double> v = wholeNumber(item);
    if (!v || !(*v > 0))
      throw InputError("--at", kind, "\"" + item + "\" is not a positive number");
    values.push_back(*v);
  }
  if (static_cast<int>(values.size()) != cables)
    throw InputError("--at", kind,
                     "needs " + std::to_string(cables) + " values (one per cable), found " +
                         std::to_string(values.size()));
  (kind == "E" ? p.E : p.L0) = values;
}

}  // namespace

int reportFailure(bool json, const std::string& command, const std::string& message) {
  if (json)
    std::cout << nlohmann::ordered_json{{"command", command},
                                        {"status", "failed"},
                                        {"message", message}}
                     .dump(2)
              << "\n";
  else
    std::cout << command << " failed: " << message << "\n";
  return 1;
}

int runInverseKinematics(const std::string& caseFile, bool json) {
  const CaseDefinition c = loadCase(caseFile);
  const ExtremaProblem problem = buildProblem(c);
  const auto& nominal = problem.nominal;
  if (json) {
    auto doc = configurationJson(c.robot, nominal.configuration, nominal.parameters,
                                 nominal.report.residual);
    doc["case"] = c.name;
    std::cout << doc.dump(2) << "\n";
  } else {
    printConfiguration("case " + c.name + ": inverse kinematics", c.robot, nominal.configuration,
                       nominal.parameters, nominal.report.residual);
  }
  return 0;
}

int runDirectKinematics(const std::string& caseFile, const std::vector<std::string>& at,
                        bool json) {
  const CaseDefinition c = loadCase(caseFile);
  const ExtremaProblem problem = buildProblem(c);
  const auto& nominal = problem.nominal;
  CableParameters target = nominal.parameters;
  for (const auto& spec : at) applyAt(spec, c.robot.cableCount(), target);

  const SquareSystem system(problem.robot, nominal.scaling);
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(nominal.configuration), nominal.parameters, target);
  Eigen::VectorXd H;
  system.residual(u, target, H);
  const Configuration conf = system.fromScaled(u);
  const double residual = H.lpNorm<Eigen::Infinity>();
  if (json) {
    auto doc = configurationJson(c.robot, conf, target, residual);
    doc["case"] = c.name;
    doc["pose_error"] = poseJson(c.robot.kind, conf.pose - nominal.configuration.pose);
    std::cout << doc.dump(2) << "\n";
  } else {
    printConfiguration("case " + c.name + ": direct kinematics on the robot's branch", c.robot,
                       conf, target, residual);
  }
  return 0;
}

namespace {

const Backend& backendNamed(const std::string& name) {
  const Backend* backend = findBackend(name);
  if (backend) return *backend;
  std::string names;
  for (const auto& b : backendRegistry()) names += (names.empty() ? "" : ", ") + b.name;
  throw InputError("--backend", "",
                   "unknown backend \"" + name + "\" (this build has: " + names + ")");
}

// The run settings, checked against what the chosen backends accept.
RunSettings runSettings(const RunOptions& o, const std::vector<const Backend*>& backends) {
  RunSettings r;
  try {
    r.start = parseStartRule(o.start);
  } catch (const std::invalid_argument& e) {
    throw InputError("--start", "", e.what());
  }
  if (!(o.maxIterations >= 1)) throw InputError("--max-iterations", "", "must be at least 1");
  if (!(o.seconds > 0 && std::isfinite(o.seconds)))
    throw InputError("--time-limit", "", "must be a positive number of seconds");
  r.limits = {o.maxIterations, o.seconds};
  for (const std::string& kv : o.opts) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--opt", "", "expected key=value, not \"" + kv + "\"");
    const std::string key = kv.substr(0, eq), value = kv.substr(eq + 1);
    for (const Backend* b : backends) {
      const auto& accepted = b->extremum ? b->extremum->options : std::vector<OptionSpec>{};
      const auto spec = std::find_if(accepted.begin(), accepted.end(),
                                     [&](const OptionSpec& o) { return o.name == key; });
      if (spec == accepted.end())
        throw InputError("--opt", "",
                         "backend " + b->name + " has no option \"" + key + "\"" +
                             (accepted.empty() ? " (it takes none)" : ""));
      if (!spec->choices.empty()) {
        if (std::find(spec->choices.begin(), spec->choices.end(), value) == spec->choices.end()) {
          std::string list;
          for (const auto& c : spec->choices) list += (list.empty() ? "" : ", ") + c;
          throw InputError("--opt", "",
                           key + " must be one of " + list + ", not \"" + value + "\"");
        }
        continue;
      }
      if (!wholeNumber(value))
        throw InputError("--opt", "", key + " must be a number, not \"" + value + "\"");
    }
    r.options[key] = value;
  }
  return r;
}

// --quantities: pose, tensions or both, into the certifier's options.
void chooseQuantities(const std::string& quantities, CertifyOptions& options) {
  options.tensions = false;
  options.pose = false;
  std::stringstream list(quantities);
  for (std::string item; std::getline(list, item, ',');) {
    if (item == "pose")
      options.pose = true;
    else if (item == "tensions")
      options.tensions = true;
    else
      throw InputError("--quantities", "",
                       "unknown quantity \"" + item + "\" (known: pose, tensions)");
  }
  if (!options.pose && !options.tensions)
    throw InputError("--quantities", "", "names no quantity (known: pose, tensions)");
}

}  // namespace

int runExtrema(const std::string& caseFile, const std::string& backendName,
               std::optional<double> alpha, const RunOptions& run, bool json) {
  const Backend& backend = backendNamed(backendName);
  const RunSettings settings = runSettings(run, {&backend});
  if (alpha && !(*alpha > 0 && std::isfinite(*alpha)))
    throw InputError("--alpha", "", "must be a positive number");
  const CaseDefinition c = loadCase(caseFile);
  ExtremaProblem problem = buildProblem(c);
  if (alpha) problem.alpha = *alpha;
  const ExtremaResult result = backend.extremum
                                   ? solvePoseExtrema(*backend.extremum, problem, settings)
                                   : backend.solve(problem);
  if (json)
    std::cout << extremaJson(c.name, problem, result).dump(2) << "\n";
  else
    printExtrema(c.name, problem, result);
  return result.ok ? 0 : 1;
}

int runCompare(const std::string& caseFile, const std::string& backends,
               const std::string& quantities, const RunOptions& run, bool json) {
  ComparisonRequest request;
  chooseQuantities(quantities, request.certify);
  std::vector<const Backend*> chosen;
  if (backends.empty()) {
    for (const auto& b : backendRegistry())
      if (b.name != "certified") request.backends.push_back(b.name);
  } else {
    std::stringstream list(backends);
    for (std::string name; std::getline(list, name, ',');) request.backends.push_back(name);
  }
  for (const std::string& name : request.backends) chosen.push_back(&backendNamed(name));
  request.run = runSettings(run, chosen);
  const CaseDefinition c = loadCase(caseFile);
  const ExtremaProblem problem = buildProblem(c);
  request.certify.alpha = problem.alpha;
  const Comparison result = compareBackends(problem, request);
  if (json)
    std::cout << comparisonJson(c.name, problem, request.certify, result).dump(2) << "\n";
  else
    printComparison(c.name, result);
  return 0;
}

int runCertify(const CertifyRequest& r) {
  CertifyOptions options;
  chooseQuantities(r.quantities, options);
  auto positive = [](const char* option, const std::optional<double>& v) {
    if (v && !(*v > 0 && std::isfinite(*v)))
      throw InputError(option, "", "must be a positive number");
  };
  positive("--alpha", r.alpha);
  positive("--tension-alpha", r.tensionAlpha);
  if (!(r.maxBoxes > 0)) throw InputError("--max-boxes", "", "must be a positive integer");
  if (!(r.seconds > 0 && std::isfinite(r.seconds)))
    throw InputError("--time-limit", "", "must be a positive number of seconds");
  const CaseDefinition c = loadCase(r.caseFile);
  ExtremaProblem problem = buildProblem(c);
  if (r.alpha) problem.alpha = *r.alpha;
  options.alpha = problem.alpha;
  if (r.tensionAlpha) options.tensionAlpha = *r.tensionAlpha;
  options.maxBoxes = r.maxBoxes;
  options.seconds = r.seconds;
  const Certification result = certifyExtrema(problem, options);
  if (r.json)
    std::cout << certificationJson(c.name, problem, options, result).dump(2) << "\n";
  else
    printCertification(c.name, problem, result);
  for (const CertifiedExtremum& e : result.extrema)
    if (!e.certified) return 1;
  return 0;
}

int runBench(const BenchRequest& r) {
  const Suite suite = loadSuite(r.suiteFile);
  std::vector<std::string> names;
  if (!r.backends.empty()) {
    std::stringstream list(r.backends);
    for (std::string name; std::getline(list, name, ',');) names.push_back(name);
  } else if (!suite.backends.empty()) {
    names = suite.backends;
  } else {
    for (const auto& b : backendRegistry())
      if (b.name != "certified") names.push_back(b.name);
  }
  std::vector<const Backend*> chosen;
  for (const std::string& name : names) chosen.push_back(&backendNamed(name));
  ComparisonRequest request;
  request.backends = names;
  request.run = runSettings(r.run, chosen);
  // Per-run limits, so that one case cannot stall the suite: the cover and each search.
  request.certify.cover.maxBoxes = 1024;
  request.certify.cover.seconds = 30;
  request.certify.seconds = 10;

  const std::filesystem::path out(r.out);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error)
    throw InputError("--out", "", "cannot create " + out.string() + ": " + error.message());
  const std::string resultsFile = (out / "results.json").string();
  nlohmann::ordered_json results{
      {"suite", suite.name}, {"backends", names}, {"cases", nlohmann::ordered_json::array()}};
  std::set<std::string> done;
  if (r.resume && std::filesystem::exists(resultsFile)) {
    const nlohmann::ordered_json previous =
        nlohmann::ordered_json::parse(std::ifstream(resultsFile), nullptr, false);
    if (previous.is_discarded() || previous.value("suite", "") != suite.name ||
        previous.value("backends", nlohmann::ordered_json()) != results["backends"])
      throw InputError(resultsFile, "",
                       "is not a run of this suite with these backends: cannot resume");
    results = previous;
    for (const auto& c : results["cases"]) done.insert(c["case"].get<std::string>());
  }
  auto writeAll = [&] {
    writeFileAtomically(resultsFile, results.dump(2) + "\n");
    writeFileAtomically((out / "results.csv").string(), resultsCsv(results));
    writeFileAtomically((out / "report.md").string(), reportMarkdown(results));
    writeFileAtomically((out / "profile.svg").string(), performanceProfileSvg(results));
    writeFileAtomically((out / "gaps.svg").string(), gapsSvg(results));
  };
  const std::size_t total = suite.cases.size();
  for (std::size_t k = 0; k < total; ++k) {
    const CaseDefinition& c = suite.cases[k];
    const int filled = static_cast<int>(30 * k / total);
    std::cerr << "\r[" << std::string(filled, '#') << std::string(30 - filled, '.') << "] " << k + 1
              << "/" << total << " " << c.name << std::string(20, ' ') << std::flush;
    if (done.count(c.name)) continue;
    nlohmann::ordered_json doc;
    try {
      const ExtremaProblem problem = buildProblem(c);
      request.certify.alpha = problem.alpha;
      const Comparison comparison = compareBackends(problem, request);
      doc = comparisonJson(c.name, problem, request.certify, comparison);
      doc["alpha"] = problem.alpha;
      doc["cover"] =
          certificationJson(c.name, problem, request.certify, comparison.certified)["cover"];
    } catch (const ModelError& e) {  // no nominal solution: the case is reported, not run
      doc = {{"case", c.name},
             {"certified", nlohmann::ordered_json::object()},
             {"results", nlohmann::ordered_json::array()},
             {"error", e.what()}};
    }
    results["cases"].push_back(doc);
    writeAll();
  }
  std::cerr << "\r[" << std::string(30, '#') << "] " << total << "/" << total << " done"
            << std::string(40, ' ') << "\n";
  writeAll();
  std::cout << "wrote " << resultsFile << ", results.csv, report.md, profile.svg, gaps.svg in "
            << out.string() << "\n";
  return 0;
}

int runCable(double x, double z, double L0, double EA, double w, bool json) {
  auto check = [](const char* option, double v, bool positive) {
    if (std::isnan(v) || (positive ? !(v > 0) : !(v >= 0)))
      throw InputError(option, "",
                       std::string("must be ") + (positive ? "positive" : "non-negative"));
  };
  check("--x", x, true);
  check("--L0", L0, true);
  check("--EA", EA, true);
  check("--w", w, false);
  if (!std::isfinite(z)) throw InputError("--z", "", "must be a finite number");
  const CableForces f = solveCableForces(x, z, L0, EA, w);
  const double tA = tensionAtWinch(f.Fx, f.Fz, L0, w), tB = tensionAtPlatform(f.Fx, f.Fz);
  if (json) {
    std::cout << nlohmann::ordered_json{{"Fx", f.Fx},
                                        {"Fz", f.Fz},
                                        {"tension_A", tA},
                                        {"tension_B", tB}}
                     .dump(2)
              << "\n";
  } else {
    std::printf("Fx = %.10g N, Fz = %.10g N (force at B)\ntension at A = %.10g N, at B = %.10g N\n",
                f.Fx, f.Fz, tA, tB);
  }
  return 0;
}

int runBackends() {
  for (const auto& b : backendRegistry()) std::cout << b.name << "\n";
  return 0;
}

}  // namespace cdpr
