// GLSL 4.50 sources of the passes, generated per scene lighting. The loop over the lights is
// unrolled (a loop over uniform light arrays costs several times more per pixel in llvmpipe).
// Baked, the light values, ambient light and environment are constants, which llvmpipe folds
// (about 30 % faster frames); unbaked they are uniforms, so scenes with the same number and types
// of lights share one compiled program (data generation draws thousands of scenes). Colours are
// linear inside the shaders; the frame's 8-bit target holds them gamma-2 encoded (sqrt to write,
// square to read: cheaper than sRGB), the reflection targets (mirror images, environment maps)
// hold linear half floats, so a lamp far brighter than white stays bright in its reflection.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// Uniform locations shared by the C++ side and the shaders.
enum UniformLocation : int {
  kLocPCW = 0,        // mat4 projection * X_CW
  kLocZRow = 1,       // vec4 third row of X_CW
  kLocXWO = 2,        // mat4 object pose
  kLocClipPlane = 3,  // vec4 world plane: a mirror pass keeps what lies on the camera's side
  kLocEye = 10,       // vec3 camera position (world)
  kLocInstance = 11,
  kLocAmbient = 12,      // vec3 ambient light
  kLocEnvUp = 13,        // vec3 environment above the horizon (the sky, where nothing is mirrored)
  kLocLightVector = 40,  // + i, vec3: light i, directional: towards it (unit); point: position
  kLocLightColor = 48,   // + i, vec3: light i, colour times intensity
  // opaque
  kLocTexture = 20,
  kLocAlbedo = 21,
  kLocUvScale = 22,
  kLocSpecular = 23,
  // emitter (lamps)
  kLocEmission = 20,  // vec3 radiance (linear)
  // glass
  kLocBackground = 20,
  kLocDepthOpaque = 21,
  kLocTint = 22,
  kLocGlass = 23,
  kLocHighlight = 24,
  kLocRCW = 25,
  kLocBlend = 27,
  kLocEdge = 31,        // vec4 thin axis of a pane (world), w = 1 for a pane
  kLocScatter = 32,     // vec2 tan(scatter angle), fx (px)
  kLocMark = 33,        // vec4 manifestation kind (0 none, 1 band, 2 dots), height 0, 1, band
  kLocMark2 = 34,       // vec2 dot pitch (m), opacity
  kLocMarkColor = 35,   // vec3
  kLocDirt = 36,        // sampler2D dirt tile
  kLocDirtParams = 37,  // vec2 on (1/0), 1 / repeat size (1/m)
  kLocEnvironment = 38, // samplerCube environment map of a curved glass object
  kLocXOW = 39,         // mat4 world to object: a pane's surface coordinates
  // glass and reflective opaque surfaces
  kLocInvSize = 26,    // vec2 1 / frame size (px)
  kLocReflection = 28, // sampler2DArray mirror images, one layer per mirror plane
  kLocMirror = 30,     // vec4 mode (0 sky, 1 mirror layer, 2 environment map), layer,
                       // reflectivity (opaque), gloss blur (px, opaque)
};

// Texture units of the samplers above.
enum TextureUnit : int {
  kUnitMain = 0,  // opaque: material texture; glass: the opaque image behind
  kUnitDepthOpaque = 1,
  kUnitReflection = 2,
  kUnitEnvironment = 3,
  kUnitDirt = 4,
};

// The lights a shader sums (the first ones of the scene) and how their values enter it.
struct Lighting {
  bool baked = true;        // values as literals in the source, else uniforms (kLocAmbient, ...)
  std::vector<bool> point;  // per light: a point light, else directional
  std::vector<bool> lamp;   // per light: drawn as a visible lamp (a point light with a radius)
  Eigen::Vector3f ambient = Eigen::Vector3f::Zero(), env_up = Eigen::Vector3f::Zero();
  std::vector<Eigen::Vector3f> vectors, colors;  // per light, see kLocLightVector, kLocLightColor
};
Lighting LightingOf(const scenes::Scene& scene, int max_lights, bool baked);

// Shared by every pass: world position, normal, uv and the camera z of each fragment, and the
// clip distance of a mirror pass.
std::string VertexShader();

// What an opaque program is for.
struct OpaqueVariant {
  bool textured = false;
  bool reflective = false;  // mirrors the scene (samples its mirror layer; a glossy floor)
  bool linear = false;      // writes linear colour, for the half-float reflection targets
};
// Opaque surfaces: Blinn-Phong, with or without a tiled texture; writes colour, instance, depth.
std::string OpaqueFragmentShader(const Lighting& lighting, OpaqueVariant variant,
                                 double point_range_m);
// Glass: refraction of the opaque image through the surface normal, blur growing with the
// distance behind a scattering surface, tint, Fresnel reflection of the scene (its mirror
// layer, its environment map, or a sky/floor gradient), edge faces, markings, dirt and sharp
// highlights (of the lamps only where nothing mirrors them: their mirror images are the
// highlights); writes colour, instance, depth.
std::string GlassFragmentShader(const Lighting& lighting, double point_range_m);
// Lamps: radiance kLocEmission where they face the eye, a third of it at the limb; instance 0,
// so they are background in the labels.
std::string EmitterFragmentShader(bool linear);
// Ground truth only (both passes): writes instance and first-surface depth, no shading, so a
// frame that needs only labels or depth costs a fraction of a shaded one.
std::string FlatFragmentShader();

}  // namespace glassbot::render::internal
