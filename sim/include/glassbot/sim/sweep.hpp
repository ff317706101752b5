// Scenario sweeps: a sweep file names a base scene, the detectors and controllers and the
// parameters to vary (obstacle offsets, yaw, size, glass parameters, robot start), sampled as a
// full grid or as a Latin hypercube. Episode i of a sweep is a pure function of (sweep, i): its
// varied scene, detector, controller and seed. The format is documented in scenes/sweeps/README.md.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"
#include "glassbot/sim/episode.hpp"

namespace glassbot::sim {

enum class SweepSampling {
  kGrid,            // every combination of every parameter's levels, `repeats` seeds each
  kLatinHypercube,  // `samples` points, each parameter's range cut into `samples` strata
};
std::string ToString(SweepSampling sampling);
SweepSampling SweepSamplingFromString(const std::string& text);  // throws Error naming the value

// What a parameter changes.
enum class SweepTarget {
  kObject,    // objects: x, y, yaw_deg (offsets of the pose), size_x, size_y, size_z (m, box/pane)
  kMaterial,  // glass materials: opacity, ior, refraction, blur, specular, shininess, or variants
  kRobot,     // the robot's start: x, y, yaw_deg (offsets)
  kCamera,    // the robot's camera mount: mount_height (m), pitch, hfov (degrees), set, not
              // offset (Algorithm 1's bottom row sees the floor from a distance they fix)
};

// A labelled set of glass-material values (a "glass type"): unset fields keep the base value.
struct GlassVariant {
  std::string label;
  std::optional<Eigen::Vector3f> tint;
  std::optional<float> opacity, ior, refraction_px, blur_px, specular, shininess;
};

// One dimension of a sweep.
struct SweepParameter {
  std::string name;  // column name in episodes.jsonl and summary.csv
  SweepTarget target = SweepTarget::kObject;
  std::vector<std::string>
      targets;        // object or material names (all changed alike); empty for the robot
  std::string field;  // see SweepTarget; "variant" for variants
  // exactly one of: a continuous range (grid: `steps` evenly spaced levels, ends included;
  // Latin hypercube: anywhere in it), a list of numbers, a list of glass variants
  std::optional<std::pair<double, double>> range;
  int steps = 0;
  std::vector<double> values;
  std::vector<GlassVariant> variants;

  // Number of grid levels (steps, values or variants).
  int Levels() const;
  // Whether this parameter places an object (x or y of an object): heat-map axes.
  bool IsPlacement() const {
    return target == SweepTarget::kObject && (field == "x" || field == "y");
  }
};

struct Sweep {
  std::string source_path;  // the sweep file, as given
  std::string description;
  std::string scene_path;  // the base scene file (resolved against the sweep file's folder)
  scenes::Scene base;      // the loaded base scene
  // every sample runs with each detector and each controller (every pair)
  std::vector<std::string> detectors;    // detector names (detector::ParseDetectorName)
  std::vector<std::string> controllers;  // controller names (ControllerChoices)
  // the command-line flags that replaced the file's lists (OverrideAgents), "" = none: a
  // replay of one of its episodes must repeat them
  std::string agent_flags;
  SweepSampling sampling = SweepSampling::kGrid;
  int samples = 0;         // number of samples (grid: product of the levels times repeats)
  int repeats = 1;         // grid: seeds per grid point
  std::uint64_t seed = 1;  // of the Latin hypercube and of every episode
  EpisodeOptions episode;  // max_time, resolution, camera rate, ... of every episode
  std::optional<Eigen::Vector2d> goal;  // replaces the base scene's goal position
  std::vector<SweepParameter> parameters;
  // the one or two numeric parameters `sweep report` draws the collision rate over; empty:
  // the first two placement parameters (SweepParameter::IsPlacement)
  std::vector<std::string> heatmap;
  // Latin hypercube: unit coordinates [sample * parameters.size() + parameter] in [0, 1),
  // drawn at load time from `seed`; empty for a grid.
  std::vector<double> unit_samples;
  // FNV-1a of the sweep text and the base scene text: shards of one sweep agree on it.
  std::string fingerprint;

  int AgentCount() const { return static_cast<int>(detectors.size() * controllers.size()); }
  int EpisodeCount() const { return samples * AgentCount(); }
};

// Reads and validates a sweep file and its base scene; every error names the file, line,
// column, key and value (or the scene file's), before any episode runs.
Sweep LoadSweep(const std::string& path);
// As LoadSweep, from text; the scene path resolves against `base_dir`.
Sweep ParseSweep(const std::string& yaml_text, const std::string& source_name,
                 const std::string& base_dir = ".");
// Replaces the file's detectors and/or controllers (a non-empty list replaces its own), as
// `--detector` and `--controller` flags do; the fingerprint and agent_flags change with them.
// Throws Error naming a bad or repeated name.
void OverrideAgents(Sweep& sweep, const std::vector<std::string>& detectors,
                    const std::vector<std::string>& controllers);

// The value a parameter takes in one sample: a number, or a variant's label.
struct ParameterValue {
  std::string name;
  double number = 0.0;  // the offset, size or field value; the variant index for variants
  std::string label;    // the variant's label; empty for numbers
};

struct SweepEpisode {
  int id = 0;      // [0, EpisodeCount())
  int sample = 0;  // id / AgentCount(): episodes of one sample share scene and seed
  Agent agent;     // detector id / controllers % detectors, controller id % controllers
  std::uint64_t seed = 0;
  std::vector<ParameterValue> parameters;  // one per Sweep::parameters
  scenes::Scene scene;                     // the base scene with the parameters applied
  // Whether a transparent obstacle stands in the straight lane, as wide as the robot, from the
  // start to the goal: the episodes where a blind robot must collide.
  bool glass_in_path = false;
};

// Episode `id` of the sweep. Throws Error for an id out of range or a sample that makes an
// invalid scene (naming the parameter and the value).
SweepEpisode MakeSweepEpisode(const Sweep& sweep, int id);

}  // namespace glassbot::sim
