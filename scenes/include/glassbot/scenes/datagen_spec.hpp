// Data-generation specs (the format is in scenes/README.md, "Data-generation specs"): which base
// scenes, glass shapes, textures, lights, camera poses and sensor effects to randomise, and the
// sampler that turns (spec, seed, index) into one scene and camera view. No rendering here.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// A closed interval sampled uniformly; min == max is a fixed value.
struct Range {
  double min = 0.0, max = 0.0;
  double Sample(std::mt19937_64& engine) const;
};
struct IntRange {
  int min = 0, max = 0;
  int Sample(std::mt19937_64& engine) const;  // uniform in [min, max]
};
// Per channel uniform between two linear RGB colours; `linked` draws once for all three, so the
// colours lie on the line from min to max (greys between two greys stay grey).
struct ColorRange {
  Eigen::Vector3f min = Eigen::Vector3f::Zero(), max = Eigen::Vector3f::Zero();
  bool linked = false;
  Eigen::Vector3f Sample(std::mt19937_64& engine) const;
};

// The glass families a spec places (and the meta.jsonl `family` of an image).
enum class GlassShape { kPane, kBox, kCylinder, kBottle, kVase, kDoor, kSpill };
std::string ToString(GlassShape shape);
GlassShape GlassShapeFromString(const std::string& text);  // throws Error naming the value

// How a surface (the floor, the walls, a distractor) is textured. A texture variant is one
// pattern seed with one pair of colours; there are `variants` per kind, fixed by (spec, seed),
// so a renderer caches them while the tint and scale vary per image.
struct SurfaceSpec {
  std::vector<TextureKind> textures{TextureKind::kTiles};      // procedural kinds, chosen uniformly
  int variants = 4;                                            // per kind, [1, 64]
  ColorRange color_a{{0.5f, 0.5f, 0.5f}, {0.8f, 0.8f, 0.8f}};  // texture colours of a variant
  ColorRange color_b{{0.15f, 0.15f, 0.15f}, {0.4f, 0.4f, 0.4f}};
  Range scale{0.3, 1.0};                                    // m per repeat
  ColorRange tint{{0.8f, 0.8f, 0.8f}, {1.0f, 1.0f, 1.0f}};  // material colour times the texture
  Range specular{0.05, 0.35};
  Range shininess{10.0, 60.0};
  double p_glossy = 0.0;         // probability that the surface mirrors the scene (polished)
  Range reflectivity{0.2, 0.9};  // its reflectivity then (scenes::OpaqueMaterial)
};

struct GlassMaterialSpec {
  ColorRange tint{{0.85f, 0.92f, 0.9f}, {1.0f, 1.0f, 1.0f}};
  Range opacity{0.06, 0.22};
  Range ior{1.33, 1.6};
  Range refraction{4.0, 18.0};  // px at 640 width
  Range blur{0.5, 3.0};         // px at 640 width
  Range specular{0.6, 1.0};
  Range shininess{150.0, 500.0};
  // what marks and soils real glass (scenes::GlassMaterial), each drawn per glass object
  double p_frosted = 0.1;      // probability that it scatters what it shows
  Range scatter{2.0, 12.0};    // deg, when frosted
  double p_dirty = 0.5;        // probability of dust and fingerprints
  Range dust{0.02, 0.4}, fingerprints{0.0, 0.8};
  double p_marked = 0.25;      // probability of safety markings (bands or dots, equally often)
  Range mark_height{0.8, 1.6}; // m, centre of the lower row; a second row 0.4-0.6 m above, or none
  Range mark_band{0.02, 0.1};  // m, band height or dot diameter
};

// The loaded mesh files of a mesh family (bottle, vase, spill), one picked per object.
struct MeshChoice {
  std::string path;
  std::shared_ptr<const Mesh> mesh;
  Eigen::AlignedBox3f bounds;
};

// What holds the glass of panes and doors (the scene keys of scenes/README.md, "Fittings"), each
// with the probability that a pane or door gets it (default 0: none) and ranges of its sizes (m).
// Drawn from an engine of their own: adding fittings to a spec changes no other draw.
struct FrameSample {
  double p = 0.0;       // panes (a door has its own frame, `door_frame`)
  double p_sill = 0.5;  // of a frame with a sill, where the pane stands high enough; else jambs to
                        // the floor
  Range face_width{0.03, 0.08};
  Range depth{0.05, 0.12};  // also the depth of bars on an unframed pane
};
struct BarSample {  // mullions or transoms, panes and doors
  double p = 0.0;
  IntRange count{1, 2};  // fewer where the glass is too small for them
  Range face_width{0.02, 0.05};
};
struct ChannelSample {  // a floor channel, unframed or sill-less panes
  double p = 0.0;
  Range height{0.03, 0.1};  // at most a third of the pane
  Range depth{0.03, 0.06};
};
struct ClampSample {  // clamps or feet on the bottom edge of an unframed pane (not in a channel)
  double p = 0.0;
  double p_top = 0.0;  // of clamps on the top edge too (a frameless door's patch fittings)
  IntRange count{2, 3};
  Range length{0.04, 0.15}, depth{0.03, 0.35}, height{0.03, 0.08}, inset{0.05, 0.25};
};
struct HandleSample {  // panes and doors
  double p = 0.0;
  std::vector<HandleType> types{HandleType::kPullBar, HandleType::kKnob, HandleType::kPushPlate};
  Range height{0.85, 1.15};  // above the floor, kept on the glass
  Range offset{-0.8, 0.8};   // share of the half width, + = left
  Range length{0.2, 0.6};    // bars and plates, at most 0.8 of the pane's height
};
struct FittingsSample {
  SurfaceSpec material;  // one material per glass object's fittings (default: plain metals)
  FrameSample frame;
  BarSample mullions, transoms;
  ChannelSample floor_channel;
  ClampSample clamps;
  HandleSample handle;
};

struct GlassSpec {
  double p_none = 0.15;  // probability of a view without glass (a negative), [0, 1]
  // probability that a view without glass has an empty frame where a pane or door would stand
  // (of the pane and door shapes among `shapes`, by weight; none without them), [0, 1]
  double p_empty_frame = 0.0;
  FittingsSample fittings;
  IntRange count{1, 2};  // glass objects in a view with glass
  std::vector<GlassShape> shapes{GlassShape::kPane};
  std::vector<double> weights{1.0};  // relative frequency of each of `shapes`
  Range distance{0.6, 5.0};          // m ahead of the camera, along its heading
  Range lateral{-0.8, 0.8};          // share of the half view width at that distance
  Range yaw{-35.0, 35.0};            // deg, turn from facing the camera
  GlassMaterialSpec material;
  // dimensions (m) per shape; see scenes/README.md for the keys and defaults
  Range pane_width{0.5, 1.6}, pane_height{0.5, 1.8}, pane_thickness{0.006, 0.015},
      pane_lift{0.0, 0.3};
  Range box_x{0.2, 0.8}, box_y{0.2, 0.8}, box_z{0.2, 0.8};
  Range cylinder_radius{0.04, 0.2}, cylinder_height{0.1, 0.6};
  Range bottle_scale{0.8, 1.6};
  double bottle_lying = 0.25;  // probability that a bottle lies on its side
  Range vase_scale{0.8, 1.6};
  Range door_width{0.8, 1.0}, door_height{1.9, 2.2}, door_frame{0.03, 0.08};
  ColorRange door_frame_color{{0.4f, 0.4f, 0.4f}, {0.75f, 0.75f, 0.75f}};
  Range spill_length{0.4, 1.5}, spill_width{0.3, 1.0};
  std::vector<MeshChoice> bottle_meshes, vase_meshes, spill_meshes;
  // per shape (GlassShape order): its own distance range instead of `distance` (small objects
  // nearer, so they cover more than a few pixels)
  std::array<std::optional<Range>, 7> shape_distance;
  const Range& DistanceOf(GlassShape shape) const {
    const auto& own = shape_distance[static_cast<int>(shape)];
    return own ? *own : distance;
  }
};

enum class DistractorShape { kBox, kCylinder, kSphere };

struct DistractorSpec {
  IntRange count{0, 3};
  std::vector<DistractorShape> shapes{DistractorShape::kBox, DistractorShape::kCylinder,
                                      DistractorShape::kSphere};
  Range size{0.1, 0.6};  // m: box edges, cylinder diameter and height, sphere diameter
  Range distance{0.6, 5.0};
  Range lateral{-0.9, 0.9};
  SurfaceSpec surface;  // kNone among the textures = a plain colour
};

struct LightSpec {
  IntRange directional{0, 2};
  IntRange point{1, 3};
  Range azimuth{-180.0, 180.0};  // deg, the way directional light travels (world)
  Range elevation{25.0, 80.0};   // deg below the horizon
  Range point_ahead{-1.5, 6.0};  // m along the camera heading
  Range point_side{-1.5, 1.5};   // m to the left of it
  Range point_height{1.0, 2.6};  // m above the floor
  ColorRange color{{0.9f, 0.87f, 0.8f}, {1.0f, 1.0f, 1.0f}};
  Range intensity{0.2, 0.7};
  Range lamp_radius{0.03, 0.1};  // m: point lights are drawn as lamps of this radius
  Range ambient{0.15, 0.35};     // grey level of the ambient light
  ColorRange sky{{0.7f, 0.72f, 0.75f}, {0.9f, 0.92f, 0.95f}};
};

struct CameraSampleSpec {
  int width = 320, height = 240;
  Range height_m{0.25, 0.6};  // camera above the floor
  Range pitch{5.0, 25.0};     // deg, downward
  Range hfov{50.0, 75.0};     // deg
  Range path{0.0, 0.6};       // share of the way from the base's robot start to its goal
  Range lateral{-0.3, 0.3};   // m off that path, to the left
  Range yaw{-15.0, 15.0};     // deg off the path heading
};

struct SensorSpec {
  Range noise{0.0, 3.0};       // gaussian noise sigma (8-bit levels), within [0, 50]
  Range blur{0.0, 0.8};        // optics blur sigma (px), within [0, 10]
  Range vignetting{0.0, 0.3};  // within [0, 0.9]
  double p_jpeg = 0.0;         // probability of a JPEG round trip
  IntRange jpeg_quality{60, 95};
};

struct BaseScene {
  std::string path;
  double weight = 1.0;
  bool keep_obstacles = false;  // keep the file's own obstacles (else only its structure stays)
  std::string floor = "floor";  // the object that is the floor: glass and distractors stand on it
  Scene scene;                  // as loaded (obstacles removed unless kept)
  Eigen::AlignedBox2d floor_bounds;  // xy extent of the floor (m)
};

struct DatagenSpec {
  std::string source;  // the file, for messages and the manifest
  std::string description;
  std::uint64_t text_hash = 0;  // FNV-1a of the spec text: a resumed run checks it
  std::vector<BaseScene> bases;
  SurfaceSpec floor, walls;
  GlassSpec glass;
  DistractorSpec distractors;
  LightSpec lights;
  CameraSampleSpec camera;
  SensorSpec sensor;
};

// Reads and validates a spec (base scenes and meshes load relative to its folder). Throws Error
// "FILE:LINE:COL: KEY.PATH: what is wrong, got VALUE" for malformed YAML, an unknown key, an
// empty range or list, min > max, a value out of bounds or a base scene or mesh that fails.
DatagenSpec LoadDatagenSpec(const std::string& path);
DatagenSpec ParseDatagenSpec(const std::string& yaml_text, const std::string& source_name,
                             const std::string& base_dir = ".");

// Sensor effects of one view (render::Options fields of the same names).
struct SensorSample {
  double noise_sigma = 0, blur_sigma_px = 0, vignetting = 0;
  int jpeg_quality = 0;  // 0 = none
};

// One view: a complete scene, where the camera is and what it is.
struct DatagenSample {
  int index = 0;
  std::string name;  // file stem, e.g. "000042"
  Scene scene;
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();  // OpenCV camera frame
  int width = 320, height = 240;
  double hfov_deg = 60.0;
  SensorSample sensor;
  std::uint64_t noise_seed = 0;
  // the placed glass objects (indices into scene.objects) and their family
  std::vector<int> glass_objects;
  std::vector<GlassShape> glass_shapes;
  // every sampled parameter as one JSON object (no rendered statistics)
  std::string meta_json;
};

// The per-index engine: a SplitMix64 stream of (seed, index), so samples can be drawn in any
// order and in parallel.
std::mt19937_64 SampleEngine(std::uint64_t seed, std::uint64_t index);

// Sample `index` of the spec: a pure function of (spec, seed, index).
DatagenSample SampleDatagen(const DatagenSpec& spec, std::uint64_t seed, int index);

}  // namespace glassbot::scenes
