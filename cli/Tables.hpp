// Human-readable tables of the command line (what --json replaces).
#pragma once

#include <string>

#include "arena/Comparison.hpp"
#include "certify/Certifier.hpp"
#include "model/Robot.hpp"
#include "model/SquareSystem.hpp"
#include "problem/ExtremaProblem.hpp"
#include "problem/ExtremaResult.hpp"

namespace cdpr {

void printConfiguration(const std::string& title, const Robot& robot, const Configuration& c,
                        const CableParameters& p, double residual);
void printExtrema(const std::string& caseName, const ExtremaProblem& problem,
                  const ExtremaResult& result);

void printComparison(const std::string& caseName, const Comparison& result);
void printCertification(const std::string& caseName, const ExtremaProblem& problem,
                        const Certification& result);

}  // namespace cdpr
