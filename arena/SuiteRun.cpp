#include "arena/SuiteRun.hpp"

#include <filesystem>
#include <fstream>
#include <set>

#include "arena/ComparisonJson.hpp"
#include "io/BenchReport.hpp"
#include "io/CertificationJson.hpp"
#include "model/ModelError.hpp"
#include "problem/BuildProblem.hpp"
#include "problem/InputError.hpp"
#include "runtime/StopClock.hpp"

namespace cdpr {

RunSettings suiteReferenceSettings() {
  RunSettings r;
  r.limits.seconds = 10;
  r.options.setNumber("cover_boxes", 1024);
  r.options.setNumber("cover_seconds", 30);
  return r;
}

namespace {

// One case's document: the comparison, or the reason it could not be run.
nlohmann::ordered_json runCase(const CaseDefinition& c, const ComparisonRequest& request) {
  try {
    const ExtremaProblem problem = buildProblem(c);
    const Comparison comparison = compareBackends(problem, request);
    nlohmann::ordered_json doc = comparisonJson(c.name, problem, comparison);
    doc["alpha"] = problem.alpha;
    doc["cover"] = certificationJson(c.name, problem, comparison.certification())["cover"];
    return doc;
  } catch (const ModelError& e) {  // no nominal solution: the case is reported, not run
    return {{"case", c.name},
            {"certified", nlohmann::ordered_json::object()},
            {"results", nlohmann::ordered_json::array()},
            {"error", e.what()}};
  }
}

}  // namespace

SuiteOutcome runSuite(const Suite& suite, const SuiteRunRequest& r, const SuiteProgress& progress) {
  ComparisonRequest request;
  request.backends = r.backends;
  request.run = r.run;
  request.reference = r.reference;

  const std::filesystem::path out(r.out);
  std::error_code error;
  std::filesystem::create_directories(out, error);
  if (error)
    throw InputError("--out", "", "cannot create " + out.string() + ": " + error.message());
  const std::string resultsFile = (out / "results.json").string();
  nlohmann::ordered_json results{
      {"suite", suite.name}, {"backends", r.backends}, {"cases", nlohmann::ordered_json::array()}};
  std::set<std::string> done;
  if (r.resume && std::filesystem::exists(resultsFile)) {
    const nlohmann::ordered_json previous =
        nlohmann::ordered_json::parse(std::ifstream(resultsFile), nullptr, false);
    if (previous.is_discarded() || previous.value("suite", "") != suite.name ||
        previous.value("backends", nlohmann::ordered_json()) != results["backends"])
      throw InputError(resultsFile, "",
                       "is not a run of this suite with these backends: cannot resume");
    checkResultsDocument(previous, resultsFile);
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
  for (std::size_t k = 0; k < suite.cases.size(); ++k) {
    const CaseDefinition& c = suite.cases[k];
    if (progress) progress(k, suite.cases.size(), c.name);
    if (done.count(c.name)) continue;
    nlohmann::ordered_json doc = runCase(c, request);
    // A case cut by a stop holds the stop's failures, not its results: it is left to --resume.
    if (stopRequested()) break;
    results["cases"].push_back(std::move(doc));
    writeAll();
  }
  writeAll();
  return {resultsFile, suite.cases.size(), results["cases"].size(), stopRequested()};
}

}  // namespace cdpr
