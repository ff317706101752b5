// Angle helpers shared by the controllers.
#pragma once

#include <cmath>
#include <numbers>

namespace glassbot::controller::internal {

// `a` wrapped to [-pi, pi] (rad).
inline double WrapAngle(double a) { return std::remainder(a, 2.0 * std::numbers::pi); }

}  // namespace glassbot::controller::internal
