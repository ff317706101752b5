// Degrees, as scene, sweep and datagen files write angles, to the radians the code works in.
#pragma once

#include <numbers>

namespace glassbot {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;

}  // namespace glassbot
