// GLSL 4.50 sources of the two passes, generated per scene lighting. The loop over the lights is
// unrolled (a loop over uniform light arrays costs several times more per pixel in llvmpipe).
// Baked, the light values, ambient light and environment are constants, which llvmpipe folds
// (about 30 % faster frames); unbaked they are uniforms, so scenes with the same number and types
// of lights share one compiled program (data generation draws thousands of scenes). Colours are
// linear inside the shaders and gamma-2 encoded in the 8-bit targets (sqrt to write, square to
// read: cheaper than sRGB).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// Uniform locations shared by the C++ side and the shaders.
enum UniformLocation : int {
  kLocPCW = 0,   // mat4 projection * X_CW
  kLocZRow = 1,  // vec4 third row of X_CW
  kLocXWO = 2,   // mat4 object pose
  kLocEye = 10,  // vec3 camera position (world)
  kLocInstance = 11,
  kLocAmbient = 12,      // vec3 ambient light
  kLocEnvUp = 13,        // vec3 environment above the horizon (glass reflections: the sky)
  kLocLightVector = 40,  // + i, vec3: light i, directional: towards it (unit); point: position
  kLocLightColor = 48,   // + i, vec3: light i, colour times intensity
  // opaque
  kLocTexture = 20,
  kLocAlbedo = 21,
  kLocUvScale = 22,
  kLocSpecular = 23,
  // glass
  kLocBackground = 20,
  kLocDepthOpaque = 21,
  kLocTint = 22,
  kLocGlass = 23,
  kLocHighlight = 24,
  kLocRCW = 25,
  kLocInvSize = 26,
  kLocBlend = 27,
};

// The lights a shader sums (the first ones of the scene) and how their values enter it.
struct Lighting {
  bool baked = true;        // values as literals in the source, else uniforms (kLocAmbient, ...)
  std::vector<bool> point;  // per light: a point light, else directional
  Eigen::Vector3f ambient = Eigen::Vector3f::Zero(), env_up = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> vectors, colors;  // per light, see kLocLightVector, kLocLightColor
};
Lighting LightingOf(const scenes::Scene& scene, int max_lights, bool baked);

// Shared by both passes: world position, normal, uv and the camera z of each fragment.
std::string VertexShader();
// Opaque pass: Blinn-Phong, with or without a tiled texture; writes colour, instance, both depths.
std::string OpaqueFragmentShader(const Lighting& lighting, bool textured, double point_range_m);
// Glass pass: refraction of the opaque image through the surface normal, blur, tint, Fresnel
// reflection of a sky/floor environment, sharp highlights; writes colour, instance, depth.
std::string GlassFragmentShader(const Lighting& lighting, double point_range_m);
// Ground truth only (both passes): writes instance and first-surface depth, no shading, so a
// frame that needs only labels or depth costs a fraction of a shaded one.
std::string FlatFragmentShader();

}  // namespace glassbot::render::internal
