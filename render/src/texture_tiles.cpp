// Texture tiles for the GPU: one seamless repeat of each material's texture from the scene
// library's generator (sRGB-encoded BGR; the shader decodes it).
#include "texture_tiles.hpp"

#include "glassbot/scenes/texture.hpp"

namespace glassbot::render::internal {

cv::Mat TextureTile(const scenes::Material& material, int size_px) {
  return scenes::MakeTextureTile(material.opaque.texture, size_px);
}

}  // namespace glassbot::render::internal
