// The sub-commands of cdprbound. Each returns the exit status (0 success, 1 a backend failed).
// Bad input is thrown as InputError (status 2); a computation that cannot be completed, as
// ModelError, which main reports with reportFailure (status 1).
#pragma once

#include <string>
#include <vector>

#include "api/Operations.hpp"
#include "caspr/CasprImport.hpp"

namespace cdpr {

int runInverseKinematics(const std::string& caseFile, bool json);
int runDirectKinematics(const std::string& caseFile, const std::vector<std::string>& at, bool json);
int runExtrema(const std::string& caseFile, const ExtremaRequest& request, bool json);
int runCompare(const std::string& caseFile, const CompareRequest& request, bool json);
int runCertify(const std::string& caseFile, const CertifyRequest& request, bool json);
int runBench(const BenchRequest& request);
int runCable(double x, double z, double L0, double EA, double w, bool json);
int runBackends(bool namesOnly);
// The robot file of a CASPR model, into `out` (written whole) or on stdout when out is empty.
int runImportCaspr(const CasprImportRequest& request, const std::string& out);

// Says that a computation failed, on stdout, as JSON if asked; returns the exit status 1.
int reportFailure(bool json, const std::string& command, const std::string& message);

}  // namespace cdpr
