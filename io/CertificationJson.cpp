#include "io/CertificationJson.hpp"

#include <cmath>

#include "io/ResultJson.hpp"
#include "problem/TensionLimits.hpp"

namespace cdpr {

namespace {

// JSON has no infinity: an unbounded side is null.
nlohmann::ordered_json number(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json extremumJson(const ExtremaProblem& problem, const CertifiedExtremum& e) {
  const SearchResult& s = e.search;
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  if (s.found) {
    const Eigen::VectorXd p = Eigen::Map<const Eigen::VectorXd>(s.best.data(), s.best.size());
    j["value"] = e.value;
    putBoxPoint(j, problem, &p);
    const std::vector<int> v = problem.box.signsAt(p);
    if (!v.empty()) j["vertex"] = v;
  } else {
    j["value"] = nullptr;
  }
  j["lower"] = number(s.lower);
  j["upper"] = number(s.upper);
  j["certified"] = e.certified;
  if (const auto limit = tensionLimitOf(problem.robot, {e.quantity, e.maximize})) {
    j["limit"] = *limit;
    j["limit_broken"] =
        limitVerdictName(limitVerdict(*limit, e.maximize, e.certified, s.lower, s.upper));
  }
  if (!e.certified) {
    j["reason"] = e.reason;
    if (s.unresolved > 0) j["unresolved_boxes"] = s.unresolved;
  }
  j["stats"] = {{"boxes", s.stats.boxes},   {"monotone_fixes", s.stats.monotoneFixes},
                {"pruned", s.stats.pruned}, {"bisections", s.stats.bisections},
                {"points", s.stats.points}, {"depth", s.stats.maxDepth},
                {"time_s", s.stats.seconds}};
  return j;
}

}  // namespace

nlohmann::ordered_json certificationJson(const std::string& caseName, const ExtremaProblem& problem,
                                         const Certification& result) {
  nlohmann::ordered_json extrema = nlohmann::ordered_json::object();
  bool all = true;
  for (const CertifiedExtremum& e : result.extrema) {
    extrema[e.quantity.name][e.maximize ? "max" : "min"] = extremumJson(problem, e);
    all = all && e.certified;
  }
  nlohmann::ordered_json unresolved = nlohmann::ordered_json::array();
  for (const auto& box : result.cover.unresolved) {
    nlohmann::ordered_json b = nlohmann::ordered_json::array();
    for (const Interval& x : box) b.push_back({x.lo, x.hi});
    unresolved.push_back(b);
  }
  return {{"case", caseName},
          {"backend", "certified"},
          {"nominal", nominalJson(problem)},
          {"extrema", extrema},
          {"status", all ? "ok" : "not_certified"},
          {"time_s", result.seconds},
          {"alpha", result.alpha},
          {"tension_alpha", result.tensionAlpha},
          {"parameters", problem.box.size()},
          {"cover",
           {{"cells", result.cover.cells.size()},
            {"tubes_tried", result.cover.tubesTried},
            {"pose_cells", result.cover.poseCells},
            {"depth", result.cover.depth},
            {"time_s", result.cover.seconds},
            {"unresolved", unresolved},
            {"reason", result.cover.reason}}}};
}

}  // namespace cdpr
