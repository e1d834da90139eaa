#include "arena/ComparisonJson.hpp"

#include "io/CertificationJson.hpp"
#include "io/ResultJson.hpp"

namespace cdpr {

nlohmann::ordered_json comparisonJson(const std::string& caseName, const ExtremaProblem& problem,
                                      const Comparison& c) {
  nlohmann::ordered_json results = nlohmann::ordered_json::array();
  for (const ComparisonRow& row : c.rows) {
    const ExtremumSolution& s = row.solution;
    nlohmann::ordered_json j{{"backend", row.backend},
                             {"coordinate", row.target.quantity.name},
                             {"sense", row.target.maximize ? "max" : "min"}};
    j["value"] = s.hasPoint ? nlohmann::ordered_json(s.feasible ? s.checkedValue : s.value)
                            : nlohmann::ordered_json(nullptr);
    putBoxPoint(j, problem, s.hasPoint ? &s.point : nullptr);
    const bool judged = row.verdict == Verdict::Global || row.verdict == Verdict::Local;
    j["status"] = verdictName(row.verdict);
    j["gap"] = judged ? nlohmann::ordered_json(row.gap) : nlohmann::ordered_json(nullptr);
    j["time_s"] = s.seconds;
    j["iterations"] = s.iterations;
    j["evaluations"] = {
        {"objective", s.evaluations.objective},     {"gradient", s.evaluations.gradient},
        {"constraints", s.evaluations.constraints}, {"jacobian", s.evaluations.jacobian},
        {"hessian", s.evaluations.hessian},         {"branch", s.evaluations.branch}};
    j["backend_status"] = statusName(s.status);
    j["backend_code"] = s.code;
    j["message"] = !s.message.empty() ? s.message : s.feasible ? "" : s.recheck;
    results.push_back(j);
  }
  const nlohmann::ordered_json certified = certificationJson(caseName, problem, c.certification());
  return {{"case", caseName}, {"certified", certified["extrema"]}, {"results", results}};
}

}  // namespace cdpr
