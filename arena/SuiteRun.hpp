// `bench`: every case of a suite through the chosen backends and the certified reference, the
// results written after each case (results.json, then the files derived from it: results.csv,
// report.md, profile.svg, gaps.svg), so that an interrupted run resumes where it stopped.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "arena/Comparison.hpp"
#include "io/SuiteFile.hpp"

namespace cdpr {

struct SuiteRunRequest {
  std::vector<std::string> backends;  // registry names
  RunSettings run;                    // of the compared backends
  RunSettings reference;              // of the certified one: per-run limits, so no case stalls
  std::string out = "bench-out";
  bool resume = false;  // keep the finished cases of out/results.json
};

// The reference's limits for a suite: a cover budget of 1024 boxes and 30 s, 10 s per search.
RunSettings suiteReferenceSettings();

// Called before each case: its index (0-based), the count, its name.
using SuiteProgress = std::function<void(std::size_t, std::size_t, const std::string&)>;

struct SuiteOutcome {
  std::string resultsFile;   // out/results.json
  std::size_t cases = 0;     // in the suite
  std::size_t written = 0;   // cases in it (resumed ones included)
  bool interrupted = false;  // a stop was asked (StopClock.hpp): the case it cut is not written
};

// Runs the suite. Throws InputError when the output directory cannot be made or the run to
// resume is not one of this suite with these backends.
SuiteOutcome runSuite(const Suite& suite, const SuiteRunRequest& request,
                      const SuiteProgress& progress = {});

}  // namespace cdpr
