// The image a material's texture unit holds: one repeat of its texture (sRGB-encoded BGR).
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// A 1x1 white tile for untextured materials (the albedo alone colours them).
cv::Mat TextureTile(const scenes::Material& material, int size_px);

}  // namespace glassbot::render::internal
