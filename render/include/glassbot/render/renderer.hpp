// The off-screen glass renderer: OSMesa (OpenGL 4.5 core, llvmpipe) draws a scene from a camera
// pose into colour, instance and depth targets and reads them back with per-pixel ground truth.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <span>
#include <string>
#include <vector>

#include "glassbot/render/camera.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::render {

// Ground-truth class of a pixel.
enum Label : std::uint8_t {
  kLabelBackground = 0,   // nothing, or structure (floor, walls, ceiling)
  kLabelOpaque = 1,       // an opaque obstacle
  kLabelTransparent = 2,  // a glass surface lies in front of the opaque depth
};

// Wall-clock cost of one Render call (ms). With Options::sync_passes off, llvmpipe executes the
// passes lazily, so most of their cost shows up in readback_ms; total_ms is exact either way.
struct FrameTiming {
  double reflection_ms = 0, opaque_ms = 0, glass_ms = 0, readback_ms = 0, total_ms = 0;
};

struct Frame {
  cv::Mat bgr;     // CV_8UC3, sRGB-encoded
  cv::Mat labels;  // CV_8UC1, Label: transparent wherever a glass surface is in front of the opaque
                   // depth
  cv::Mat
      instance;   // CV_16UC1: 0 = none, else 1 + index into Scene::objects (front-most glass for
                  // transparent pixels, the opaque object otherwise; structure gets its index too)
  cv::Mat depth;  // CV_32FC1 metres, z along the optical axis, first surface (glass included); 0 =
                  // nothing
  cv::Mat depth_opaque;  // CV_32FC1 metres, first opaque surface (behind any glass); 0 = nothing
  FrameTiming timing;
};

// How the renderer draws glass and which sensor effects it adds. The sensor model is off by
// default (clean pixels that match the ground truth exactly); Webcam() turns on a mild one.
struct Options {
  double near_m = 0.02;  // near clip plane (m), > 0: smaller sees closer, coarser depth buffer
  double far_m = 100.0;  // far clip plane (m), > near_m
  float refraction_alpha =
      0.85f;  // blend weight of the refracted glass composite over the straight-through
              // image, [0, 1]: 1 = pure refraction, lower leaves a faint double image
  float highlight_gain =
      4.0f;  // multiplier of glass specular highlights, [0, 100]: high saturates to white
  float ripple = 0.2f;        // waviness of the refraction offset, share of refraction_px, [0, 1]
  int texture_size_px = 256;  // pixels per texture repeat, [8, 2048]: more = sharper, more memory
  // Scene reflections: flat glass (panes, spills) and reflective floors mirror the scene in their
  // plane, curved glass (bottles, vases) reflects an environment map captured at its centre, and
  // lamps are reflected as highlights. false = glass reflects a sky gradient only (faster).
  bool reflections = true;
  float mirror_scale = 0.5f;  // resolution of the mirror images, share of the frame's, [0.1, 1]:
                              // lower is faster and blurrier
  int max_mirrors = 4;        // mirror planes drawn per frame, the largest on screen, [0, 8];
                              // other flat surfaces reflect the sky gradient
  int environment_px = 64;    // face size of curved glass's environment maps (px), [8, 512]
  bool sync_passes = false;   // glFinish after each pass so FrameTiming splits exactly (slower)
  // lights, ambient light and sky as constants in the shaders: ~30 % faster frames, but each new
  // lighting compiles new programs (tens of ms); false makes them uniforms, so SetScene between
  // scenes with the same number and types of lights compiles nothing (data generation)
  bool bake_lights = true;
  // sensor model, applied to bgr after readback (the ground truth is untouched)
  double noise_sigma = 0.0;    // std dev of additive gaussian noise in 8-bit levels, [0, 50]
  double blur_sigma_px = 0.0;  // gaussian optics blur (pixels of the output), [0, 10]
  double vignetting = 0.0;     // brightness lost in the image corners, [0, 0.9]
  int jpeg_quality = 0;        // JPEG round trip at this quality [1, 100]; 0 = off

  // A mild webcam: noise 2 levels, blur 0.5 px, 25 % vignetting, no JPEG.
  static Options Webcam();
  // The options of a sensor model by name: "clean" (the defaults) or "webcam" (Webcam()); throws
  // Error naming the value otherwise.
  static Options ForSensor(const std::string& sensor);
  static std::vector<std::string> SensorNames();  // the names ForSensor accepts: clean, webcam
  // Throws Error naming the field and its bound.
  void Validate() const;
  // Sets the field called `name` (as spelled above, e.g. "reflections") from `value`; throws
  // Error naming both when the name is unknown or the value is not of the field's type. Not
  // validated (call Validate once all overrides are in).
  void Set(const std::string& name, const std::string& value);
  // The names Set accepts, in declaration order.
  static std::vector<std::string> FieldNames();
};

// Which buffers a Render call produces. What is not asked for is not read back (and colour not
// even shaded: a labels-only frame draws with flat shaders) and stays empty in the Frame, so a
// caller that needs only the ground truth, or only the image, pays for that alone.
struct Outputs {
  bool color = true;   // Frame::bgr (with the sensor model)
  bool labels = true;  // Frame::labels and Frame::instance
  bool depth = true;   // Frame::depth and Frame::depth_opaque

  static Outputs All() { return {}; }
  static Outputs ColorOnly() { return {true, false, false}; }
  static Outputs LabelsOnly() { return {false, true, false}; }
  bool Any() const { return color || labels || depth; }
};

// Point lights fall off as intensity / (1 + (d / kPointLightRange_m)^2). A lamp (a point light
// with a radius r) is drawn as a sphere of radiance intensity * (kPointLightRange_m / r)^2,
// which gives that fall-off far from it.
inline constexpr double kPointLightRange_m = 3.0;
// At most this many of the scene's lights are used (the first ones).
inline constexpr int kMaxLights = 8;
// Environment maps are captured for at most this many curved glass objects (the first ones);
// the others reflect the sky gradient.
inline constexpr int kMaxEnvironmentMaps = 32;
// Environment maps are captured again when an opaque object has moved more than this (m).
inline constexpr double kEnvironmentRefresh_m = 0.01;

class Renderer {
 public:
  // Uploads the scene's meshes and textures. The scene must outlive the renderer. One OSMesa
  // context per renderer; a renderer is used from one thread at a time, several renderers may run
  // in different threads. Throws Error(kInternal) if no GL context can be made, Error (bad
  // input) if an object has no mesh or a material index is out of range.
  explicit Renderer(const scenes::Scene& scene, Options options = {});
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws `scene` from now on, with `options`, keeping the GL context, the framebuffers, the
  // compiled programs (cached by source: per lighting, with bake_lights off per number and types
  // of the lights) and the texture tiles (one per distinct texture, at most 128 kept): switching
  // between many different scenes (data generation, sweeps) costs a mesh upload, not a new
  // context, shader compilation and texture generation. Draws exactly what a new
  // Renderer(scene, options) would. The scene must outlive its use. Same errors as the
  // constructor; on error the previous scene and options stay in use.
  void SetScene(const scenes::Scene& scene, const Options& options);
  // The same with the options in use (those of the constructor or the last SetScene), NOT the
  // defaults: a renderer made with a sensor model keeps it across scenes.
  void SetScene(const scenes::Scene& scene);

  // Renders the scene from camera pose X_WC (OpenCV camera frame). `X_WO` optionally overrides the
  // pose of every scene object (one per Scene::objects, e.g. dynamic bodies moved by physics);
  // empty = as loaded. `seed` drives the sensor noise only. `outputs` selects the buffers filled;
  // the others are empty. The returned frame's buffers are reused: valid until the next Render
  // call (clone to keep). Throws Error on a bad camera, X_WO size or no output asked for,
  // Error(kInternal) on a GL error.
  const Frame& Render(const CameraModel& camera, const Eigen::Isometry3d& X_WC,
                      std::span<const Eigen::Isometry3d> X_WO = {}, std::uint64_t seed = 0,
                      Outputs outputs = Outputs::All());

  // Moves the last rendered frame's buffers out to the caller, who then owns them; the next
  // Render allocates new ones instead of overwriting them. For a caller that keeps every frame
  // (the Python module hands them to NumPy) without copying it. Empty before the first Render.
  Frame ReleaseFrame();

  // The GL version string of the context (e.g. "4.5 (Core Profile) Mesa 22.3.6").
  std::string GlVersion() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// For a process that renders in `workers` threads at once (sweep, datagen): unless the user set
// LP_NUM_THREADS, makes llvmpipe rasterise synchronously in each worker's own thread
// (LP_NUM_THREADS=0), which measured faster than its asynchronous rasteriser threads. Call
// before the first Renderer; does nothing for workers <= 1. (Renderers in different threads
// never call GL at once in any case: see Renderer.)
void UseWorkerThreadRasterisation(int workers);

}  // namespace glassbot::render
