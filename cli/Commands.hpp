// The sub-commands of cdprbound. Each returns the exit status (0 success, 1 a backend failed).
// Bad input is thrown as InputError (status 2); a computation that cannot be completed, as
// ModelError, which main reports with reportFailure (status 1).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "io/CommandLine.hpp"

namespace cdpr {

int runInverseKinematics(const std::string& caseFile, bool json);
int runDirectKinematics(const std::string& caseFile, const std::vector<std::string>& at, bool json);
int runExtrema(const std::string& caseFile, const std::string& backend, std::optional<double> alpha,
               const RunOptions& run, bool json);
int runCompare(const std::string& caseFile, const std::string& backends,
               const std::string& quantities, const RunOptions& run, bool json);
struct CertifyRequest {
  std::string caseFile;
  std::optional<double> alpha, tensionAlpha;
  std::string quantities = "pose";  // comma-separated: pose, tensions
  long maxBoxes = 20000;            // per extremum
  long coverBoxes = 4096;           // tubes the cover may try
  double coverSeconds = 60;         // the cover's time
  double seconds = 120;             // per extremum
  bool json = false;
};
int runCertify(const CertifyRequest& request);
struct BenchRequest {
  std::string suiteFile;
  std::string backends;  // comma-separated; default: the suite's, else every one
  std::string out = "bench-out";
  bool resume = false;
  RunOptions run;
};
int runBench(const BenchRequest& request);
int runCable(double x, double z, double L0, double EA, double w, bool json);
int runBackends(bool namesOnly);

// Says that a computation failed, on stdout, as JSON if asked; returns the exit status 1.
int reportFailure(bool json, const std::string& command, const std::string& message);

}  // namespace cdpr
