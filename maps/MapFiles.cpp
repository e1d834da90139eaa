#include "maps/MapFiles.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "maps/MapSvg.hpp"
#include "problem/InputError.hpp"

namespace cdpr {

namespace {

using Json = nlohmann::ordered_json;

// A number as JSON writes it: the shortest text that reads back to the same double.
std::string exact(double x) { return Json(x).dump(); }

std::string quoted(const std::string& s) {
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

void writeWhole(const std::string& dir, const std::string& name, const std::string& text) {
  const std::filesystem::path target = std::filesystem::path(dir) / name;
  const std::filesystem::path temporary = std::filesystem::path(dir) / ("." + name + ".part");
  {
    std::ofstream out(temporary, std::ios::binary);
    out << text;
    if (!out) throw std::runtime_error("cannot write " + temporary.string());
  }
  std::filesystem::rename(temporary, target);
}

Json rowJson(const MapRow& row) {
  Json values = Json::array();
  for (const MapValue& v : row.values) {
    if (!v.hasValue) {
      values.push_back(nullptr);
      continue;
    }
    Json j = {{"value", v.value}};
    j["lower"] = v.certified ? Json(v.lower) : Json(nullptr);
    j["upper"] = v.certified ? Json(v.upper) : Json(nullptr);
    values.push_back(j);
  }
  return {{"index", row.index},
          {"pose", std::vector<double>(row.pose.data(), row.pose.data() + row.pose.size())},
          {"status", mapStatusName(row.status)},
          {"reason", row.reason},
          {"values", values},
          {"time_s", row.seconds}};
}

MapRow rowOf(const Json& j) {
  MapRow row;
  row.index = j.at("index").get<int>();
  const auto pose = j.at("pose").get<std::vector<double>>();
  row.pose = Eigen::Map<const Eigen::VectorXd>(pose.data(), static_cast<Eigen::Index>(pose.size()));
  const std::string status = j.at("status").get<std::string>();
  row.status = status == "certified"     ? MapStatus::Certified
               : status == "uncertified" ? MapStatus::Uncertified
                                         : MapStatus::Failed;
  row.reason = j.at("reason").get<std::string>();
  for (const Json& v : j.at("values")) {
    MapValue m;
    if (!v.is_null()) {
      m.hasValue = true;
      m.value = v.at("value").get<double>();
      m.certified = !v.at("lower").is_null();
      if (m.certified) {
        m.lower = v.at("lower").get<double>();
        m.upper = v.at("upper").get<double>();
      }
    }
    row.values.push_back(m);
  }
  row.seconds = j.at("time_s").get<double>();
  return row;
}

Json limitsJson(const std::vector<double>& limits) {
  Json j = Json::array();
  for (double x : limits) j.push_back(std::isnan(x) ? Json(nullptr) : Json(x));
  return j;
}

Json descriptionJson(const MapDescription& d) {
  Json axes = Json::array();
  for (const GridAxis& a : d.axes)
    axes.push_back({{"name", a.name},
                    {"coordinate", a.coordinate},
                    {"lower", a.lower},
                    {"upper", a.upper},
                    {"count", a.count}});
  return {{"case", d.caseName},
          {"grid", d.grid},
          {"quantities", d.quantities},
          {"backend", d.backend},
          {"robot_kind", d.robotKind},
          {"pose_names", d.poseNames},
          {"axes", axes},
          {"targets", d.targets},
          {"units", d.units},
          {"limits", limitsJson(d.limits)},
          {"poses", d.poses}};
}

MapDescription descriptionOf(const Json& j) {
  MapDescription d;
  d.caseName = j.at("case").get<std::string>();
  d.grid = j.at("grid").get<std::string>();
  d.quantities = j.at("quantities").get<std::string>();
  d.backend = j.at("backend").get<std::string>();
  d.robotKind = j.at("robot_kind").get<std::string>();
  d.poseNames = j.at("pose_names").get<std::vector<std::string>>();
  for (const Json& a : j.at("axes"))
    d.axes.push_back({a.at("name").get<std::string>(), a.at("coordinate").get<int>(),
                      a.at("lower").get<double>(), a.at("upper").get<double>(),
                      a.at("count").get<int>()});
  d.targets = j.at("targets").get<std::vector<std::string>>();
  d.units = j.at("units").get<std::vector<std::string>>();
  // Maps written before tension limits were read have none.
  d.limits.assign(d.targets.size(), std::numeric_limits<double>::quiet_NaN());
  if (j.contains("limits"))
    for (std::size_t t = 0; t < d.targets.size(); ++t)
      if (!j.at("limits").at(t).is_null()) d.limits[t] = j.at("limits").at(t).get<double>();
  d.poses = j.at("poses").get<int>();
  return d;
}

std::string csvOf(const MapDescription& d, const std::vector<MapRow>& rows) {
  std::ostringstream out;
  for (const std::string& n : d.poseNames) out << n << ",";
  out << "status,reason";
  for (const std::string& t : d.targets) out << "," << t << "," << t << "_lower," << t << "_upper";
  out << ",time_s" << (d.hasLimits() ? ",tension_limits,tension_limit_margin" : "") << "\n";
  for (const MapRow& r : rows) {
    for (int k = 0; k < r.pose.size(); ++k) out << exact(r.pose[k]) << ",";
    out << mapStatusName(r.status) << "," << quoted(r.reason);
    for (const MapValue& v : r.values) {
      out << "," << (v.hasValue ? exact(v.value) : "");
      out << "," << (v.certified ? exact(v.lower) : "") << ","
          << (v.certified ? exact(v.upper) : "");
    }
    out << "," << exact(r.seconds);
    if (d.hasLimits()) {
      const RowLimits limits = rowLimits(d, r);
      out << "," << limitVerdictName(limits.verdict) << ","
          << (limits.certified ? exact(limits.margin) : "");
    }
    out << "\n";
  }
  return out.str();
}

std::string jsonOf(const MapDescription& d, const std::vector<MapRow>& rows) {
  Json all = Json::array();
  for (const MapRow& r : rows) {
    Json j = Json::object();
    for (std::size_t k = 0; k < d.poseNames.size(); ++k) j[d.poseNames[k]] = r.pose[k];
    j["status"] = mapStatusName(r.status);
    j["reason"] = r.reason;
    for (std::size_t t = 0; t < d.targets.size(); ++t) {
      const MapValue& v = r.values[t];
      j[d.targets[t]] = v.hasValue ? Json(v.value) : Json(nullptr);
      j[d.targets[t] + "_lower"] = v.certified ? Json(v.lower) : Json(nullptr);
      j[d.targets[t] + "_upper"] = v.certified ? Json(v.upper) : Json(nullptr);
    }
    j["time_s"] = r.seconds;
    if (d.hasLimits()) {
      const RowLimits limits = rowLimits(d, r);
      j["tension_limits"] = limitVerdictName(limits.verdict);
      j["tension_limit_margin"] = limits.certified ? Json(limits.margin) : Json(nullptr);
    }
    all.push_back(j);
  }
  return Json{{"map", descriptionJson(d)}, {"rows", all}}.dump(1) + "\n";
}

// The certified worst |value| of a quantity at a row: the larger magnitude of its min's lower
// bound and its max's upper bound; negative when either is not certified.
double certifiedWorst(const MapRow& r, std::size_t min) {
  const MapValue &lo = r.values[min], &hi = r.values[min + 1];
  if (!lo.certified || !hi.certified) return -1;
  return std::max(std::abs(lo.lower), std::abs(hi.upper));
}

std::string poseText(const MapDescription& d, const MapRow& r) {
  std::string s;
  for (const GridAxis& a : d.axes)
    s += (s.empty() ? "" : ", ") + a.name + " = " + exact(r.pose[a.coordinate]);
  return s;
}

std::string reportOf(const MapDescription& d, const std::vector<MapRow>& rows) {
  std::ostringstream out;
  std::map<std::string, int> counts;
  double compute = 0;
  for (const MapRow& r : rows) {
    ++counts[mapStatusName(r.status)];
    compute += r.seconds;
  }
  const int n = static_cast<int>(rows.size());
  auto share = [&](int k) {
    std::ostringstream s;
    s.precision(3);
    s << (n ? 100.0 * k / n : 0.0);
    return s.str();
  };
  out << "# Map of " << d.caseName << "\n\n";
  out << "Grid `" << d.grid << "` (" << d.poses << " poses), quantities " << d.quantities
      << ", backend " << d.backend << ".\n\n";
  out << "Poses: " << n << " of " << d.poses << " done; certified " << counts["certified"] << " ("
      << share(counts["certified"]) << " %), uncertified " << counts["uncertified"] << ", failed "
      << counts["failed"] << ". Compute time " << exact(std::round(compute * 10) / 10)
      << " s (the poses' own times summed).\n\n";
  out << "## Worst certified poses\n\n| quantity | worst certified \\|value\\| | at "
         "|\n|---|---|---|\n";
  for (std::size_t t = 0; t + 1 < d.targets.size(); t += 2) {
    const MapRow* worst = nullptr;
    for (const MapRow& r : rows)
      if (certifiedWorst(r, t) >= 0 && (!worst || certifiedWorst(r, t) > certifiedWorst(*worst, t)))
        worst = &r;
    const std::string q = d.targets[t].substr(0, d.targets[t].size() - 4);
    if (worst)
      out << "| " << q << " | " << exact(certifiedWorst(*worst, t)) << " " << d.units[t] << " | "
          << poseText(d, *worst) << " |\n";
    else
      out << "| " << q << " | none certified | |\n";
  }
  if (d.hasLimits()) {
    std::map<LimitVerdict, int> verdicts;
    const MapRow* tightest = nullptr;
    double smallest = std::numeric_limits<double>::infinity();
    for (const MapRow& r : rows) {
      const RowLimits limits = rowLimits(d, r);
      ++verdicts[limits.verdict];
      if (limits.certified && (!tightest || limits.margin < smallest)) {
        tightest = &r;
        smallest = limits.margin;
      }
    }
    out << "\n## Tension limits\n\nPoses where a cable's tension certainly leaves its limits "
           "somewhere in the box: "
        << verdicts[LimitVerdict::Broken]
        << "; that may (the enclosure straddles a limit): " << verdicts[LimitVerdict::Maybe]
        << "; not certified: " << verdicts[LimitVerdict::Unknown]
        << "; kept within the limits: " << verdicts[LimitVerdict::Kept] << ".\n";
    if (tightest)
      out << "Smallest certified margin: " << exact(smallest) << " N at " << poseText(d, *tightest)
          << ".\n";
  }
  std::map<std::string, int> reasons;
  for (const MapRow& r : rows)
    if (r.status != MapStatus::Certified && !r.reason.empty()) ++reasons[r.reason.substr(0, 120)];
  if (!reasons.empty()) {
    out << "\n## Not certified, and why\n\n";
    for (const auto& [why, count] : reasons) out << "- " << count << " poses: " << why << "\n";
  }
  return out.str();
}

}  // namespace

bool MapDescription::hasLimits() const {
  return std::any_of(limits.begin(), limits.end(), [](double x) { return !std::isnan(x); });
}

RowLimits rowLimits(const MapDescription& d, const MapRow& r) {
  RowLimits limits;
  limits.margin = std::numeric_limits<double>::infinity();
  if (r.status == MapStatus::Failed) {
    limits.verdict = LimitVerdict::Unknown;
    limits.certified = false;
    return limits;
  }
  for (std::size_t t = 0; t < d.targets.size(); ++t) {
    if (std::isnan(d.limits[t])) continue;
    const bool maximize = t % 2 == 1;  // every quantity's min, then its max
    const MapValue& v = r.values[t];
    limits.verdict = std::max(limits.verdict,
                              limitVerdict(d.limits[t], maximize, v.certified, v.lower, v.upper));
    if (v.certified)
      limits.margin = std::min(limits.margin, limitMargin(d.limits[t], maximize, v.lower, v.upper));
    limits.certified = limits.certified && v.certified;
  }
  return limits;
}

bool MapDescription::operator==(const MapDescription& o) const {
  return descriptionJson(*this) == descriptionJson(o);
}

MapDescription describeMap(const MapRequest& request, const std::string& caseName,
                           const std::string& gridText, const std::string& quantities) {
  MapDescription d;
  d.caseName = caseName;
  d.grid = gridText;
  d.quantities = quantities;
  d.backend = request.backend->name();
  d.robotKind = request.base.robot.kind == RobotKind::Planar ? "planar" : "spatial";
  d.poseNames = poseCoordinateNames(request.base.robot.kind);
  d.axes = request.grid.axes();
  const int positions = request.base.robot.positionCount();
  for (const Target& t : request.targets) {
    d.targets.push_back(t.quantity.name + (t.maximize ? "_max" : "_min"));
    d.units.push_back(t.quantity.kind != QuantityKind::PoseError ? "N"
                      : t.quantity.index < positions             ? "m"
                                                                 : "rad");
    d.limits.push_back(
        tensionLimitOf(request.base.robot, t).value_or(std::numeric_limits<double>::quiet_NaN()));
  }
  d.poses = request.grid.size();
  return d;
}

std::string descriptionLine(const MapDescription& d) {
  return Json{{"map", descriptionJson(d)}}.dump() + "\n";
}

std::string rowLine(const MapRow& row) { return rowJson(row).dump() + "\n"; }

MapRow rowFromLine(const std::string& line) {
  try {
    return rowOf(Json::parse(line));
  } catch (const Json::exception& e) {
    throw std::runtime_error(std::string("not a map row: ") + e.what());
  }
}

MapRows readRows(const std::string& dir) {
  const std::string file = (std::filesystem::path(dir) / "rows.jsonl").string();
  std::ifstream in(file);
  if (!in) throw InputError(file, "", "no map rows here (a map's --out holds rows.jsonl)");
  MapRows r;
  std::string line;
  bool described = false;
  std::map<int, MapRow> byIndex;
  while (std::getline(in, line)) {
    const Json j = Json::parse(line, nullptr, false);
    if (j.is_discarded()) continue;  // the line a killed run was writing
    try {
      if (!described) {
        r.description = descriptionOf(j.at("map"));
        described = true;
      } else {
        MapRow row = rowOf(j);
        byIndex[row.index] = std::move(row);
      }
    } catch (const Json::exception& e) {
      throw InputError(file, "", std::string("not a map's rows: ") + e.what());
    }
  }
  if (!described) throw InputError(file, "", "holds no map description");
  for (auto& [k, row] : byIndex) r.rows.push_back(std::move(row));
  return r;
}

void writeMapFiles(const std::string& dir, const MapDescription& d, std::vector<MapRow> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const MapRow& a, const MapRow& b) { return a.index < b.index; });
  writeWhole(dir, "map.csv", csvOf(d, rows));
  writeWhole(dir, "map.json", jsonOf(d, rows));
  writeWhole(dir, "map.svg", mapSvg(d, rows));
  writeWhole(dir, "report.md", reportOf(d, rows));
}

}  // namespace cdpr
