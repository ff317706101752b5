// Texture tiles for the GPU: one seamless repeat of each material's texture from the scene
// library's generator (sRGB-encoded BGR; the shader decodes it) and its mipmaps.
#include "texture_tiles.hpp"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "glassbot/scenes/texture.hpp"

namespace glassbot::render::internal {

cv::Mat TextureTile(const scenes::Material& material, int size_px) {
  return scenes::MakeTextureTile(material.opaque.texture, size_px);
}

std::vector<cv::Mat> MipChain(const cv::Mat& tile) {
  std::vector<cv::Mat> levels{tile};
  while (levels.back().cols > 1 || levels.back().rows > 1) {
    const cv::Mat& above = levels.back();
    cv::Mat level;
    cv::resize(above, level, cv::Size(std::max(1, above.cols / 2), std::max(1, above.rows / 2)),
               0, 0, cv::INTER_AREA);
    levels.push_back(std::move(level));
  }
  return levels;
}

}  // namespace glassbot::render::internal
