// The image a material's texture unit holds: one repeat of its texture (sRGB-encoded BGR).
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// CV_8UC3, size_px x size_px. Throws Error (from the generator) for an unreadable image file.
cv::Mat TextureTile(const scenes::Material& material, int size_px);

}  // namespace glassbot::render::internal
