// The cables' tension limits (robot files: "cables.tension_limits") held against certified tension
// extrema: whether the tension can leave what the winch and the cable allow somewhere in the box.
#pragma once

#include <optional>

#include "model/Robot.hpp"
#include "problem/Quantity.hpp"

namespace cdpr {

// The limit an extremum is held against [N]: the lowest allowed tension for a min, the highest for
// a max; none for a pose error or a robot whose file gives no limits.
std::optional<double> tensionLimitOf(const Robot& robot, const Target& target);

// kept: the extremum, enclosed in [lower, upper], stays within the limit everywhere in the box;
// broken: some point of the box certainly passes it; maybe: the enclosure straddles the limit (a
// smaller tension alpha decides); unknown: the extremum is not certified.
enum class LimitVerdict { Kept, Maybe, Unknown, Broken };  // in order of concern
const char* limitVerdictName(LimitVerdict v);              // "kept", "maybe", "unknown", "broken"
LimitVerdict limitVerdict(double limit, bool maximize, bool certified, double lower, double upper);

// The certified margin to the limit [N]: how far the whole enclosure stays inside it (negative:
// the limit can be passed).
double limitMargin(double limit, bool maximize, double lower, double upper);

}  // namespace cdpr
