#include "maps/MapGrid.hpp"

#include <algorithm>
#include <cmath>

#include "io/CommandLine.hpp"
#include "problem/InputError.hpp"
#include "problem/TextNumber.hpp"

namespace cdpr {

double GridAxis::at(int i) const {
  if (count == 1) return lower;
  return i == count - 1 ? upper : lower + (upper - lower) * i / (count - 1);
}

MapGrid::MapGrid(std::vector<GridAxis> axes, Eigen::VectorXd fixedPose)
    : axes_(std::move(axes)), fixedPose_(std::move(fixedPose)) {}

int MapGrid::size() const {
  int n = 1;
  for (const GridAxis& a : axes_) n *= a.count;
  return n;
}

std::vector<int> MapGrid::indices(int k) const {
  std::vector<int> i;
  for (const GridAxis& a : axes_) {
    i.push_back(k % a.count);
    k /= a.count;
  }
  return i;
}

Eigen::VectorXd MapGrid::pose(int k) const {
  Eigen::VectorXd p = fixedPose_;
  const std::vector<int> i = indices(k);
  for (std::size_t a = 0; a < axes_.size(); ++a) p[axes_[a].coordinate] = axes_[a].at(i[a]);
  return p;
}

std::vector<int> MapGrid::walk() const {
  // Serpentine over every axis: an axis runs backwards whenever the count of steps taken on the
  // slower axes is odd, so that consecutive poses differ by one step of one axis.
  std::vector<int> order;
  const int n = size();
  for (int step = 0; step < n; ++step) {
    int rest = step, k = 0, stride = 1, parity = 0;
    std::vector<int> digits;
    for (const GridAxis& a : axes_) {
      digits.push_back(rest % a.count);
      rest /= a.count;
    }
    // From the slowest axis down: each digit is mirrored when the slower ones' sum is odd.
    std::vector<int> index(digits.size());
    for (int a = static_cast<int>(digits.size()) - 1; a >= 0; --a) {
      index[a] = parity % 2 ? axes_[a].count - 1 - digits[a] : digits[a];
      parity += digits[a];
    }
    for (std::size_t a = 0; a < axes_.size(); ++a) {
      k += index[a] * stride;
      stride *= axes_[a].count;
    }
    order.push_back(k);
  }
  return order;
}

MapGrid parseGrid(const std::string& text, const Robot& robot, const Eigen::VectorXd& casePose) {
  const std::vector<std::string>& names = poseCoordinateNames(robot.kind);
  std::vector<GridAxis> axes;
  for (const std::string& item : commaList(text, "--grid")) {
    const auto eq = item.find('=');
    const std::string name = item.substr(0, eq);
    const auto known = std::find(names.begin(), names.end(), name);
    if (eq == std::string::npos || known == names.end()) {
      std::string list;
      for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
      throw InputError("--grid", name,
                       "expected COORDINATE=LO:HI:N with a pose coordinate of this robot (" + list +
                           "), found \"" + item + "\"");
    }
    for (const GridAxis& a : axes)
      if (a.name == name) throw InputError("--grid", name, "given twice");
    const std::string spec = item.substr(eq + 1);
    std::vector<std::string> parts;
    std::size_t from = 0;
    for (std::size_t colon; (colon = spec.find(':', from)) != std::string::npos; from = colon + 1)
      parts.push_back(spec.substr(from, colon - from));
    parts.push_back(spec.substr(from));
    const auto lo = parts.size() == 3 ? wholeNumber(parts[0]) : std::nullopt;
    const auto hi = parts.size() == 3 ? wholeNumber(parts[1]) : std::nullopt;
    const auto count = parts.size() == 3 ? wholeNumber(parts[2]) : std::nullopt;
    if (!lo || !hi || !count)
      throw InputError("--grid", name, "expected LO:HI:N (numbers), found \"" + spec + "\"");
    constexpr double kLargestAxis = 100000;
    if (!(*count >= 1 && *count <= kLargestAxis && std::floor(*count) == *count))
      throw InputError("--grid", name, "N must be a whole number from 1 to 100000");
    if (!(*lo <= *hi)) throw InputError("--grid", name, "the range is inverted (LO > HI)");
    if (*count > 1 && !(*lo < *hi)) throw InputError("--grid", name, "N > 1 points need LO < HI");
    axes.push_back(
        {name, static_cast<int>(known - names.begin()), *lo, *hi, static_cast<int>(*count)});
  }
  if (axes.empty()) throw InputError("--grid", "", "names no pose coordinate");
  double poses = 1;
  for (const GridAxis& a : axes) poses *= a.count;
  if (poses > 1e7) throw InputError("--grid", "", "more than 10^7 poses");
  return MapGrid(std::move(axes), casePose);
}

}  // namespace cdpr
