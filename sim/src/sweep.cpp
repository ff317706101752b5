// Sweep files: parsing and validation (with the scene loader's YAML helpers), grid and Latin
// hypercube sampling, and applying one sample's parameters to the base scene.
#include "glassbot/sim/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numeric>
#include <optional>
#include <random>
#include <set>

#include "footprint.hpp"
#include "glassbot/angles.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/hash.hpp"
#include "glassbot/scenes/fittings.hpp"
#include "glassbot/scenes/loader.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "glassbot/scenes/yaml_reader.hpp"

namespace glassbot::sim {
namespace {

using scenes::yaml::Map;
using scenes::yaml::Value;

constexpr EnumNames<SweepSampling, 2> kSamplings{{
    {SweepSampling::kGrid, "grid"},
    {SweepSampling::kLatinHypercube, "latin_hypercube"},
}};

const std::vector<std::string> kObjectFields = {"x", "y", "yaw_deg", "size_x", "size_y", "size_z"};
const std::vector<std::string> kMaterialFields = {"opacity", "ior",      "refraction",
                                                  "blur",    "specular", "shininess"};
const std::vector<std::string> kRobotFields = {"x", "y", "yaw_deg"};
const std::vector<std::string> kCameraFields = {"mount_height", "pitch", "hfov"};
// columns of summary.csv that a parameter name must not shadow
const std::set<std::string> kReservedNames = {
    "id",      "sample", "scene",  "detector",      "controller", "seed",   "outcome",
    "message", "time_s", "frames", "glass_in_path", "collisions", "params", "wall_s"};

// The valid interval of a field (scene-file units), for messages and checks.
struct Bounds {
  double lo, hi;
  bool open_lo;          // lo itself excluded
  bool open_hi = false;  // hi itself excluded
};
Bounds FieldBounds(const std::string& field) {
  if (field == "opacity" || field == "specular") return {0.0, 1.0, false};
  if (field == "ior") return {1.0, 5.0, false};
  if (field == "refraction" || field == "blur") return {0.0, 200.0, false};
  if (field == "shininess") return {0.0, 1e5, true};
  if (field.rfind("size_", 0) == 0) return {0.0, 100.0, true};
  // the camera's, as the scene file bounds them
  if (field == "mount_height") return {0.0, 100.0, true};
  if (field == "pitch") return {-90.0, 90.0, true, true};
  if (field == "hfov") return {0.0, 180.0, true, true};
  return {-1e6, 1e6, false};  // offsets
}

// A number for `field`, checked against its bounds.
double FieldNumber(const Value& v, const std::string& field) {
  const Bounds b = FieldBounds(field);
  if (b.open_hi) return v.OpenRange(b.lo, b.hi);
  return b.open_lo ? v.OpenRange(b.lo, b.hi + 1e-12) : v.InRange(b.lo, b.hi);
}

std::vector<std::string> Names(const Value& v) {
  std::vector<std::string> names;
  if (v.IsSequence()) {
    for (const Value& item : v.Items()) names.push_back(item.String());
    if (names.empty()) v.Fail("expected a name or a non-empty list of names");
  } else {
    names.push_back(v.String());
  }
  return names;
}

// The scene's object or material called `name`; fails at `at` naming the closest one.
template <typename T>
const T& FindNamed(const std::vector<T>& items, const std::string& name, const Value& at,
                   const char* what, const Sweep& sweep) {
  std::vector<std::string> known;
  for (const T& item : items) {
    if (item.name == name) return item;
    known.push_back(item.name);
  }
  const std::string guess = scenes::yaml::ClosestMatch(name, known);
  at.Fail(std::string("no ") + what + " '" + name + "' in " + sweep.scene_path +
          (guess.empty() ? "" : " (did you mean '" + guess + "'?)"));
}

GlassVariant ParseVariant(const Value& v) {
  const Map m(v,
              {"label", "tint", "opacity", "ior", "refraction", "blur", "specular", "shininess"});
  GlassVariant g;
  g.label = m.Required("label").String();
  if (auto t = m.Get("tint")) g.tint = t->Color();
  const auto number = [&](const char* key, std::optional<float>& out) {
    if (auto x = m.Get(key)) out = static_cast<float>(FieldNumber(*x, key));
  };
  number("opacity", g.opacity);
  number("ior", g.ior);
  number("refraction", g.refraction_px);
  number("blur", g.blur_px);
  number("specular", g.specular);
  number("shininess", g.shininess);
  return g;
}

SweepParameter ParseParameter(const Value& v, const Sweep& sweep, SweepSampling sampling) {
  const Map m(
      v, {"name", "object", "material", "robot", "field", "range", "steps", "values", "variants"});
  SweepParameter p;
  p.name = m.Required("name").String();
  if (kReservedNames.count(p.name))
    m.Required("name").Fail("is a column of every episode; choose another parameter name");
  const int targets = m.Has("object") + m.Has("material") + m.Has("robot");
  if (targets != 1)
    v.FailWithoutValue("parameter '" + p.name +
                       "' needs exactly one of 'object', 'material' or 'robot'");
  const scenes::Scene& scene = sweep.base;
  if (auto o = m.Get("object")) {
    p.target = SweepTarget::kObject;
    p.targets = Names(*o);
    for (const std::string& name : p.targets) {
      const scenes::Object& target = FindNamed(scene.objects, name, *o, "object", sweep);
      if (!target.fitted_to.empty())
        o->Fail("'" + name + "' is a fitting of '" + target.fitted_to + "': sweep '" +
                target.fitted_to + "' and its fittings follow it");
    }
  } else if (auto mat = m.Get("material")) {
    p.target = SweepTarget::kMaterial;
    p.targets = Names(*mat);
    for (const std::string& name : p.targets)
      if (!FindNamed(scene.materials, name, *mat, "material", sweep).transparent)
        mat->Fail("material '" + name + "' is opaque; sweeps vary glass materials only");
  } else {
    p.target = m.Required("robot").Choice({"start", "camera"}) == 0 ? SweepTarget::kRobot
                                                                       : SweepTarget::kCamera;
  }

  // the field, then exactly one of range / values / variants
  const int kinds = m.Has("range") + m.Has("values") + m.Has("variants");
  if (kinds != 1)
    v.FailWithoutValue("parameter '" + p.name +
                       "' needs exactly one of 'range', 'values' or "
                       "'variants'");
  if (auto variants = m.Get("variants")) {
    if (p.target != SweepTarget::kMaterial)
      variants->FailWithoutValue("'variants' apply to a material parameter");
    m.Forbid("field", "variants set the fields they list");
    p.field = "variant";
    std::set<std::string> labels;
    for (const Value& item : variants->Items()) {
      p.variants.push_back(ParseVariant(item));
      if (!labels.insert(p.variants.back().label).second)
        item.Fail("label '" + p.variants.back().label + "' given twice");
    }
    if (p.variants.empty()) variants->Fail("expected at least one variant");
  } else {
    const Value field = m.Required("field");
    const std::vector<std::string>& fields = p.target == SweepTarget::kObject     ? kObjectFields
                                             : p.target == SweepTarget::kMaterial ? kMaterialFields
                                             : p.target == SweepTarget::kRobot    ? kRobotFields
                                                                                  : kCameraFields;
    p.field = fields[field.Choice(fields)];
    if (p.field.rfind("size_", 0) == 0)
      for (const std::string& name : p.targets) {
        const scenes::Object& o = FindNamed(scene.objects, name, field, "object", sweep);
        if (o.shape != scenes::Shape::kBox && o.shape != scenes::Shape::kPane)
          field.Fail("sizes can be swept for box and pane objects; '" + name + "' is a " +
                     scenes::ToString(o.shape));
      }
    if (auto r = m.Get("range")) {
      const std::vector<Value> ends = r->Items();
      if (ends.size() != 2) r->Fail("expected [low, high]");
      const double lo = FieldNumber(ends[0], p.field), hi = FieldNumber(ends[1], p.field);
      if (!(lo <= hi)) r->Fail("low must not exceed high");
      p.range = {lo, hi};
      if (sampling == SweepSampling::kGrid) {
        p.steps = m.Required("steps").PositiveInt();
      } else {
        m.Forbid("steps", "a Latin hypercube draws anywhere in the range; give samples instead");
      }
    } else {
      m.Forbid("steps", "steps divide a range");
      const Value list = m.Required("values");
      for (const Value& item : list.Items()) p.values.push_back(FieldNumber(item, p.field));
      if (p.values.empty()) list.Fail("expected at least one value");
    }
  }
  return p;
}

// Latin hypercube: per parameter, a seeded permutation of the strata plus a jitter inside each.
std::vector<double> LatinHypercube(int samples, int dims, std::uint64_t seed) {
  std::vector<double> u(static_cast<std::size_t>(samples) * dims);
  for (int d = 0; d < dims; ++d) {
    std::mt19937_64 rng(Fnv1a(std::to_string(d), seed * 0x9e3779b97f4a7c15ULL + 1));
    std::vector<int> strata(samples);
    std::iota(strata.begin(), strata.end(), 0);
    for (int i = samples - 1; i > 0; --i)  // Fisher-Yates with our own draw: portable results
      std::swap(strata[i], strata[rng() % static_cast<std::uint64_t>(i + 1)]);
    for (int i = 0; i < samples; ++i) {
      const double jitter = static_cast<double>(rng() >> 11) * 0x1.0p-53;
      u[static_cast<std::size_t>(i) * dims + d] = (strata[i] + jitter) / samples;
    }
  }
  return u;
}

// The value of parameter `p` at grid level `level` or unit coordinate `u`.
ParameterValue ValueAt(const SweepParameter& p, std::optional<int> level, double u) {
  ParameterValue value;
  value.name = p.name;
  const int levels = p.Levels();
  const int index = level ? *level : std::min(levels - 1, static_cast<int>(std::floor(u * levels)));
  if (p.range) {
    const auto [lo, hi] = *p.range;
    if (level)
      value.number = p.steps == 1 ? lo : lo + (hi - lo) * index / (p.steps - 1);
    else
      value.number = lo + (hi - lo) * u;
  } else if (!p.values.empty()) {
    value.number = p.values[index];
  } else {
    value.number = index;
    value.label = p.variants[index].label;
  }
  return value;
}

// The object or material `name` of a scene the sweep file was checked against.
template <typename T>
T& Named(std::vector<T>& items, const std::string& name) {
  for (T& item : items)
    if (item.name == name) return item;
  throw Error("sweep: " + name + " vanished from the scene", Error::Kind::kInternal);
}

void Apply(const SweepParameter& p, const ParameterValue& value, scenes::Scene& scene) {
  const double v = value.number;
  if (p.target == SweepTarget::kRobot) {
    scenes::Pose2& start = scene.robot.start;
    if (p.field == "x") start.x += v;
    if (p.field == "y") start.y += v;
    if (p.field == "yaw_deg") start.yaw += v * kDegToRad;
    return;
  }
  if (p.target == SweepTarget::kCamera) {
    scenes::CameraSpec& camera = scene.robot.camera;
    if (p.field == "mount_height") camera.mount_height = v;
    if (p.field == "pitch") camera.mount_pitch_deg = v;
    if (p.field == "hfov") camera.hfov_deg = v;
    return;
  }
  for (const std::string& name : p.targets) {
    if (p.target == SweepTarget::kObject) {
      scenes::Object& o = Named(scene.objects, name);
      if (p.field == "x") o.pose.xyz.x() += v;
      if (p.field == "y") o.pose.xyz.y() += v;
      if (p.field == "yaw_deg") o.pose.yaw += v * kDegToRad;
      if (p.field.rfind("size_", 0) == 0) {
        const int axis = p.field.back() - 'x';
        // the bottom stays where it was, so a pane keeps standing on the floor
        if (axis == 2) o.pose.xyz.z() += (v - o.size.z()) / 2;
        o.size[axis] = v;
        o.mesh = std::make_shared<const scenes::Mesh>(scenes::MakeBox(o.size));
      }
      continue;
    }
    scenes::GlassMaterial& g = Named(scene.materials, name).glass;
    if (p.field == "variant") {
      const GlassVariant& variant = p.variants[static_cast<int>(v)];
      if (variant.tint) g.tint = *variant.tint;
      g.opacity = variant.opacity.value_or(g.opacity);
      g.ior = variant.ior.value_or(g.ior);
      g.refraction_px = variant.refraction_px.value_or(g.refraction_px);
      g.blur_px = variant.blur_px.value_or(g.blur_px);
      g.specular = variant.specular.value_or(g.specular);
      g.shininess = variant.shininess.value_or(g.shininess);
    } else {
      const float f = static_cast<float>(v);
      if (p.field == "opacity") g.opacity = f;
      if (p.field == "ior") g.ior = f;
      if (p.field == "refraction") g.refraction_px = f;
      if (p.field == "blur") g.blur_px = f;
      if (p.field == "specular") g.specular = f;
      if (p.field == "shininess") g.shininess = f;
    }
  }
}

// A transparent obstacle's footprint meets the lane, as wide as the robot, from start to goal.
bool GlassInPath(const scenes::Scene& scene) {
  const scenes::RobotSpec& robot = scene.robot;
  // the world's robot footprint: the chassis, or the wheels (as wide as their diameter)
  const double half_w =
      0.5 * std::max(robot.chassis_size.y(), robot.track_width + 2.0 * robot.wheel_radius);
  const Eigen::Vector2d a(robot.start.x, robot.start.y), b = scene.goal.position;
  const Eigen::Vector2d along =
      (b - a).norm() > 1e-9 ? Eigen::Vector2d((b - a).normalized()) : Eigen::Vector2d(1, 0);
  const Eigen::Vector2d side(-along.y() * half_w, along.x() * half_w);
  const internal::Polygon lane = {a - side, b - side, b + side, a + side};
  for (const scenes::Object& o : scene.objects) {
    if (o.role != scenes::Role::kObstacle || !scene.IsTransparent(o) || !o.mesh) continue;
    if (o.physics == scenes::Physics::kNone) continue;
    const Eigen::Isometry3d X_WO = o.pose.ToIsometry();
    std::vector<Eigen::Vector3d> points;
    points.reserve(o.mesh->positions.size());
    for (const Eigen::Vector3f& p : o.mesh->positions) points.push_back(X_WO * p.cast<double>());
    if (internal::PolygonDistance(lane, internal::ConvexHull(points)) <= 0.0) return true;
  }
  return false;
}

// A non-empty list of distinct names, each checked by `check` (whose Error fails at the item).
template <typename Check>
std::vector<std::string> AgentNames(const Value& list, const std::string& what, Check check) {
  std::vector<std::string> names;
  for (const Value& item : list.Items()) {
    const std::string name = item.String();
    try {
      check(name);
    } catch (const Error& e) {
      item.Fail(e.what());
    }
    if (std::find(names.begin(), names.end(), name) != names.end())
      item.Fail(what + " given twice");
    names.push_back(name);
  }
  if (names.empty()) list.Fail("expected at least one " + what);
  return names;
}

// `NAME: number` entries that set fields of an Options struct with Set (controller::TurnOptions,
// detector::Options); an unknown name fails at its key, a bad number at its value.
template <typename Options>
void SetOptions(const Value& value, Options& options) {
  const std::vector<std::string> names = Options::FieldNames();
  const Map map(value, names);
  for (const std::string& name : names) {
    const std::optional<Value> v = map.Get(name);
    if (!v) continue;
    try {
      options.Set(name, v->String());
    } catch (const Error& e) {
      v->Fail(e.what());
    }
  }
}

}  // namespace

std::string ToString(SweepSampling sampling) { return EnumName(kSamplings, sampling); }
SweepSampling SweepSamplingFromString(const std::string& text) {
  return EnumFromName(kSamplings, text, "sampling method");
}

int SweepParameter::Levels() const {
  if (range) return std::max(1, steps);
  if (!values.empty()) return static_cast<int>(values.size());
  return static_cast<int>(variants.size());
}

Sweep ParseSweep(const std::string& yaml_text, const std::string& source_name,
                 const std::string& base_dir) {
  Sweep sweep;
  sweep.source_path = source_name;
  const Value top = scenes::yaml::ParseYaml(yaml_text, &source_name);
  if (!top.node().IsDefined() || top.node().IsNull())
    top.FailWithoutValue(
        "the sweep file is empty; expected scene, detectors, controllers, sampling, "
        "parameters");
  const Map map(top, {"description", "scene", "detectors", "controllers", "sampling", "episode",
                      "parameters", "heatmap"});
  sweep.description = map.String("description", "");

  // the base scene, loaded now so that every object and material name can be checked
  const Value scene_value = map.Required("scene");
  sweep.scene_path = scenes::yaml::ResolvePath(base_dir, scene_value.String());
  std::string scene_text;
  try {
    scene_text = ReadFile(sweep.scene_path);
  } catch (const Error& e) {
    scene_value.Fail(std::string("cannot read the scene: ") + e.what());
  }
  const std::filesystem::path scene_dir = std::filesystem::path(sweep.scene_path).parent_path();
  sweep.base = scenes::ParseScene(scene_text, sweep.scene_path,
                                  scene_dir.empty() ? "." : scene_dir.string());
  sweep.scene_path = sweep.base.source_path;

  // the controllers first: an old file names its detectors there, and is told what to write
  sweep.controllers =
      AgentNames(map.Required("controllers"), "controller", controller::CheckControllerName);
  sweep.detectors = AgentNames(map.Required("detectors"), "detector",
                               [](const std::string& name) { detector::ParseDetectorName(name); });

  const Map sampling(map.Required("sampling"), {"method", "samples", "repeats", "seed"});
  const std::vector<std::string> methods = {"grid", "latin_hypercube"};
  sweep.sampling = SweepSamplingFromString(methods[sampling.Required("method").Choice(methods)]);
  if (auto s = sampling.Get("seed")) sweep.seed = s->Uint64();
  if (sweep.sampling == SweepSampling::kGrid) {
    sampling.Forbid("samples", "a grid runs every combination; use repeats for more seeds");
    if (auto r = sampling.Get("repeats")) sweep.repeats = r->PositiveInt();
  } else {
    sampling.Forbid("repeats", "every Latin hypercube sample has its own seed");
    sweep.samples = sampling.Required("samples").PositiveInt();
  }

  if (auto e = map.Get("episode")) {
    const Map m(*e, {"max_time", "width", "height", "camera_rate", "latency",
                     "continue_after_collision", "goal", "sensor", "odometry_noise", "render",
                     "controller", "planner", "detector"});
    EpisodeOptions& o = sweep.episode;
    o.max_time_s = m.Positive("max_time", 0.0);
    if (auto w = m.Get("width")) o.width = w->PositiveInt();
    if (auto h = m.Get("height")) o.height = h->PositiveInt();
    o.camera_rate_hz = m.Positive("camera_rate", 0.0);
    o.latency_s = m.InRange("latency", 0.0, 1.0, 0.0);
    if (auto c = m.Get("continue_after_collision"))
      o.continue_after_collision = c->Choice({"false", "true"}) == 1;
    if (auto g = m.Get("goal")) sweep.goal = g->Numbers(2);
    if (auto sensor = m.Get("sensor")) {
      const std::vector<std::string> sensors = render::Options::SensorNames();
      o.render = render::Options::ForSensor(sensors[sensor->Choice(sensors)]);
    }
    if (auto r = m.Get("render")) SetOptions(*r, o.render);  // over the sensor's preset
    o.world.odometry_noise = m.InRange("odometry_noise", 0.0, 0.5, 0.0);
    if (auto c = m.Get("controller")) SetOptions(*c, o.controller);
    if (auto p = m.Get("planner")) SetOptions(*p, o.planner);
    if (auto d = m.Get("detector")) SetOptions(*d, o.detector);
    try {
      o.Validate();
    } catch (const Error& error) {
      e->FailWithoutValue(error.what());
    }
  }

  const Value parameters = map.Required("parameters");
  std::set<std::string> names;
  for (const Value& item : parameters.Items()) {
    sweep.parameters.push_back(ParseParameter(item, sweep, sweep.sampling));
    if (!names.insert(sweep.parameters.back().name).second)
      item.FailWithoutValue("parameter name '" + sweep.parameters.back().name + "' given twice");
  }

  if (auto h = map.Get("heatmap")) {
    for (const Value& item : h->Items()) {
      const std::string name = item.String();
      const auto p = std::find_if(sweep.parameters.begin(), sweep.parameters.end(),
                                  [&](const SweepParameter& q) { return q.name == name; });
      if (p == sweep.parameters.end()) item.Fail("is not a parameter of this sweep");
      if (!p->variants.empty()) item.Fail("has variants, not numbers, to draw along an axis");
      if (std::find(sweep.heatmap.begin(), sweep.heatmap.end(), name) != sweep.heatmap.end())
        item.Fail("given twice");
      sweep.heatmap.push_back(name);
    }
    if (sweep.heatmap.empty() || sweep.heatmap.size() > 2)
      h->Fail("expected one or two parameter names");
  }

  constexpr long kMaxEpisodes = 10'000'000;
  if (sweep.sampling == SweepSampling::kGrid) {
    long count = sweep.repeats;
    for (const SweepParameter& p : sweep.parameters) {
      count *= p.Levels();
      if (count * sweep.AgentCount() > kMaxEpisodes)
        parameters.FailWithoutValue("the grid has more than " + std::to_string(kMaxEpisodes) +
                                    " episodes");
    }
    sweep.samples = static_cast<int>(count);
  } else {
    if (static_cast<long>(sweep.samples) * sweep.AgentCount() > kMaxEpisodes)
      sampling.Required("samples").Fail("more than " + std::to_string(kMaxEpisodes) + " episodes");
    sweep.unit_samples =
        LatinHypercube(sweep.samples, static_cast<int>(sweep.parameters.size()), sweep.seed);
  }
  sweep.fingerprint = Hex(Fnv1a(scene_text, Fnv1a(yaml_text)));
  return sweep;
}

void OverrideAgents(Sweep& sweep, const std::vector<std::string>& detectors,
                    const std::vector<std::string>& controllers) {
  const auto replace = [&](const std::vector<std::string>& names, const std::string& flag,
                           std::vector<std::string>& into, auto check) {
    if (names.empty()) return;
    for (std::size_t i = 0; i < names.size(); ++i) {
      try {
        check(names[i]);
      } catch (const Error& e) {
        throw Error(flag + " " + names[i] + ": " + e.what());
      }
      if (std::find(names.begin(), names.begin() + i, names[i]) != names.begin() + i)
        throw Error(flag + " " + names[i] + ": given twice");
    }
    into = names;
    for (const std::string& name : names)
      sweep.agent_flags += (sweep.agent_flags.empty() ? "" : " ") + flag + " " + name;
  };
  replace(detectors, "--detector", sweep.detectors,
          [](const std::string& name) { detector::ParseDetectorName(name); });
  replace(controllers, "--controller", sweep.controllers, controller::CheckControllerName);
  if (!sweep.agent_flags.empty())
    sweep.fingerprint = Hex(Fnv1a(sweep.agent_flags, Fnv1a(sweep.fingerprint)));
}

Sweep LoadSweep(const std::string& path) {
  const std::string text = ReadFile(path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return ParseSweep(text, path, parent.empty() ? "." : parent.string());
}

SweepEpisode MakeSweepEpisode(const Sweep& sweep, int id) {
  if (id < 0 || id >= sweep.EpisodeCount())
    throw Error(sweep.source_path + ": episode " + std::to_string(id) + " is not in [0, " +
                std::to_string(sweep.EpisodeCount()) + ")");
  SweepEpisode episode;
  episode.id = id;
  const int controllers = static_cast<int>(sweep.controllers.size());
  episode.sample = id / sweep.AgentCount();
  episode.agent.detector = sweep.detectors[(id / controllers) % sweep.detectors.size()];
  episode.agent.controller = sweep.controllers[id % controllers];
  // one seed per sample: every detector and controller meet the same scene and the same noise
  episode.seed = sweep.seed * 1'000'000ULL + static_cast<std::uint64_t>(episode.sample);

  // grid: mixed radix over the parameters (the first varies slowest), repeats innermost
  const int dims = static_cast<int>(sweep.parameters.size());
  std::vector<int> levels(dims, 0);
  if (sweep.sampling == SweepSampling::kGrid) {
    int rest = episode.sample / sweep.repeats;
    for (int d = dims - 1; d >= 0; --d) {
      const int n = sweep.parameters[d].Levels();
      levels[d] = rest % n;
      rest /= n;
    }
  }
  episode.scene = sweep.base;
  if (sweep.goal) episode.scene.goal.position = *sweep.goal;
  for (int d = 0; d < dims; ++d) {
    const SweepParameter& p = sweep.parameters[d];
    const ParameterValue value =
        sweep.sampling == SweepSampling::kGrid
            ? ValueAt(p, levels[d], 0.0)
            : ValueAt(p, std::nullopt,
                      sweep.unit_samples[static_cast<std::size_t>(episode.sample) * dims + d]);
    Apply(p, value, episode.scene);
    episode.parameters.push_back(value);
  }
  // what holds a moved or resized pane moves and grows with it
  scenes::RefitFittings(episode.scene);
  episode.glass_in_path = GlassInPath(episode.scene);
  return episode;
}

}  // namespace glassbot::sim
