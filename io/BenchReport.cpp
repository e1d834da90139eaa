#include "io/BenchReport.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "problem/InputError.hpp"

namespace cdpr {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp);
    out << text;
    if (!out) throw InputError("--out", "", "cannot write " + tmp);
  }
  std::filesystem::rename(tmp, path);
}

namespace {

std::string number(const nlohmann::ordered_json& x) {
  if (x.is_null()) return "";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", x.get<double>());
  return text;
}

// Every result with its case, in order.
struct Row {
  std::string caseName;
  const nlohmann::ordered_json* result;
};
std::vector<Row> rowsOf(const nlohmann::ordered_json& results) {
  std::vector<Row> rows;
  for (const auto& c : results["cases"])
    for (const auto& r : c["results"]) rows.push_back({c["case"].get<std::string>(), &r});
  return rows;
}

std::vector<std::string> backendsOf(const nlohmann::ordered_json& results) {
  return results["backends"].get<std::vector<std::string>>();
}

long evaluationsOf(const nlohmann::ordered_json& r) {
  long total = 0;
  for (const auto& [key, value] : r["evaluations"].items()) total += value.get<long>();
  return total;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

const char* kStatuses[] = {"global", "local", "infeasible", "failed", "unjudged"};
const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                          "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// A CSV field as RFC 4180 writes one: quoted, its quotes doubled, when it holds a comma, a quote
// or a line break (always, when asked).
std::string csvField(const std::string& text, bool quoted = false) {
  quoted = quoted || text.find_first_of(",\"\r\n") != std::string::npos;
  if (!quoted) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

}  // namespace

void checkResultsDocument(const nlohmann::ordered_json& results, const std::string& file) {
  using Json = nlohmann::ordered_json;
  auto need = [&](const Json& j, const char* key, const std::string& where, auto isType,
                  const char* type) -> const Json& {
    const std::string field = where.empty() ? key : where + "." + key;
    if (!j.is_object() || !j.contains(key))
      throw InputError(file, field, "missing: this is no complete run to resume");
    if (!isType(j.at(key))) throw InputError(file, field, std::string("expected ") + type);
    return j.at(key);
  };
  const auto isString = [](const Json& j) { return j.is_string(); };
  const auto isArray = [](const Json& j) { return j.is_array(); };
  const auto isObject = [](const Json& j) { return j.is_object(); };
  const auto isNumber = [](const Json& j) { return j.is_number(); };
  const auto isNumberOrNull = [](const Json& j) { return j.is_number() || j.is_null(); };
  const auto isInteger = [](const Json& j) { return j.is_number_integer(); };
  const auto isBool = [](const Json& j) { return j.is_boolean(); };
  need(results, "suite", "", isString, "a string");
  for (const Json& b : need(results, "backends", "", isArray, "a list"))
    if (!b.is_string()) throw InputError(file, "backends", "expected names");
  const Json& cases = need(results, "cases", "", isArray, "a list");
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const std::string where = "cases[" + std::to_string(k) + "]";
    const Json& c = cases[k];
    need(c, "case", where, isString, "a string");
    if (c.is_object() && c.contains("error")) need(c, "error", where, isString, "a string");
    const Json& certified = need(c, "certified", where, isObject, "an object");
    for (const auto& [name, senses] : certified.items())
      for (const char* sense : {"min", "max"}) {
        const std::string at = where + ".certified." + name;
        const Json& e = need(senses, sense, at, isObject, "an object");
        need(e, "certified", at + "." + sense, isBool, "true or false");
        need(e, "lower", at + "." + sense, isNumberOrNull, "a number or null");
        need(e, "upper", at + "." + sense, isNumberOrNull, "a number or null");
      }
    const Json& rows = need(c, "results", where, isArray, "a list");
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const std::string at = where + ".results[" + std::to_string(i) + "]";
      const Json& r = rows[i];
      for (const char* key : {"backend", "coordinate", "sense", "status", "message"})
        need(r, key, at, isString, "a string");
      need(r, "value", at, isNumberOrNull, "a number or null");
      need(r, "gap", at, isNumberOrNull, "a number or null");
      need(r, "time_s", at, isNumber, "a number");
      need(r, "iterations", at, isInteger, "a whole number");
      for (const auto& [key, value] : need(r, "evaluations", at, isObject, "an object").items())
        if (!value.is_number_integer())
          throw InputError(file, at + ".evaluations." + key, "expected a whole number");
      const std::string coordinate = r.at("coordinate").get<std::string>();
      const std::string sense = r.at("sense").get<std::string>();
      if (!certified.contains(coordinate) || !certified.at(coordinate).contains(sense))
        throw InputError(
            file, at,
            "its extremum " + coordinate + " " + sense + " is not in the case's certified extrema");
    }
  }
}

std::string resultsCsv(const nlohmann::ordered_json& results) {
  std::ostringstream out;
  out << "suite,case,backend,coordinate,sense,status,value,gap,time_s,iterations,evaluations,"
         "certified_lower,certified_upper,message\n";
  for (const auto& c : results["cases"]) {
    for (const auto& r : c["results"]) {
      const auto& ref =
          c["certified"][r["coordinate"].get<std::string>()][r["sense"].get<std::string>()];
      auto text = [](const nlohmann::ordered_json& j) { return csvField(j.get<std::string>()); };
      out << text(results["suite"]) << ',' << text(c["case"]) << ',' << text(r["backend"]) << ','
          << text(r["coordinate"]) << ',' << text(r["sense"]) << ',' << text(r["status"]) << ','
          << number(r["value"]) << ',' << number(r["gap"]) << ',' << number(r["time_s"]) << ','
          << r["iterations"].get<long>() << ',' << evaluationsOf(r) << ',' << number(ref["lower"])
          << ',' << number(ref["upper"]) << ',' << csvField(r["message"].get<std::string>(), true)
          << '\n';
    }
  }
  return out.str();
}

std::string reportMarkdown(const nlohmann::ordered_json& results) {
  const std::vector<Row> rows = rowsOf(results);
  std::ostringstream out;
  out << "# Benchmark suite " << results["suite"].get<std::string>() << "\n\n"
      << results["cases"].size() << " cases, " << rows.size() << " results. Each extremum of each "
      << "case is judged against the interval-certified answer: global (within alpha), local, "
      << "infeasible (the point fails the re-check), failed (no point: error or limit), "
      << "unjudged (the certificate itself was not completed).\n\n";
  long certified = 0, extrema = 0;
  for (const auto& c : results["cases"])
    for (const auto& [name, senses] : c["certified"].items())
      for (const auto& [sense, e] : senses.items()) {
        ++extrema;
        certified += e["certified"].get<bool>();
      }
  // Extrema the certificate puts off the box's vertices: where vertex enumeration is not enough.
  std::vector<std::string> interior, uncertified;
  std::ostringstream why;  // every case not fully certified: how many extrema, and the reasons
  for (const auto& c : results["cases"]) {
    if (c.contains("error"))
      uncertified.push_back(c["case"].get<std::string>() + " (" + c["error"].get<std::string>() +
                            ")");
    long missed = 0, total = 0;
    std::vector<std::string> reasons;
    for (const auto& [name, senses] : c["certified"].items())
      for (const auto& [sense, e] : senses.items()) {
        ++total;
        if (e["certified"].get<bool>() && !e.contains("vertex"))
          interior.push_back(c["case"].get<std::string>() + " " + sense + " " + name);
        if (e["certified"].get<bool>()) continue;
        ++missed;
        const std::string reason = e.value("reason", std::string());
        if (std::find(reasons.begin(), reasons.end(), reason) == reasons.end())
          reasons.push_back(reason);
      }
    if (missed == 0) continue;
    uncertified.push_back(c["case"].get<std::string>());
    why << "- " << c["case"].get<std::string>() << ": " << missed << " of " << total
        << " extrema not certified:";
    for (const std::string& r : reasons) why << (r == reasons.front() ? " " : "; ") << r;
    why << "\n";
  }
  out << "Certified: " << certified << " of " << extrema << " extrema. Certified extrema not at a "
      << "vertex of the box: " << interior.size();
  for (const std::string& x : interior) out << (x == interior.front() ? " (" : ", ") << x;
  out << (interior.empty() ? "" : ")") << ". Cases not fully certified: " << uncertified.size();
  for (const std::string& x : uncertified) out << (x == uncertified.front() ? " (" : ", ") << x;
  out << (uncertified.empty() ? "" : ")") << ".\n\n";
  if (!why.str().empty()) out << "## Not certified, and why\n\n" << why.str() << "\n";
  out << "| backend | global | local | infeasible | failed | unjudged | median time | worst time "
         "| mean evaluations |\n|---|---|---|---|---|---|---|---|---|\n";
  for (const std::string& b : backendsOf(results)) {
    std::map<std::string, long> count;
    std::vector<double> times;
    double evaluations = 0;
    long n = 0;
    for (const Row& row : rows) {
      const auto& r = *row.result;
      if (r["backend"] != b) continue;
      ++n;
      ++count[r["status"].get<std::string>()];
      times.push_back(r["time_s"].get<double>());
      evaluations += static_cast<double>(evaluationsOf(r));
    }
    if (n == 0) continue;
    out << "| " << b;
    for (const char* s : kStatuses) {
      char cell[32];
      std::snprintf(cell, sizeof cell, "%.0f %%", 100.0 * count[s] / n);
      out << " | " << cell;
    }
    char cells[96];
    std::snprintf(cells, sizeof cells, " | %.3g ms | %.3g ms | %.0f |\n", 1e3 * median(times),
                  1e3 * *std::max_element(times.begin(), times.end()), evaluations / n);
    out << cells;
  }
  out << "\n## Who missed what\n\n";
  bool any = false;
  for (const auto& c : results["cases"]) {
    std::ostringstream misses;
    for (const auto& r : c["results"])
      if (r["status"] != "global")
        misses << "- " << r["backend"].get<std::string>() << ": " << r["sense"].get<std::string>()
               << " " << r["coordinate"].get<std::string>() << " " << r["status"].get<std::string>()
               << (r["gap"].is_null() ? "" : " (gap " + number(r["gap"]) + ")")
               << (r["message"].get<std::string>().empty() ? ""
                                                           : ": " + r["message"].get<std::string>())
               << "\n";
    if (misses.str().empty()) continue;
    any = true;
    out << "### " << c["case"].get<std::string>() << "\n\n" << misses.str() << "\n";
  }
  if (!any) out << "Every backend found every extremum globally.\n";
  return out.str();
}

namespace {

// An SVG line chart: one polyline per series, x and y in data units mapped to the frame.
struct Chart {
  Chart(double a0, double a1, double b0, double b1, std::string t, std::string xl, std::string yl)
      : x0(a0),
        x1(a1),
        y0(b0),
        y1(b1),
        title(std::move(t)),
        xlabel(std::move(xl)),
        ylabel(std::move(yl)) {}
  double x0, x1, y0, y1;
  std::string title, xlabel, ylabel;
  std::ostringstream body;
  static constexpr double W = 640, H = 400, L = 70, R = 170, T = 40, B = 50;
  double px(double x) const { return L + (x - x0) / (x1 - x0) * (W - L - R); }
  double py(double y) const { return H - B - (y - y0) / (y1 - y0) * (H - T - B); }
  std::string svg() const {
    std::ostringstream s;
    s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << W / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"14\">" << title
      << "</text>\n"
      << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << W - L - R << "\" height=\""
      << H - T - B << "\" fill=\"none\" stroke=\"black\"/>\n"
      << "<text x=\"" << (L + W - R) / 2 << "\" y=\"" << H - 12 << "\" text-anchor=\"middle\">"
      << xlabel << "</text>\n"
      << "<text x=\"16\" y=\"" << (T + H - B) / 2 << "\" transform=\"rotate(-90 16 "
      << (T + H - B) / 2 << ")\" text-anchor=\"middle\">" << ylabel << "</text>\n"
      << body.str() << "</svg>\n";
    return s.str();
  }
};

}  // namespace

std::string performanceProfileSvg(const nlohmann::ordered_json& results) {
  // Problems: the certified extrema; backend b solves one when its result is global; its ratio
  // is its time over the fastest solver's; rho_b(tau) is the share of problems with ratio <= tau.
  const std::vector<std::string> backends = backendsOf(results);
  std::map<std::string, std::vector<double>> ratios;
  long problems = 0;
  for (const auto& c : results["cases"]) {
    std::map<std::string, std::map<std::string, double>> solved;  // problem -> backend -> time
    for (const auto& r : c["results"]) {
      const std::string key = r["coordinate"].get<std::string>() + r["sense"].get<std::string>();
      if (r["status"] == "global")
        solved[key][r["backend"].get<std::string>()] = std::max(r["time_s"].get<double>(), 1e-9);
      else
        solved[key];
    }
    for (const auto& [key, times] : solved) {
      ++problems;
      double best = std::numeric_limits<double>::infinity();
      for (const auto& [b, t] : times) best = std::min(best, t);
      for (const std::string& b : backends) {
        const auto it = times.find(b);
        ratios[b].push_back(it == times.end() ? std::numeric_limits<double>::infinity()
                                              : it->second / best);
      }
    }
  }
  double maxLog = 1;
  for (auto& [b, v] : ratios)
    for (double r : v)
      if (std::isfinite(r)) maxLog = std::max(maxLog, std::log2(r));
  Chart chart(0, std::ceil(maxLog), 0, 1,
              "Performance profiles (" + std::to_string(problems) + " extrema)",
              "log2 of the time ratio to the fastest global solver", "share solved within alpha");
  for (std::size_t i = 0; i < backends.size(); ++i) {
    std::vector<double> v = ratios[backends[i]];
    std::sort(v.begin(), v.end());
    std::ostringstream points;
    double share = 0;
    points << chart.px(0) << "," << chart.py(0);
    for (std::size_t k = 0; k < v.size() && std::isfinite(v[k]); ++k) {
      const double x = std::log2(v[k]);
      points << " " << chart.px(x) << "," << chart.py(share);
      share = static_cast<double>(k + 1) / static_cast<double>(v.size());
      points << " " << chart.px(x) << "," << chart.py(share);
    }
    points << " " << chart.px(chart.x1) << "," << chart.py(share);
    const char* colour = kColours[i % 10];
    chart.body << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"2\" points=\""
               << points.str() << "\"/>\n"
               << "<text x=\"" << Chart::W - Chart::R + 10 << "\" y=\"" << Chart::T + 16 * (i + 1)
               << "\" fill=\"" << colour << "\">" << backends[i] << "</text>\n";
  }
  for (int t = 0; t <= static_cast<int>(chart.x1); ++t)
    chart.body << "<text x=\"" << chart.px(t) << "\" y=\"" << Chart::H - Chart::B + 16
               << "\" text-anchor=\"middle\">" << t << "</text>\n";
  for (int k = 0; k <= 4; ++k)
    chart.body << "<text x=\"" << Chart::L - 6 << "\" y=\"" << chart.py(k / 4.0) + 4
               << "\" text-anchor=\"end\">" << k * 25 << " %</text>\n";
  return chart.svg();
}

std::string gapsSvg(const nlohmann::ordered_json& results) {
  // Each judged result's gap to the certified extremum, log10, one column of dots per backend.
  const std::vector<std::string> backends = backendsOf(results);
  Chart chart(-0.5, static_cast<double>(backends.size()) - 0.5, -16, 0,
              "Gaps to the certified extrema", "backend", "log10 gap (m, rad or N)");
  for (const Row& row : rowsOf(results)) {
    const auto& r = *row.result;
    if (r["gap"].is_null()) continue;
    const auto it = std::find(backends.begin(), backends.end(), r["backend"].get<std::string>());
    const double i = static_cast<double>(it - backends.begin());
    const double g = std::clamp(std::log10(std::max(r["gap"].get<double>(), 1e-16)), -16.0, 0.0);
    chart.body << "<circle cx=\"" << chart.px(i) << "\" cy=\"" << chart.py(g)
               << "\" r=\"3\" fill=\"" << kColours[static_cast<int>(i) % 10]
               << "\" fill-opacity=\"0.5\"/>\n";
  }
  for (std::size_t i = 0; i < backends.size(); ++i)
    chart.body << "<text x=\"" << Chart::W - Chart::R + 10 << "\" y=\"" << Chart::T + 16 * (i + 1)
               << "\" fill=\"" << kColours[i % 10] << "\">" << i << ": " << backends[i]
               << "</text>\n<text x=\"" << chart.px(static_cast<double>(i)) << "\" y=\""
               << Chart::H - Chart::B + 16 << "\" text-anchor=\"middle\">" << i << "</text>\n";
  for (int k = -16; k <= 0; k += 4)
    chart.body << "<text x=\"" << Chart::L - 6 << "\" y=\"" << chart.py(k) + 4
               << "\" text-anchor=\"end\">" << k << "</text>\n";
  return chart.svg();
}

}  // namespace cdpr
