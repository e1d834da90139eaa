#include "problem/TensionLimits.hpp"

#include <cmath>

namespace cdpr {

std::optional<double> tensionLimitOf(const Robot& robot, const Target& target) {
  if (target.quantity.kind == QuantityKind::PoseError) return std::nullopt;
  const CableProperties& cable = robot.cables[target.quantity.index];
  // A file's limits are finite numbers: an infinite upper one means the file gave none.
  if (!std::isfinite(cable.tensionMax)) return std::nullopt;
  return target.maximize ? cable.tensionMax : cable.tensionMin;
}

const char* limitVerdictName(LimitVerdict v) {
  switch (v) {
    case LimitVerdict::Kept:
      return "kept";
    case LimitVerdict::Maybe:
      return "maybe";
    case LimitVerdict::Unknown:
      return "unknown";
    case LimitVerdict::Broken:
      return "broken";
  }
  return "unknown";
}

LimitVerdict limitVerdict(double limit, bool maximize, bool certified, double lower, double upper) {
  if (!certified) return LimitVerdict::Unknown;
  // The global max lies in [lower, upper]: above the limit for sure when lower > limit.
  if (maximize)
    return lower > limit    ? LimitVerdict::Broken
           : upper <= limit ? LimitVerdict::Kept
                            : LimitVerdict::Maybe;
  return upper < limit    ? LimitVerdict::Broken
         : lower >= limit ? LimitVerdict::Kept
                          : LimitVerdict::Maybe;
}

double limitMargin(double limit, bool maximize, double lower, double upper) {
  return maximize ? limit - upper : lower - limit;
}

}  // namespace cdpr
