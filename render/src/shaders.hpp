// GLSL 4.50 sources of the two passes, generated per scene: the lights, ambient light and
// environment are baked in as constants, which llvmpipe folds and unrolls (a loop over uniform
// light arrays costs several times more per pixel). Colours are linear inside the shaders and
// gamma-2 encoded in the 8-bit targets (sqrt to write, square to read: cheaper than sRGB).
#pragma once

#include <string>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// Uniform locations shared by the C++ side and the shaders.
enum UniformLocation : int {
  kLocPCW = 0,      // mat4 projection * X_CW
  kLocZRow = 1,     // vec4 third row of X_CW
  kLocXWO = 2,      // mat4 object pose
  kLocEye = 10,     // vec3 camera position (world)
  kLocInstance = 11,
  // opaque
  kLocTexture = 20, kLocAlbedo = 21, kLocUvScale = 22, kLocSpecular = 23,
  // glass
  kLocBackground = 20, kLocDepthOpaque = 21, kLocTint = 22, kLocGlass = 23, kLocHighlight = 24,
  kLocRCW = 25, kLocInvSize = 26, kLocBlend = 27,
};

// Shared by both passes: world position, normal, uv and the camera z of each fragment.
std::string VertexShader();
// Opaque pass: Blinn-Phong, with or without a tiled texture; writes colour, instance, both depths.
std::string OpaqueFragmentShader(const scenes::Scene& scene, bool textured, double point_range_m,
                                 int max_lights);
// Glass pass: refraction of the opaque image through the surface normal, blur, tint, Fresnel
// reflection of a sky/floor environment, sharp highlights; writes colour, instance, depth.
std::string GlassFragmentShader(const scenes::Scene& scene, double point_range_m, int max_lights);
// Ground truth only (both passes): writes instance and first-surface depth, no shading, so a
// frame that needs only labels or depth costs a fraction of a shaded one.
std::string FlatFragmentShader();

}  // namespace glassbot::render::internal
