#include "cli/Commands.hpp"

#include <cmath>
#include <cstdio>
#include <iostream>

#include "arena/ComparisonJson.hpp"
#include "cli/StopOnSignals.hpp"
#include "cli/Tables.hpp"
#include "io/BenchReport.hpp"
#include "io/CaseFile.hpp"
#include "io/CertificationJson.hpp"
#include "io/ResultJson.hpp"
#include "model/IrvineCable.hpp"
#include "model/IrvineCableInverse.hpp"
#include "problem/InputError.hpp"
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
  const LoadedCase c = loadedCase(loadCase(caseFile));
  const auto& nominal = c.problem.nominal;
  if (json)
    std::cout << inverseKinematicsJson(c).dump(2) << "\n";
  else
    printConfiguration("case " + c.definition.name + ": inverse kinematics", c.definition.robot,
                       nominal.configuration, nominal.parameters, nominal.report.residual);
  return 0;
}

int runDirectKinematics(const std::string& caseFile, const std::vector<std::string>& at,
                        bool json) {
  const LoadedCase c = loadedCase(loadCase(caseFile));
  const DirectKinematics answer = directKinematicsAt(c, at);
  if (json)
    std::cout << directKinematicsJson(c, answer).dump(2) << "\n";
  else
    printConfiguration("case " + c.definition.name + ": direct kinematics on the robot's branch",
                       c.definition.robot, answer.configuration, answer.parameters,
                       answer.residual);
  return 0;
}

int runExtrema(const std::string& caseFile, const ExtremaRequest& request, bool json) {
  checkExtremaRequest(request);
  const LoadedCase c = loadedCase(loadCase(caseFile));
  const ExtremaProblem problem = problemWithAlpha(c, request.alpha, "--alpha");
  const ExtremaResult result = extremaOf(problem, request);
  if (json)
    std::cout << extremaJson(c.definition.name, problem, result).dump(2) << "\n";
  else
    printExtrema(c.definition.name, problem, result);
  return result.ok ? 0 : 1;
}

int runCompare(const std::string& caseFile, const CompareRequest& compare, bool json) {
  const ComparisonRequest request = comparisonRequest(compare);
  const LoadedCase c = loadedCase(loadCase(caseFile));
  const Comparison result = compareBackends(c.problem, request);
  if (json)
    std::cout << comparisonJson(c.definition.name, c.problem, result).dump(2) << "\n";
  else
    printComparison(c.definition.name, result);
  return 0;
}

int runCertify(const std::string& caseFile, const CertifyRequest& request, bool json) {
  checkCertifyRequest(request);
  const LoadedCase c = loadedCase(loadCase(caseFile));
  const ExtremaProblem problem = problemWithAlpha(c, request.alpha, "--alpha");
  const ExtremaAnswer answer = certificationOf(problem, request);
  const Certification& result = *answer.certification;
  if (json)
    std::cout << certificationJson(c.definition.name, problem, result).dump(2) << "\n";
  else
    printCertification(c.definition.name, problem, result);
  return everyExtremumCertified(result) ? 0 : 1;
}

int runBench(const BenchRequest& r) {
  const StopOnSignals stop;
  const SuiteOutcome outcome =
      benchOf(r, [](std::size_t k, std::size_t count, const std::string& name) {
        const int filled = static_cast<int>(30 * k / count);
        std::cerr << "\r[" << std::string(filled, '#') << std::string(30 - filled, '.') << "] "
                  << k + 1 << "/" << count << " " << name << std::string(20, ' ') << std::flush;
      });
  const std::size_t total = outcome.cases;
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

int runImportCaspr(const CasprImportRequest& request, const std::string& out) {
  const std::string robot = importCaspr(request).dump(2) + "\n";
  if (out.empty()) {
    std::cout << robot;
    return 0;
  }
  writeFileAtomically(out, robot);
  std::cout << "wrote " << out << "\n";
  return 0;
}

}  // namespace cdpr
