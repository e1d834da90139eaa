#include "cli/Commands.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numeric>

#include "arena/Comparison.hpp"
#include "arena/ComparisonJson.hpp"
#include "arena/SuiteRun.hpp"
#include "cli/StopOnSignals.hpp"
#include "cli/Tables.hpp"
#include "io/CaseFile.hpp"
#include "io/CertificationJson.hpp"
#include "io/ResultJson.hpp"
#include "io/SuiteFile.hpp"
#include "kinematics/ClosureFamily.hpp"
#include "kinematics/Continuation.hpp"
#include "model/IrvineCable.hpp"
#include "model/IrvineCableInverse.hpp"
#include "model/ModelError.hpp"
#include "problem/BuildProblem.hpp"
#include "problem/InputError.hpp"
#include "solvers/PoseExtrema.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {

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
  std::vector<double> closure;
  applyAt(at, c.robot, target, c.L0 ? nullptr : &closure);
  if (!closure.empty()) {
    // Another member of the IK family at the pose, reached from the nominal one; lengths given
    // by --at L0 still win.
    std::vector<int> entries(closure.size());
    std::iota(entries.begin(), entries.end(), 0);
    const ClosureFamily family(c.robot, nominal, c.closure, entries);
    const NominalSolution member = family.at(closure);
    const bool lengthsGiven = std::any_of(
        at.begin(), at.end(), [](const std::string& spec) { return spec.rfind("L0=", 0) == 0; });
    if (!lengthsGiven) target.L0 = member.parameters.L0;
  }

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

// The backends compare and bench run when none are named: every one this build has but the
// reference itself.
std::vector<std::string> comparedByDefault() {
  std::vector<std::string> names;
  for (const Solver* b : allSolvers())
    if (b->available() && !b->capabilities().certified) names.push_back(b->name());
  return names;
}

std::vector<const Solver*> solversNamed(const std::vector<std::string>& names,
                                        const std::string& option) {
  std::vector<const Solver*> s;
  for (const std::string& name : names) {
    if (std::count(names.begin(), names.end(), name) > 1)
      throw InputError(option, "", "backend \"" + name + "\" is named twice");
    s.push_back(&solverNamed(name, option));
  }
  return s;
}

}  // namespace

int runExtrema(const std::string& caseFile, const std::string& backendName,
               std::optional<double> alpha, const RunOptions& run, bool json) {
  const Solver& backend = solverNamed(backendName, "--backend");
  ExtremaQuery query;
  query.run = runSettings(run, {&backend});
  if (query.run.start.kind != StartRule::Kind::Nominal && !backend.capabilities().usesStarts)
    throw InputError("--start", "",
                     "backend " + backendName +
                         " does not start from a point (it answers every "
                         "extremum at once)");
  if (alpha) positiveOption(*alpha, "--alpha");
  const CaseDefinition c = loadCase(caseFile);
  ExtremaProblem problem = buildProblem(c);
  if (alpha) problem.alpha = *alpha;
  query.problem = &problem;
  query.targets = extremaTargets(problem.robot, true, false);
  if (query.run.start.kind == StartRule::Kind::Vertex) {
    // The candidates of every target: the vertex enumeration's, which must succeed.
    const Candidates candidates = candidatesFor(problem, query.targets, query.run);
    for (const ExtremumSolution& s : candidates.answer.solutions)
      if (!s.hasPoint) throw ModelError("the vertex enumeration failed: " + s.message);
    query.candidates = candidates.points;
  }
  const ExtremaAnswer answer = solveExtrema(backend, query);
  const ExtremaResult result = poseExtremaOf(backend, problem, query, answer);
  if (json)
    std::cout << extremaJson(c.name, problem, result).dump(2) << "\n";
  else
    printExtrema(c.name, problem, result);
  return result.ok ? 0 : 1;
}

int runCompare(const std::string& caseFile, const std::string& backends,
               const std::string& quantities, const RunOptions& run, bool json) {
  ComparisonRequest request;
  const QuantityChoice chosen = parseQuantities(quantities);
  request.pose = chosen.pose;
  request.tensions = chosen.tensions;
  request.backends = backends.empty() ? comparedByDefault() : commaList(backends, "--backends");
  request.run = runSettings(run, solversNamed(request.backends, "--backends"));
  const CaseDefinition c = loadCase(caseFile);
  const ExtremaProblem problem = buildProblem(c);
  const Comparison result = compareBackends(problem, request);
  if (json)
    std::cout << comparisonJson(c.name, problem, result).dump(2) << "\n";
  else
    printComparison(c.name, result);
  return 0;
}

int runCertify(const CertifyRequest& r) {
  const QuantityChoice chosen = parseQuantities(r.quantities);
  if (r.alpha) positiveOption(*r.alpha, "--alpha");
  if (r.tensionAlpha) positiveOption(*r.tensionAlpha, "--tension-alpha");
  // Budgets beyond 1e12 boxes are no budget at all (and would not survive the options' doubles).
  constexpr long kLargestBudget = 1000000000000;
  if (!(r.maxBoxes > 0 && r.maxBoxes <= kLargestBudget))
    throw InputError("--max-boxes", "", "must be a whole number from 1 to 1e12");
  const Solver& certifier = referenceSolver();
  ExtremaQuery query;
  query.run.limits.seconds = positiveOption(r.seconds, "--time-limit");
  query.run.options.setNumber("max_boxes", static_cast<double>(r.maxBoxes));
  if (!(r.coverBoxes > 0 && r.coverBoxes <= kLargestBudget))
    throw InputError("--cover-boxes", "", "must be a whole number from 1 to 1e12");
  query.run.options.setNumber("cover_boxes", static_cast<double>(r.coverBoxes));
  query.run.options.setNumber("cover_seconds",
                              positiveOption(r.coverSeconds, "--cover-time-limit"));
  if (r.tensionAlpha) query.run.options.setNumber("tension_alpha", *r.tensionAlpha);
  const CaseDefinition c = loadCase(r.caseFile);
  ExtremaProblem problem = buildProblem(c);
  if (r.alpha) problem.alpha = *r.alpha;
  query.problem = &problem;
  query.targets = extremaTargets(problem.robot, chosen.pose, chosen.tensions);
  const ExtremaAnswer answer = solveExtrema(certifier, query);
  const Certification& result = *answer.certification;
  if (r.json)
    std::cout << certificationJson(c.name, problem, result).dump(2) << "\n";
  else
    printCertification(c.name, problem, result);
  for (const CertifiedExtremum& e : result.extrema)
    if (!e.certified) return 1;
  return 0;
}

int runBench(const BenchRequest& r) {
  const Suite suite = loadSuite(r.suiteFile);
  SuiteRunRequest request;
  request.backends = !r.backends.empty()       ? commaList(r.backends, "--backends")
                     : !suite.backends.empty() ? suite.backends
                                               : comparedByDefault();
  request.run = runSettings(r.run, solversNamed(request.backends, "--backends"));
  request.reference = suiteReferenceSettings();
  request.out = r.out;
  request.resume = r.resume;
  const StopOnSignals stop;
  const SuiteOutcome outcome =
      runSuite(suite, request, [&](std::size_t k, std::size_t count, const std::string& name) {
        const int filled = static_cast<int>(30 * k / count);
        std::cerr << "\r[" << std::string(filled, '#') << std::string(30 - filled, '.') << "] "
                  << k + 1 << "/" << count << " " << name << std::string(20, ' ') << std::flush;
      });
  const std::size_t total = suite.cases.size();
  if (outcome.interrupted) {
    std::cerr << "\ninterrupted: " << outcome.written << " of " << total << " cases written in "
              << r.out << " (bench --resume continues)\n";
    stop.endAsSignalled();
  }
  std::cerr << "\r[" << std::string(30, '#') << "] " << total << "/" << total << " done"
            << std::string(40, ' ') << "\n";
  std::cout << "wrote " << outcome.resultsFile
            << ", results.csv, report.md, profile.svg, gaps.svg in " << r.out << "\n";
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

int runBackends(bool namesOnly) {
  for (const Solver* b : allSolvers()) {
    if (namesOnly) {
      if (b->available()) std::cout << b->name() << "\n";
      continue;
    }
    const Capabilities& c = b->capabilities();
    std::string traits = c.certified ? "certified" : c.global ? "global" : "local";
    traits += c.derivatives ? ", derivatives" : ", derivative-free";
    if (c.poseOnly) traits += ", pose errors only";
    std::printf("%-13s %s [%s]%s\n", b->name().c_str(), b->description().c_str(), traits.c_str(),
                b->available() ? "" : " (not in this build)");
  }
  return 0;
}

}  // namespace cdpr
