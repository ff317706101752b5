// Texture tiles for the GPU. Until the procedural textures land, every material is plain white
// (the material colour alone colours it).
#include "texture_tiles.hpp"

namespace glassbot::render::internal {

cv::Mat TextureTile(const scenes::Material& material, int size_px) {
  return cv::Mat(1, 1, CV_8UC3, cv::Scalar(255, 255, 255));
}

}  // namespace glassbot::render::internal
