// The images a material's texture unit holds: one repeat of its texture (sRGB-encoded BGR) and
// its mipmap levels.
#pragma once

#include <opencv2/core.hpp>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// CV_8UC3, size_px x size_px. Throws Error (from the generator) for an unreadable image file.
cv::Mat TextureTile(const scenes::Material& material, int size_px);

// The full mipmap chain of `tile`, level 0 first: each level halves the one before (floor,
// at least 1 px, as GL sizes them) by 2x2 box averaging, down to 1x1. Made on the CPU because
// llvmpipe's glGenerateMipmap draws every level through a blit shader, about 25 ms for one
// 256 px tile here, against well under 1 ms for the whole chain with cv::resize.
std::vector<cv::Mat> MipChain(const cv::Mat& tile);

}  // namespace glassbot::render::internal
