#include "cli/Tables.hpp"

#include <cstdio>

#include "io/CertificationJson.hpp"
#include "model/CableTerms.hpp"
#include "model/IrvineCable.hpp"
#include "model/ModelError.hpp"
#include "problem/TensionLimits.hpp"

namespace cdpr {

namespace {

std::string describePose(RobotKind kind, const Eigen::VectorXd& pose) {
  std::string s;
  const auto& names = poseCoordinateNames(kind);
  char buf[64];
  for (std::size_t k = 0; k < names.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%s%s = %.9g", k ? ", " : "", names[k].c_str(),
                  pose[static_cast<int>(k)]);
    s += buf;
  }
  return s;
}

std::string signs(const std::vector<int>& v) {
  if (v.empty()) return "(interior)";
  std::string s = "(";
  for (std::size_t j = 0; j < v.size(); ++j)
    s += (j ? "," : "") + std::string(v[j] > 0 ? "+1" : "-1");
  return s + ")";
}

Eigen::VectorXd pointOf(const std::vector<double>& p) {
  return Eigen::Map<const Eigen::VectorXd>(p.data(), static_cast<int>(p.size()));
}

}  // namespace

void printConfiguration(const std::string& title, const Robot& robot, const Configuration& c,
                        const CableParameters& p, double residual) {
  std::printf("%s\npose: %s\n", title.c_str(), describePose(robot.kind, c.pose).c_str());
  std::printf("%-6s %14s %12s %14s %14s %14s %14s\n", "cable", "L0 [m]", "E [Pa]", "Fx [N]",
              "Fz [N]", "T_A [N]", "T_B [N]");
  for (int i = 0; i < robot.cableCount(); ++i) {
    const double Fx = c.forces(i, 0), Fz = c.forces(i, 1);
    std::printf("%-6d %14.9f %12.4g %14.8f %14.8f %14.8f %14.8f\n", i + 1, p.L0[i], p.E[i], Fx, Fz,
                tensionAtWinch(Fx, Fz, p.L0[i], weightPerLength(robot, i, p)),
                tensionAtPlatform(Fx, Fz));
  }
  std::printf("largest scaled residual: %.3g\n", residual);
}

void printExtrema(const std::string& caseName, const ExtremaProblem& problem,
                  const ExtremaResult& result) {
  std::printf("case %s, backend %s: %d uncertain parameters, %ld evaluations, %.3f ms\n",
              caseName.c_str(), result.backend.c_str(), problem.box.size(), result.evaluations,
              result.seconds * 1e3);
  if (!result.ok) {
    std::printf("FAILED: %s\n", result.message.c_str());
    return;
  }
  std::printf("%-8s %15s  %-22s %15s  %-22s\n", "error", "min", "reached at", "max", "reached at");
  const auto& names = poseCoordinateNames(problem.robot.kind);
  for (std::size_t k = 0; k < result.extrema.size(); ++k) {
    const auto& e = result.extrema[k];
    std::printf("d%-7s %+15.6e  %-22s %+15.6e  %-22s  [%s]\n", names[k].c_str(), e.min.value,
                signs(e.min.vertex).c_str(), e.max.value, signs(e.max.vertex).c_str(),
                static_cast<int>(k) < problem.robot.positionCount() ? "m" : "rad");
  }
  for (std::size_t k = 0; k < result.extrema.size(); ++k)
    for (const auto& [sense, e] :
         {std::pair{"min", &result.extrema[k].min}, {"max", &result.extrema[k].max}})
      if (!e->note.empty())
        std::printf("note: %s %s: %s\n", names[k].c_str(), sense, e->note.c_str());
}

void printCertification(const std::string& caseName, const ExtremaProblem& problem,
                        const Certification& result) {
  std::printf(
      "case %s, certified extrema: %d uncertain parameters; branch covered by %zu proven "
      "cells (%ld pose-only; %ld tried, depth %d) in %.3f s; total %.3f s\n",
      caseName.c_str(), problem.box.size(), result.cover.cells.size(), result.cover.poseCells,
      result.cover.tubesTried, result.cover.depth, result.cover.seconds, result.seconds);
  if (!result.cover.unresolved.empty())
    std::printf("UNRESOLVED: %zu boxes: %s\n", result.cover.unresolved.size(),
                result.cover.reason.c_str());
  std::printf("%-13s %-4s %16s %16s %10s  %-22s %s\n", "quantity", "", "lower", "upper", "width",
              "reached at", "");
  for (const CertifiedExtremum& e : result.extrema) {
    const SearchResult& s = e.search;
    const bool pose = e.quantity.kind == QuantityKind::PoseError;
    const std::string name = pose ? "d" + e.quantity.name : e.quantity.name;
    std::string limit;
    if (const auto l = tensionLimitOf(problem.robot, {e.quantity, e.maximize}))
      limit = std::string(", limit ") + messageNumber(*l) + " N " +
              limitVerdictName(limitVerdict(*l, e.maximize, e.certified, s.lower, s.upper));
    std::printf("%-13s %-4s %+16.9e %+16.9e %10.2e  %-22s %s%s\n", name.c_str(),
                e.maximize ? "max" : "min", s.lower, s.upper, s.upper - s.lower,
                s.best.empty() ? "-" : signs(problem.box.signsAt(pointOf(s.best))).c_str(),
                e.certified ? "certified" : ("NOT CERTIFIED: " + e.reason).c_str(), limit.c_str());
  }
}

void printComparison(const std::string& caseName, const Comparison& result) {
  std::printf("case %s: every backend against the certified extrema (%.3f s)\n", caseName.c_str(),
              result.certification().seconds);
  std::printf("%-14s %-12s %-4s %-11s %10s %10s %8s  %s\n", "backend", "quantity", "", "status",
              "gap", "time [ms]", "evals", "message");
  for (const ComparisonRow& row : result.rows) {
    const ExtremumSolution& s = row.solution;
    const bool judged = row.verdict == Verdict::Global || row.verdict == Verdict::Local;
    char gap[32] = "-";
    if (judged) std::snprintf(gap, sizeof gap, "%.3g", row.gap);
    std::printf("%-14s %-12s %-4s %-11s %10s %10.3f %8ld  %s\n", row.backend.c_str(),
                row.target.quantity.name.c_str(), row.target.maximize ? "max" : "min",
                verdictName(row.verdict), gap, 1e3 * s.seconds,
                s.evaluations.objective + s.evaluations.branch,
                (!s.message.empty() ? s.message
                 : s.feasible       ? ""
                                    : s.recheck)
                    .c_str());
  }
}

}  // namespace cdpr
