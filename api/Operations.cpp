#include "api/Operations.hpp"

#include <algorithm>
#include <numeric>

#include "io/ResultJson.hpp"
#include "io/SuiteFile.hpp"
#include "kinematics/ClosureFamily.hpp"
#include "kinematics/Continuation.hpp"
#include "model/ModelError.hpp"
#include "problem/BuildProblem.hpp"
#include "problem/InputError.hpp"
#include "solvers/PoseExtrema.hpp"
#include "solvers/Recheck.hpp"
#include "solvers/registry/Registry.hpp"

namespace cdpr {

LoadedCase loadedCase(CaseDefinition definition) {
  ExtremaProblem problem = buildProblem(definition);
  return {std::move(definition), std::move(problem)};
}

nlohmann::ordered_json inverseKinematicsJson(const LoadedCase& c) {
  const NominalSolution& nominal = c.problem.nominal;
  auto doc = configurationJson(c.definition.robot, nominal.configuration, nominal.parameters,
                               nominal.report.residual);
  doc["case"] = c.definition.name;
  return doc;
}

DirectKinematics directKinematicsAt(const LoadedCase& c, const std::vector<std::string>& at) {
  const NominalSolution& nominal = c.problem.nominal;
  CableParameters target = nominal.parameters;
  std::vector<double> closure;
  applyAt(at, c.definition.robot, target, c.definition.L0 ? nullptr : &closure);
  if (!closure.empty()) {
    // Another member of the IK family at the pose, reached from the nominal one; lengths given
    // by --at L0 still win.
    std::vector<int> entries(closure.size());
    std::iota(entries.begin(), entries.end(), 0);
    const ClosureFamily family(c.definition.robot, nominal, c.definition.closure, entries);
    const NominalSolution member = family.at(closure);
    const bool lengthsGiven = std::any_of(
        at.begin(), at.end(), [](const std::string& spec) { return spec.rfind("L0=", 0) == 0; });
    if (!lengthsGiven) target.L0 = member.parameters.L0;
  }

  const SquareSystem system(c.problem.robot, nominal.scaling);
  const Eigen::VectorXd u =
      continueBranch(system, system.toScaled(nominal.configuration), nominal.parameters, target);
  Eigen::VectorXd H;
  system.residual(u, target, H);
  return {system.fromScaled(u), target, H.lpNorm<Eigen::Infinity>()};
}

nlohmann::ordered_json directKinematicsJson(const LoadedCase& c, const DirectKinematics& answer) {
  auto doc = configurationJson(c.definition.robot, answer.configuration, answer.parameters,
                               answer.residual);
  doc["case"] = c.definition.name;
  doc["pose_error"] = poseJson(c.definition.robot.kind,
                               answer.configuration.pose - c.problem.nominal.configuration.pose);
  return doc;
}

ExtremaProblem problemWithAlpha(const LoadedCase& c, std::optional<double> alpha,
                                const std::string& option) {
  ExtremaProblem problem = c.problem;
  if (alpha) problem.alpha = positiveOption(*alpha, option);
  return problem;
}

namespace {

RunSettings extremaSettings(const ExtremaRequest& request) {
  const Solver& backend = solverNamed(request.backend, "--backend");
  RunSettings run = runSettings(request.run, {&backend});
  if (run.start.kind != StartRule::Kind::Nominal && !backend.capabilities().usesStarts)
    throw InputError("--start", "",
                     "backend " + request.backend +
                         " does not start from a point (it answers every "
                         "extremum at once)");
  return run;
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

void checkExtremaRequest(const ExtremaRequest& request) {
  extremaSettings(request);
  if (request.alpha) positiveOption(*request.alpha, "--alpha");
}

ExtremaResult extremaOf(const ExtremaProblem& problem, const ExtremaRequest& request) {
  const Solver& backend = solverNamed(request.backend, "--backend");
  ExtremaQuery query;
  query.run = extremaSettings(request);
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
  return poseExtremaOf(backend, problem, query, answer);
}

void checkCertifyRequest(const CertifyRequest& r) {
  parseQuantities(r.quantities);
  if (r.alpha) positiveOption(*r.alpha, "--alpha");
  if (r.tensionAlpha) positiveOption(*r.tensionAlpha, "--tension-alpha");
  // Budgets beyond 1e12 boxes are no budget at all (and would not survive the options' doubles).
  constexpr long kLargestBudget = 1000000000000;
  if (!(r.maxBoxes > 0 && r.maxBoxes <= kLargestBudget))
    throw InputError("--max-boxes", "", "must be a whole number from 1 to 1e12");
  positiveOption(r.seconds, "--time-limit");
  if (r.coverBoxes && !(*r.coverBoxes > 0 && *r.coverBoxes <= kLargestBudget))
    throw InputError("--cover-boxes", "", "must be a whole number from 1 to 1e12");
  positiveOption(r.coverSeconds, "--cover-time-limit");
}

ExtremaAnswer certificationOf(const ExtremaProblem& problem, const CertifyRequest& r) {
  const QuantityChoice chosen = parseQuantities(r.quantities);
  ExtremaQuery query;
  query.run.limits.seconds = r.seconds;
  query.run.options.setNumber("max_boxes", static_cast<double>(r.maxBoxes));
  if (r.coverBoxes) query.run.options.setNumber("cover_boxes", static_cast<double>(*r.coverBoxes));
  query.run.options.setNumber("cover_seconds", r.coverSeconds);
  if (r.tensionAlpha) query.run.options.setNumber("tension_alpha", *r.tensionAlpha);
  query.problem = &problem;
  query.targets = extremaTargets(problem.robot, chosen.pose, chosen.tensions);
  return solveExtrema(referenceSolver(), query);
}

bool everyExtremumCertified(const Certification& certification) {
  return std::all_of(certification.extrema.begin(), certification.extrema.end(),
                     [](const CertifiedExtremum& e) { return e.certified; });
}

std::vector<std::string> comparedByDefault() {
  std::vector<std::string> names;
  for (const Solver* b : allSolvers())
    if (b->available() && !b->capabilities().certified) names.push_back(b->name());
  return names;
}

ComparisonRequest comparisonRequest(const CompareRequest& r) {
  ComparisonRequest request;
  const QuantityChoice chosen = parseQuantities(r.quantities);
  request.pose = chosen.pose;
  request.tensions = chosen.tensions;
  request.backends = r.backends.empty() ? comparedByDefault() : commaList(r.backends, "--backends");
  request.run = runSettings(r.run, solversNamed(request.backends, "--backends"));
  return request;
}

SuiteOutcome benchOf(const BenchRequest& r, const SuiteProgress& progress) {
  const Suite suite = loadSuite(r.suiteFile);
  SuiteRunRequest request;
  request.backends = !r.backends.empty()       ? commaList(r.backends, "--backends")
                     : !suite.backends.empty() ? suite.backends
                                               : comparedByDefault();
  request.run = runSettings(r.run, solversNamed(request.backends, "--backends"));
  request.reference = suiteReferenceSettings();
  request.out = r.out;
  request.resume = r.resume;
  return runSuite(suite, request, progress);
}

}  // namespace cdpr
