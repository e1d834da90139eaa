// The operations of cdprbound on a case, computed and not printed: what the command line prints as
// tables or JSON, and what the library's Case (api/Case.hpp) returns as JSON. Bad input throws
// InputError naming the option or the file; a computation that cannot be completed, ModelError.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "arena/Comparison.hpp"
#include "arena/SuiteRun.hpp"
#include "certify/Certifier.hpp"
#include "io/CommandLine.hpp"
#include "problem/CaseDefinition.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/ExtremaResult.hpp"

namespace cdpr {

// A case and its question, the nominal solution found once (inverse kinematics, or the lengths).
struct LoadedCase {
  CaseDefinition definition;
  ExtremaProblem problem;
};
LoadedCase loadedCase(CaseDefinition definition);

// The ik document (configurationJson) with the case's name.
nlohmann::ordered_json inverseKinematicsJson(const LoadedCase& c);

// The robot's branch at the parameters of `dk --at` (applyAt), continued from the nominal.
struct DirectKinematics {
  Configuration configuration;
  CableParameters parameters;
  double residual = 0;  // largest |H| of the equations at the answer
};
DirectKinematics directKinematicsAt(const LoadedCase& c, const std::vector<std::string>& at);
// The dk document: configurationJson, the case's name and "pose_error".
nlohmann::ordered_json directKinematicsJson(const LoadedCase& c, const DirectKinematics& answer);

// The case's problem with the accuracy asked, checked as the option `option`.
ExtremaProblem problemWithAlpha(const LoadedCase& c, std::optional<double> alpha,
                                const std::string& option);

// `extrema`: one backend, every pose coordinate's min and max, re-checked.
struct ExtremaRequest {
  std::string backend = "vertex";
  std::optional<double> alpha;
  RunOptions run;
};
// The request's options are checked before anything runs.
void checkExtremaRequest(const ExtremaRequest& request);
ExtremaResult extremaOf(const ExtremaProblem& problem, const ExtremaRequest& request);

// `certify`: the certified extrema of the quantities asked, within the budgets.
struct CertifyRequest {
  std::optional<double> alpha, tensionAlpha;
  std::string quantities = "pose";  // comma-separated: pose, tensions
  long maxBoxes = 20000;            // per extremum
  std::optional<long> coverBoxes;   // tubes the cover may try; without, a budget that grows
  double coverSeconds = 60;         // the cover's time
  double seconds = 120;             // per extremum
};
void checkCertifyRequest(const CertifyRequest& request);
// The certification itself (ExtremaAnswer::certification holds it), of a request that
// checkCertifyRequest has passed.
ExtremaAnswer certificationOf(const ExtremaProblem& problem, const CertifyRequest& request);
bool everyExtremumCertified(const Certification& certification);

// `compare`: the backends named (default: every one this build has but the reference) against the
// certified answer.
struct CompareRequest {
  std::string backends;  // comma-separated; empty: the default
  std::string quantities = "pose";
  RunOptions run;
};
// The request as the arena takes it (compareBackends), its options checked.
ComparisonRequest comparisonRequest(const CompareRequest& request);

// `bench`: a whole suite, its files written in `out`.
struct BenchRequest {
  std::string suiteFile;
  std::string backends;  // comma-separated; default: the suite's, else every one
  std::string out = "bench-out";
  bool resume = false;
  RunOptions run;
};
SuiteOutcome benchOf(const BenchRequest& request, const SuiteProgress& progress = {});

// The backends `compare` and `bench` run when none are named.
std::vector<std::string> comparedByDefault();

}  // namespace cdpr
