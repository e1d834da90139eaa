#include "maps/MapSvg.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <sstream>

namespace cdpr {

namespace {

// One panel's values over the (folded) grid: NaN-free, with the state of each cell.
struct Panel {
  std::string title, unit;
  int columns = 1, rows = 1;
  std::vector<double> value;  // per cell, meaningful when state is Certified
  std::vector<MapStatus> state;
  std::vector<bool> present;  // a cell with no row yet (a partial map) is left blank
  bool ringNegative = false;  // a ring on cells whose value is below zero (a limit can be passed)
};

// Viridis, sampled: perceptually uniform and readable in grey.
std::string colourAt(double t) {
  static const std::array<std::array<double, 3>, 6> stops = {
      {{68, 1, 84}, {65, 68, 135}, {42, 120, 142}, {34, 168, 132}, {122, 209, 81}, {253, 231, 37}}};
  t = std::clamp(t, 0.0, 1.0) * (stops.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), stops.size() - 2);
  const double f = t - static_cast<double>(i);
  char text[8];
  std::snprintf(text, sizeof text, "#%02x%02x%02x",
                static_cast<int>(std::lround(stops[i][0] + f * (stops[i + 1][0] - stops[i][0]))),
                static_cast<int>(std::lround(stops[i][1] + f * (stops[i + 1][1] - stops[i][1]))),
                static_cast<int>(std::lround(stops[i][2] + f * (stops[i + 1][2] - stops[i][2]))));
  return text;
}

std::string number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", x);
  return text;
}

std::string escaped(const std::string& s) {
  std::string e;
  for (char c : s)
    e += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return e;
}

int targetIndex(const MapDescription& d, const std::string& name) {
  const auto it = std::find(d.targets.begin(), d.targets.end(), name);
  return it == d.targets.end() ? -1 : static_cast<int>(it - d.targets.begin());
}

// A panel from a per-row value: `pick` gives the row's value, or nullopt when it is not
// certified. Folded axes keep the worst (`larger`: the largest, else the smallest).
template <typename Pick>
Panel panelOf(const MapDescription& d, const std::vector<MapRow>& rows, std::string title,
              std::string unit, bool larger, Pick pick) {
  Panel p;
  p.title = std::move(title);
  p.unit = std::move(unit);
  p.columns = d.axes.empty() ? 1 : d.axes[0].count;
  p.rows = d.axes.size() > 1 ? d.axes[1].count : 1;
  const std::size_t cells = static_cast<std::size_t>(p.columns) * p.rows;
  p.value.assign(cells, larger ? -std::numeric_limits<double>::infinity()
                               : std::numeric_limits<double>::infinity());
  p.state.assign(cells, MapStatus::Certified);
  p.present.assign(cells, false);
  for (const MapRow& r : rows) {
    const int column = d.axes.empty() ? 0 : r.index % d.axes[0].count;
    const int row = d.axes.size() > 1 ? (r.index / d.axes[0].count) % d.axes[1].count : 0;
    const std::size_t c = static_cast<std::size_t>(row) * p.columns + column;
    p.present[c] = true;
    const auto v = r.status == MapStatus::Failed ? std::nullopt : pick(r);
    if (!v) {
      // The worst state of the folded cells is the cell's.
      const MapStatus s =
          r.status == MapStatus::Failed ? MapStatus::Failed : MapStatus::Uncertified;
      if (p.state[c] != MapStatus::Failed) p.state[c] = s;
      continue;
    }
    p.value[c] = larger ? std::max(p.value[c], *v) : std::min(p.value[c], *v);
  }
  return p;
}

void drawPanel(std::ostringstream& svg, const MapDescription& d, const Panel& p, double x0,
               double y0, double width, double height) {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::size_t c = 0; c < p.value.size(); ++c)
    if (p.present[c] && p.state[c] == MapStatus::Certified) {
      lo = std::min(lo, p.value[c]);
      hi = std::max(hi, p.value[c]);
    }
  const bool any = lo <= hi;
  svg << "<text x=\"" << x0 << "\" y=\"" << y0 - 8 << "\" font-size=\"13\">" << escaped(p.title)
      << " [" << p.unit << "]</text>\n";
  const double cw = width / p.columns, ch = height / p.rows;
  for (int r = 0; r < p.rows; ++r)
    for (int c = 0; c < p.columns; ++c) {
      const std::size_t k = static_cast<std::size_t>(r) * p.columns + c;
      if (!p.present[k]) continue;
      // The grid's second axis grows upwards, as a plot's does.
      const double x = x0 + c * cw, y = y0 + (p.rows - 1 - r) * ch;
      const char* fill = p.state[k] == MapStatus::Failed        ? "#3a3a3a"
                         : p.state[k] == MapStatus::Uncertified ? "url(#uncertified)"
                                                                : nullptr;
      const std::string colour =
          fill ? fill : colourAt(hi > lo ? (p.value[k] - lo) / (hi - lo) : 0.5);
      svg << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << cw + 0.05 << "\" height=\""
          << ch + 0.05 << "\" fill=\"" << colour << "\"/>\n";
      if (p.ringNegative && p.state[k] == MapStatus::Certified && p.value[k] < 0)
        svg << "<circle cx=\"" << x + cw / 2 << "\" cy=\"" << y + ch / 2 << "\" r=\""
            << std::max(1.5, 0.35 * std::min(cw, ch))
            << "\" fill=\"none\" stroke=\"#e0201b\" stroke-width=\"1.5\"/>\n";
      if (p.state[k] == MapStatus::Failed && cw > 6)
        svg << "<path d=\"M" << x << " " << y << "l" << cw << " " << ch << "M" << x + cw << " " << y
            << "l" << -cw << " " << ch << "\" stroke=\"#c8c8c8\" stroke-width=\"0.6\"/>\n";
    }
  svg << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << width << "\" height=\"" << height
      << "\" fill=\"none\" stroke=\"#222\"/>\n";
  // Axes: the first below, the second on the left.
  if (!d.axes.empty()) {
    const GridAxis& a = d.axes[0];
    svg << "<text x=\"" << x0 << "\" y=\"" << y0 + height + 14 << "\" font-size=\"11\">"
        << number(a.lower) << "</text><text x=\"" << x0 + width << "\" y=\"" << y0 + height + 14
        << "\" font-size=\"11\" text-anchor=\"end\">" << number(a.upper) << "</text><text x=\""
        << x0 + width / 2 << "\" y=\"" << y0 + height + 14
        << "\" font-size=\"11\" text-anchor=\"middle\">" << a.name << "</text>\n";
  }
  if (d.axes.size() > 1) {
    const GridAxis& a = d.axes[1];
    svg << "<text x=\"" << x0 - 4 << "\" y=\"" << y0 + height << "\" font-size=\"11\" "
        << "text-anchor=\"end\">" << number(a.lower) << "</text><text x=\"" << x0 - 4 << "\" y=\""
        << y0 + 10 << "\" font-size=\"11\" text-anchor=\"end\">" << number(a.upper)
        << "</text><text x=\"" << x0 - 4 << "\" y=\"" << y0 + height / 2
        << "\" font-size=\"11\" text-anchor=\"end\">" << a.name << "</text>\n";
  }
  // The colour bar, with its unit.
  const double bx = x0 + width + 12, bw = 12;
  constexpr int kSteps = 32;
  for (int s = 0; s < kSteps; ++s)
    svg << "<rect x=\"" << bx << "\" y=\"" << y0 + height * (kSteps - 1 - s) / kSteps
        << "\" width=\"" << bw << "\" height=\"" << height / kSteps + 0.05 << "\" fill=\""
        << colourAt((s + 0.5) / kSteps) << "\"/>\n";
  svg << "<text x=\"" << bx + bw + 3 << "\" y=\"" << y0 + 10 << "\" font-size=\"11\">"
      << (any ? number(hi) : "-") << "</text><text x=\"" << bx + bw + 3 << "\" y=\"" << y0 + height
      << "\" font-size=\"11\">" << (any ? number(lo) : "-") << "</text><text x=\"" << bx + bw + 3
      << "\" y=\"" << y0 + height / 2 << "\" font-size=\"11\">" << p.unit << "</text>\n";
}

}  // namespace

std::string mapSvg(const MapDescription& d, const std::vector<MapRow>& rows) {
  std::vector<Panel> panels;
  for (std::size_t t = 0; t + 1 < d.targets.size(); t += 2) {
    const std::string q = d.targets[t].substr(0, d.targets[t].size() - 4);
    if (q.rfind("tension_", 0) == 0) continue;
    panels.push_back(panelOf(d, rows, "worst |d" + q + "|", d.units[t], true,
                             [t](const MapRow& r) -> std::optional<double> {
                               const MapValue &lo = r.values[t], &hi = r.values[t + 1];
                               if (!lo.certified || !hi.certified) return std::nullopt;
                               return std::max(std::abs(lo.lower), std::abs(hi.upper));
                             }));
  }
  for (int cable = 1;; ++cable) {
    const std::string c = std::to_string(cable);
    const int aMin = targetIndex(d, "tension_A_" + c + "_min");
    const int bMin = targetIndex(d, "tension_B_" + c + "_min");
    if (aMin < 0 || bMin < 0) break;
    auto bound = [&](bool highest) {
      const int a = highest ? aMin + 1 : aMin, b = highest ? bMin + 1 : bMin;
      return [a, b, highest](const MapRow& r) -> std::optional<double> {
        const MapValue &va = r.values[a], &vb = r.values[b];
        if (!va.certified || !vb.certified) return std::nullopt;
        return highest ? std::max(va.upper, vb.upper) : std::min(va.lower, vb.lower);
      };
    };
    panels.push_back(panelOf(d, rows, "lowest tension, cable " + c, "N", false, bound(false)));
    panels.push_back(panelOf(d, rows, "highest tension, cable " + c, "N", true, bound(true)));
  }
  if (d.hasLimits()) {
    Panel margin = panelOf(d, rows, "margin to the tension limits", "N", false,
                           [&d](const MapRow& r) -> std::optional<double> {
                             const RowLimits limits = rowLimits(d, r);
                             if (!limits.certified) return std::nullopt;
                             return limits.margin;
                           });
    margin.ringNegative = true;
    panels.push_back(std::move(margin));
  }
  constexpr int kPerRow = 3;
  constexpr double kWidth = 240, kMargin = 70, kTop = 70, kGap = 60;
  const double height =
      d.axes.size() > 1
          ? kWidth * std::min(2.0, std::max(0.25, static_cast<double>(d.axes[1].count) /
                                                      std::max(1, d.axes[0].count)))
          : 40;
  const int panelRows = (static_cast<int>(panels.size()) + kPerRow - 1) / kPerRow;
  const double totalWidth = kMargin + kPerRow * (kWidth + 110);
  const double totalHeight = kTop + panelRows * (height + kGap + 20) + 20;
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << totalWidth << "\" height=\""
      << totalHeight << "\" font-family=\"sans-serif\">\n"
      << "<defs><pattern id=\"uncertified\" width=\"6\" height=\"6\" "
         "patternUnits=\"userSpaceOnUse\" "
      << "patternTransform=\"rotate(45)\"><rect width=\"6\" height=\"6\" fill=\"#d0d0d0\"/>"
      << "<line x1=\"0\" y1=\"0\" x2=\"0\" y2=\"6\" stroke=\"#8a8a8a\" stroke-width=\"2\"/>"
      << "</pattern></defs>\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << kMargin << "\" y=\"24\" font-size=\"16\">" << escaped(d.caseName)
      << ": worst case over the uncertainty box (backend " << escaped(d.backend) << ")</text>\n"
      << "<text x=\"" << kMargin << "\" y=\"42\" font-size=\"11\">hatched: not certified; dark "
      << "with a cross: failed (IK or model); further grid axes folded to their worst"
      << (d.hasLimits() ? "; red ring: a tension limit can be passed (margin below 0)" : "")
      << "</text>\n";
  for (std::size_t k = 0; k < panels.size(); ++k) {
    const double x = kMargin + static_cast<double>(k % kPerRow) * (kWidth + 110);
    const double y = kTop + static_cast<double>(k / kPerRow) * (height + kGap + 20) + 10;
    drawPanel(svg, d, panels[k], x, y, kWidth, height);
  }
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace cdpr
