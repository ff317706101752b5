// Data-generation specs: parsing with the scene loader's validating reader, and the sampler that
// builds one randomised scene and camera view per index.
#include "glassbot/scenes/datagen_spec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <set>
#include <sstream>

#include "datagen_fittings.hpp"
#include "glassbot/angles.hpp"
#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/hash.hpp"
#include "glassbot/scenes/fittings.hpp"
#include "glassbot/scenes/loader.hpp"
#include "glassbot/scenes/mesh_io.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "glassbot/scenes/yaml_reader.hpp"
#include "random_draws.hpp"

namespace glassbot::scenes {
namespace internal {
namespace {

using yaml::Map;
using yaml::ResolvePath;
using yaml::Value;

constexpr int kMaxPlacementTries = 12;  // per object, before it is placed overlapping
constexpr double kWallMargin_m = 0.05;  // objects keep this far inside the floor's edge

const std::vector<std::string> kGlassShapeNames = {"pane", "box",  "cylinder", "bottle",
                                                   "vase", "door", "spill"};
const std::vector<std::string> kDistractorNames = {"box", "cylinder", "sphere"};
// the procedural kinds: an image texture needs a file, which a spec's surfaces do not name
const std::vector<std::string> kSurfaceKinds = [] {
  std::vector<std::string> names = TextureKindNames();
  std::erase(names, ToString(TextureKind::kImage));
  return names;
}();

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// ---------------------------------------------------------------------------------------------
// parsing

class SpecParser {
 public:
  explicit SpecParser(const std::string& base_dir) : base_dir_(base_dir) {}

  DatagenSpec Parse(const Value& top) {
    if (!top.node().IsDefined() || top.node().IsNull())
      top.FailWithoutValue("the spec is empty; expected a mapping with bases, glass, ...");
    const Map m(top, {"description", "image", "bases", "floor", "walls", "glass", "distractors",
                      "lights", "camera", "sensor"});
    DatagenSpec spec;
    spec.description = m.String("description", "");
    const Value bases = m.Required("bases");
    const std::vector<Value> items = bases.Items();
    if (items.empty()) bases.Fail("empty list: name at least one base scene");
    for (const Value& item : items) spec.bases.push_back(ParseBase(item));
    if (auto v = m.Get("image")) ParseImage(*v, spec.camera);
    if (auto v = m.Get("floor")) spec.floor = ParseSurface(*v, spec.floor);
    if (auto v = m.Get("walls")) spec.walls = ParseSurface(*v, spec.walls);
    if (auto v = m.Get("glass")) spec.glass = ParseGlass(*v);
    if (auto v = m.Get("distractors")) spec.distractors = ParseDistractors(*v);
    if (auto v = m.Get("lights")) spec.lights = ParseLights(*v);
    if (auto v = m.Get("camera")) ParseCamera(*v, spec.camera);
    if (auto v = m.Get("sensor")) spec.sensor = ParseSensor(*v);
    CheckMeshes(m, spec.glass);
    return spec;
  }

 private:
  // `key: 0.3` (fixed) or `key: [min, max]`, both ends in [lo, hi]
  Range ParseRange(const Map& m, const char* key, Range fallback, double lo, double hi) {
    const auto v = m.Get(key);
    if (!v) return fallback;
    Range r;
    if (v->IsScalar()) {
      r.min = r.max = v->InRange(lo, hi);
      return r;
    }
    if (!v->IsSequence()) v->Fail("expected a number or a range [min, max]");
    const std::vector<Value> ends = v->Items();
    if (ends.empty()) v->Fail("empty range: expected [min, max]");
    if (ends.size() != 2) v->Fail("expected a range [min, max]");
    r.min = ends[0].InRange(lo, hi);
    r.max = ends[1].InRange(lo, hi);
    if (r.min > r.max) v->Fail("min > max in the range [min, max]");
    return r;
  }

  IntRange ParseIntRange(const Map& m, const char* key, IntRange fallback, int lo, int hi) {
    const auto v = m.Get(key);
    if (!v) return fallback;
    const auto whole = [&](const Value& e) {
      const double x = e.InRange(lo, hi);
      if (x != std::floor(x)) e.Fail("expected a whole number");
      return static_cast<int>(x);
    };
    IntRange r;
    if (v->IsScalar()) {
      r.min = r.max = whole(*v);
      return r;
    }
    if (!v->IsSequence()) v->Fail("expected a whole number or a range [min, max]");
    const std::vector<Value> ends = v->Items();
    if (ends.empty()) v->Fail("empty range: expected [min, max]");
    if (ends.size() != 2) v->Fail("expected a range [min, max]");
    r.min = whole(ends[0]);
    r.max = whole(ends[1]);
    if (r.min > r.max) v->Fail("min > max in the range [min, max]");
    return r;
  }

  // `key: [r, g, b]` (fixed) or `key: {min: [r, g, b], max: [r, g, b]}`
  ColorRange ParseColorRange(const Map& m, const char* key, ColorRange fallback) {
    const auto v = m.Get(key);
    if (!v) return fallback;
    ColorRange r;
    if (v->IsSequence()) {
      r.min = r.max = v->Color();
      return r;
    }
    const Map c(*v, {"min", "max", "linked"});
    r.min = c.Required("min").Color();
    const Value max = c.Required("max");
    r.max = max.Color();
    if (auto l = c.Get("linked")) r.linked = l->Choice({"false", "true"}) == 1;
    for (int i = 0; i < 3; ++i)
      if (r.min[i] > r.max[i]) max.Fail("min > max in channel " + std::to_string(i));
    return r;
  }

  double Probability(const Map& m, const char* key, double fallback) {
    return m.InRange(key, 0.0, 1.0, fallback);
  }

  // a name or a non-empty list of names, each one of `choices`
  std::vector<int> Choices(const Value& v, const std::vector<std::string>& choices) {
    if (v.IsScalar()) return {v.Choice(choices)};
    const std::vector<Value> items = v.Items();
    if (items.empty()) v.Fail("empty list: name at least one of them");
    std::vector<int> out;
    for (const Value& item : items) out.push_back(item.Choice(choices));
    return out;
  }

  BaseScene ParseBase(const Value& v) {
    BaseScene base;
    const Value* scene_value = &v;
    std::optional<Value> scene_key;
    if (v.IsScalar()) {
      base.path = ResolvePath(base_dir_, v.String());
    } else {
      const Map m(v, {"scene", "weight", "keep_obstacles", "floor"});
      scene_key = m.Required("scene");
      scene_value = &*scene_key;
      base.path = ResolvePath(base_dir_, scene_key->String());
      base.weight = m.Positive("weight", base.weight);
      if (auto k = m.Get("keep_obstacles")) base.keep_obstacles = k->Choice({"false", "true"});
      base.floor = m.String("floor", base.floor);
    }
    try {
      base.scene = LoadScene(base.path);
    } catch (const Error& e) {
      scene_value->FailWithoutValue(e.what());
    }
    if (!base.keep_obstacles) DropObstacles(base.scene);
    const auto floor = std::find_if(base.scene.objects.begin(), base.scene.objects.end(),
                                    [&](const Object& o) { return o.name == base.floor; });
    if (floor == base.scene.objects.end())
      scene_value->Fail("the base scene has no object named '" + base.floor +
                        "' to stand things on (set 'floor: NAME')");
    const Eigen::Isometry3d X_WF = floor->pose.ToIsometry();
    for (const Eigen::Vector3f& p : floor->mesh->positions)
      base.floor_bounds.extend((X_WF * p.cast<double>()).head<2>());
    const Eigen::Vector2d start(base.scene.robot.start.x, base.scene.robot.start.y);
    if ((base.scene.goal.position - start).norm() < 1e-6)
      scene_value->Fail("the base scene's goal equals its robot start: no path to sample along");
    return base;
  }

  // The base's obstacles go, and with a pane the fittings that hang on it (handle, clamps,
  // floor channel); a frame stays, with its bars, as an empty frame: it looks like glass.
  static void DropObstacles(Scene& scene) {
    std::set<std::string> dropped, framed;
    for (const Object& o : scene.objects)
      if (o.role == Role::kObstacle) {
        dropped.insert(o.name);
        if (o.fittings.frame) framed.insert(o.name);
      }
    std::erase_if(scene.objects, [&](const Object& o) {
      if (o.role == Role::kObstacle) return true;
      if (!dropped.count(o.fitted_to)) return false;
      const bool bar = o.fitting == Fitting::kMullion || o.fitting == Fitting::kTransom;
      return !(o.fitting == Fitting::kFrame || (bar && framed.count(o.fitted_to)));
    });
    for (Object& o : scene.objects)
      if (dropped.count(o.fitted_to)) o.fitted_to.clear();
  }

  void ParseImage(const Value& v, CameraSampleSpec& camera) {
    const Map m(v, {"width", "height"});
    if (auto w = m.Get("width")) camera.width = w->PositiveInt();
    if (auto h = m.Get("height")) camera.height = h->PositiveInt();
    if (camera.width < 16 || camera.width > 4096) m.Required("width").Fail("must be in [16, 4096]");
    if (camera.height < 16 || camera.height > 4096)
      m.Required("height").Fail("must be in [16, 4096]");
  }

  SurfaceSpec ParseSurface(const Value& v, SurfaceSpec s) {
    const Map m(v, {"textures", "variants", "color_a", "color_b", "scale", "tint", "specular",
                    "shininess", "p_glossy", "reflectivity"});
    if (auto t = m.Get("textures")) {
      s.textures.clear();
      for (int k : Choices(*t, kSurfaceKinds))
        s.textures.push_back(TextureKindFromString(kSurfaceKinds[k]));
    }
    if (auto n = m.Get("variants")) {
      s.variants = n->PositiveInt();
      if (s.variants > 64) n->Fail("must be in [1, 64]");
    }
    s.color_a = ParseColorRange(m, "color_a", s.color_a);
    s.color_b = ParseColorRange(m, "color_b", s.color_b);
    s.scale = ParseRange(m, "scale", s.scale, 0.01, 100.0);
    s.tint = ParseColorRange(m, "tint", s.tint);
    s.specular = ParseRange(m, "specular", s.specular, 0.0, 1.0);
    s.shininess = ParseRange(m, "shininess", s.shininess, 1.0, 10000.0);
    s.p_glossy = Probability(m, "p_glossy", s.p_glossy);
    s.reflectivity = ParseRange(m, "reflectivity", s.reflectivity, 0.0, 1.0);
    return s;
  }

  GlassSpec ParseGlass(const Value& v) {
    const Map m(v, {"p_none", "p_empty_frame", "count", "shapes", "distance", "lateral", "yaw",
                    "material", "fittings", "pane", "box", "cylinder", "bottle", "vase", "door",
                    "spill"});
    GlassSpec g;
    g.p_none = Probability(m, "p_none", g.p_none);
    g.p_empty_frame = Probability(m, "p_empty_frame", g.p_empty_frame);
    g.count = ParseIntRange(m, "count", g.count, 1, 16);
    if (auto s = m.Get("shapes")) ParseWeights(*s, g);
    g.distance = ParseRange(m, "distance", g.distance, 0.05, 100.0);
    g.lateral = ParseRange(m, "lateral", g.lateral, -5.0, 5.0);
    g.yaw = ParseRange(m, "yaw", g.yaw, -180.0, 180.0);
    if (auto mat = m.Get("material")) {
      const Map mm(*mat, {"tint", "opacity", "ior", "refraction", "blur", "specular", "shininess",
                          "p_frosted", "scatter", "p_dirty", "dust", "fingerprints", "p_marked",
                          "mark_height", "mark_band"});
      GlassMaterialSpec& s = g.material;
      s.tint = ParseColorRange(mm, "tint", s.tint);
      s.opacity = ParseRange(mm, "opacity", s.opacity, 0.0, 1.0);
      s.ior = ParseRange(mm, "ior", s.ior, 1.0, 3.0);
      s.refraction = ParseRange(mm, "refraction", s.refraction, 0.0, 100.0);
      s.blur = ParseRange(mm, "blur", s.blur, 0.0, 50.0);
      s.specular = ParseRange(mm, "specular", s.specular, 0.0, 1.0);
      s.shininess = ParseRange(mm, "shininess", s.shininess, 1.0, 10000.0);
      s.p_frosted = Probability(mm, "p_frosted", s.p_frosted);
      s.scatter = ParseRange(mm, "scatter", s.scatter, 0.0, 45.0);
      s.p_dirty = Probability(mm, "p_dirty", s.p_dirty);
      s.dust = ParseRange(mm, "dust", s.dust, 0.0, 1.0);
      s.fingerprints = ParseRange(mm, "fingerprints", s.fingerprints, 0.0, 1.0);
      s.p_marked = Probability(mm, "p_marked", s.p_marked);
      s.mark_height = ParseRange(mm, "mark_height", s.mark_height, 0.0, 10.0);
      s.mark_band = ParseRange(mm, "mark_band", s.mark_band, 0.001, 1.0);
    }
    constexpr double kBig = 50.0;  // m: no glass object is larger
    if (auto p = m.Get("pane")) {
      const Map pm(*p, {"width", "height", "thickness", "lift", "distance"});
      ShapeDistance(pm, GlassShape::kPane, g);
      g.pane_width = ParseRange(pm, "width", g.pane_width, 0.01, kBig);
      g.pane_height = ParseRange(pm, "height", g.pane_height, 0.01, kBig);
      g.pane_thickness = ParseRange(pm, "thickness", g.pane_thickness, 0.001, 0.5);
      g.pane_lift = ParseRange(pm, "lift", g.pane_lift, 0.0, kBig);
    }
    if (auto p = m.Get("box")) {
      const Map pm(*p, {"x", "y", "z", "distance"});
      ShapeDistance(pm, GlassShape::kBox, g);
      g.box_x = ParseRange(pm, "x", g.box_x, 0.01, kBig);
      g.box_y = ParseRange(pm, "y", g.box_y, 0.01, kBig);
      g.box_z = ParseRange(pm, "z", g.box_z, 0.01, kBig);
    }
    if (auto p = m.Get("cylinder")) {
      const Map pm(*p, {"radius", "height", "distance"});
      ShapeDistance(pm, GlassShape::kCylinder, g);
      g.cylinder_radius = ParseRange(pm, "radius", g.cylinder_radius, 0.005, kBig);
      g.cylinder_height = ParseRange(pm, "height", g.cylinder_height, 0.005, kBig);
    }
    if (auto p = m.Get("bottle")) {
      const Map pm(*p, {"mesh", "scale", "lying", "distance"});
      ShapeDistance(pm, GlassShape::kBottle, g);
      g.bottle_meshes = ParseMeshes(pm);
      g.bottle_scale = ParseRange(pm, "scale", g.bottle_scale, 0.01, 100.0);
      g.bottle_lying = Probability(pm, "lying", g.bottle_lying);
    }
    if (auto p = m.Get("vase")) {
      const Map pm(*p, {"mesh", "scale", "distance"});
      ShapeDistance(pm, GlassShape::kVase, g);
      g.vase_meshes = ParseMeshes(pm);
      g.vase_scale = ParseRange(pm, "scale", g.vase_scale, 0.01, 100.0);
    }
    if (auto p = m.Get("door")) {
      const Map pm(*p, {"width", "height", "frame", "frame_color", "distance"});
      ShapeDistance(pm, GlassShape::kDoor, g);
      g.door_width = ParseRange(pm, "width", g.door_width, 0.05, kBig);
      g.door_height = ParseRange(pm, "height", g.door_height, 0.05, kBig);
      g.door_frame = ParseRange(pm, "frame", g.door_frame, 0.005, 1.0);
      g.door_frame_color = ParseColorRange(pm, "frame_color", g.door_frame_color);
    }
    if (auto p = m.Get("spill")) {
      const Map pm(*p, {"mesh", "length", "width", "distance"});
      ShapeDistance(pm, GlassShape::kSpill, g);
      g.spill_meshes = ParseMeshes(pm);
      g.spill_length = ParseRange(pm, "length", g.spill_length, 0.01, kBig);
      g.spill_width = ParseRange(pm, "width", g.spill_width, 0.01, kBig);
    }
    g.fittings.material = PlainMetals();
    if (auto f = m.Get("fittings")) ParseFittings(*f, g);
    return g;
  }

  // fittings are painted or bare metal unless the spec says otherwise
  static SurfaceSpec PlainMetals() {
    SurfaceSpec s;
    s.textures = {TextureKind::kNone};
    s.variants = 8;
    s.color_a = {{0.2f, 0.2f, 0.2f}, {0.85f, 0.85f, 0.87f}, true};
    s.tint = {{0.92f, 0.92f, 0.92f}, {1.0f, 1.0f, 1.0f}};
    s.specular = {0.3, 0.8};
    s.shininess = {20.0, 120.0};
    return s;
  }

  // glass.fittings (scenes/README.md, "Data-generation specs"): a probability per fitting and
  // ranges of its sizes
  void ParseFittings(const Value& v, GlassSpec& g) {
    const Map m(v, {"material", "frame", "mullions", "transoms", "floor_channel", "clamps",
                    "handle"});
    FittingsSample& f = g.fittings;
    constexpr double kMaxSize = 5.0;  // m: no fitting is larger
    if (auto s = m.Get("material")) f.material = ParseSurface(*s, f.material);
    if (auto s = m.Get("frame")) {
      const Map fm(*s, {"p", "p_sill", "face_width", "depth"});
      f.frame.p = Probability(fm, "p", f.frame.p);
      f.frame.p_sill = Probability(fm, "p_sill", f.frame.p_sill);
      f.frame.face_width = ParseRange(fm, "face_width", f.frame.face_width, 0.001, kMaxSize);
      f.frame.depth = ParseDepth(fm, f.frame.depth, g);
    }
    for (const auto& [key, bars] : {std::pair{"mullions", &f.mullions}, {"transoms", &f.transoms}})
      if (auto s = m.Get(key)) {
        const Map bm(*s, {"p", "count", "face_width"});
        bars->p = Probability(bm, "p", bars->p);
        bars->count = ParseIntRange(bm, "count", bars->count, 1, 16);
        bars->face_width = ParseRange(bm, "face_width", bars->face_width, 0.001, kMaxSize);
      }
    if (auto s = m.Get("floor_channel")) {
      const Map cm(*s, {"p", "height", "depth"});
      f.floor_channel.p = Probability(cm, "p", f.floor_channel.p);
      f.floor_channel.height = ParseRange(cm, "height", f.floor_channel.height, 0.001, kMaxSize);
      f.floor_channel.depth = ParseDepth(cm, f.floor_channel.depth, g);
    }
    if (auto s = m.Get("clamps")) {
      const Map cm(*s, {"p", "p_top", "count", "length", "depth", "height", "inset"});
      ClampSample& c = f.clamps;
      c.p = Probability(cm, "p", c.p);
      c.p_top = Probability(cm, "p_top", c.p_top);
      c.count = ParseIntRange(cm, "count", c.count, 1, 16);
      c.length = ParseRange(cm, "length", c.length, 0.001, kMaxSize);
      c.depth = ParseDepth(cm, c.depth, g);
      c.height = ParseRange(cm, "height", c.height, 0.001, kMaxSize);
      c.inset = ParseRange(cm, "inset", c.inset, 0.001, kMaxSize);
    }
    if (auto s = m.Get("handle")) {
      const Map hm(*s, {"p", "types", "height", "offset", "length"});
      HandleSample& h = f.handle;
      h.p = Probability(hm, "p", h.p);
      if (auto t = hm.Get("types")) {
        h.types.clear();
        for (int k : Choices(*t, {"pull_bar", "knob", "push_plate"}))
          h.types.push_back(static_cast<HandleType>(k));
      }
      h.height = ParseRange(hm, "height", h.height, 0.01, kMaxSize);
      h.offset = ParseRange(hm, "offset", h.offset, -1.0, 1.0);
      h.length = ParseRange(hm, "length", h.length, 0.01, kMaxSize);
    }
  }

  // a fitting's depth: the glass must end inside it, however thick the drawn pane
  Range ParseDepth(const Map& m, Range fallback, const GlassSpec& g) {
    const Range depth = ParseRange(m, "depth", fallback, 0.001, 5.0);
    if (depth.min > g.pane_thickness.max) return depth;
    std::ostringstream what;
    what << "min must exceed the largest pane thickness (glass.pane.thickness max "
         << g.pane_thickness.max << " m)";
    if (auto d = m.Get("depth")) d->Fail(what.str());
    std::ostringstream at_default;
    at_default << "depth (default min " << depth.min << "): " << what.str();
    m.value().FailWithoutValue(at_default.str());
  }

  // a shape's own `distance` range, else the glass section's
  void ShapeDistance(const Map& m, GlassShape shape, GlassSpec& g) {
    if (m.Has("distance"))
      g.shape_distance[static_cast<int>(shape)] =
          ParseRange(m, "distance", g.distance, 0.05, 100.0);
  }

  // `shapes: [pane, box]` (equal weights) or `shapes: {pane: 2, box: 1}`
  void ParseWeights(const Value& v, GlassSpec& g) {
    g.shapes.clear();
    g.weights.clear();
    if (v.IsMap()) {
      const Map m(v, {"pane", "box", "cylinder", "bottle", "vase", "door", "spill"});
      for (std::size_t i = 0; i < kGlassShapeNames.size(); ++i)
        if (auto w = m.Get(kGlassShapeNames[i])) {
          const double weight = w->NonNegative();
          if (weight > 0) {
            g.shapes.push_back(static_cast<GlassShape>(i));
            g.weights.push_back(weight);
          }
        }
      if (g.shapes.empty()) v.Fail("empty list: give at least one shape a weight > 0");
      return;
    }
    for (int k : Choices(v, kGlassShapeNames)) {
      g.shapes.push_back(static_cast<GlassShape>(k));
      g.weights.push_back(1.0);
    }
  }

  std::vector<MeshChoice> ParseMeshes(const Map& m) {
    const Value files = m.Required("mesh");
    std::vector<Value> items;
    if (files.IsScalar()) {
      items.push_back(files);
    } else {
      items = files.Items();
      if (items.empty()) files.Fail("empty list: name at least one mesh file");
    }
    std::vector<MeshChoice> meshes;
    for (const Value& item : items) {
      MeshChoice c;
      c.path = ResolvePath(base_dir_, item.String());
      try {
        c.mesh = std::make_shared<const Mesh>(LoadMesh(c.path, Eigen::Vector3d::Ones()));
      } catch (const Error& e) {
        item.FailWithoutValue(e.what());
      }
      for (const Eigen::Vector3f& p : c.mesh->positions) c.bounds.extend(p);
      meshes.push_back(std::move(c));
    }
    return meshes;
  }

  // a mesh family among the shapes needs its files
  void CheckMeshes(const Map& m, const GlassSpec& g) {
    for (GlassShape s : g.shapes) {
      const bool missing = (s == GlassShape::kBottle && g.bottle_meshes.empty()) ||
                           (s == GlassShape::kVase && g.vase_meshes.empty()) ||
                           (s == GlassShape::kSpill && g.spill_meshes.empty());
      if (missing) {
        const std::string name = ToString(s);
        const auto glass = m.Get("glass");
        glass->FailWithoutValue("shape '" + name + "' needs its mesh files: glass." + name +
                                ".mesh: FILE or [FILE, ...]");
      }
    }
  }

  DistractorSpec ParseDistractors(const Value& v) {
    const Map m(v, {"count", "shapes", "size", "distance", "lateral", "surface"});
    DistractorSpec d;
    d.count = ParseIntRange(m, "count", d.count, 0, 32);
    if (auto s = m.Get("shapes")) {
      d.shapes.clear();
      for (int k : Choices(*s, kDistractorNames))
        d.shapes.push_back(static_cast<DistractorShape>(k));
    }
    d.size = ParseRange(m, "size", d.size, 0.01, 10.0);
    d.distance = ParseRange(m, "distance", d.distance, 0.05, 100.0);
    d.lateral = ParseRange(m, "lateral", d.lateral, -5.0, 5.0);
    d.surface.textures = {TextureKind::kNone, TextureKind::kStripes};
    d.surface.color_a = {{0.1f, 0.1f, 0.1f}, {0.9f, 0.9f, 0.9f}};
    d.surface.color_b = {{0.1f, 0.1f, 0.1f}, {0.9f, 0.9f, 0.9f}};
    d.surface.tint = {{0.3f, 0.3f, 0.3f}, {1.0f, 1.0f, 1.0f}};
    d.surface.specular = {0.0, 0.7};
    if (auto s = m.Get("surface")) d.surface = ParseSurface(*s, d.surface);
    return d;
  }

  LightSpec ParseLights(const Value& v) {
    const Map m(v, {"directional", "point", "azimuth", "elevation", "point_ahead", "point_side",
                    "point_height", "color", "intensity", "lamp_radius", "ambient", "sky"});
    LightSpec l;
    l.directional = ParseIntRange(m, "directional", l.directional, 0, 8);
    l.point = ParseIntRange(m, "point", l.point, 0, 8);
    if (l.directional.max + l.point.max > 8)
      m.value().FailWithoutValue("directional.max + point.max must be <= 8 (the renderer's limit)");
    l.azimuth = ParseRange(m, "azimuth", l.azimuth, -360.0, 360.0);
    l.elevation = ParseRange(m, "elevation", l.elevation, 1.0, 90.0);
    l.point_ahead = ParseRange(m, "point_ahead", l.point_ahead, -50.0, 50.0);
    l.point_side = ParseRange(m, "point_side", l.point_side, -50.0, 50.0);
    l.point_height = ParseRange(m, "point_height", l.point_height, 0.05, 50.0);
    l.color = ParseColorRange(m, "color", l.color);
    l.intensity = ParseRange(m, "intensity", l.intensity, 0.0, 10.0);
    l.lamp_radius = ParseRange(m, "lamp_radius", l.lamp_radius, 0.0, 1.0);
    l.ambient = ParseRange(m, "ambient", l.ambient, 0.0, 1.0);
    l.sky = ParseColorRange(m, "sky", l.sky);
    return l;
  }

  void ParseCamera(const Value& v, CameraSampleSpec& c) {
    const Map m(v, {"height", "pitch", "hfov", "path", "lateral", "yaw"});
    c.height_m = ParseRange(m, "height", c.height_m, 0.02, 5.0);
    c.pitch = ParseRange(m, "pitch", c.pitch, -89.0, 89.0);
    c.hfov = ParseRange(m, "hfov", c.hfov, 1.0, 170.0);
    c.path = ParseRange(m, "path", c.path, 0.0, 1.0);
    c.lateral = ParseRange(m, "lateral", c.lateral, -10.0, 10.0);
    c.yaw = ParseRange(m, "yaw", c.yaw, -180.0, 180.0);
  }

  SensorSpec ParseSensor(const Value& v) {
    const Map m(v, {"noise", "blur", "vignetting", "p_jpeg", "jpeg_quality"});
    SensorSpec s;
    s.noise = ParseRange(m, "noise", s.noise, 0.0, 50.0);
    s.blur = ParseRange(m, "blur", s.blur, 0.0, 10.0);
    s.vignetting = ParseRange(m, "vignetting", s.vignetting, 0.0, 0.9);
    s.p_jpeg = Probability(m, "p_jpeg", s.p_jpeg);
    s.jpeg_quality = ParseIntRange(m, "jpeg_quality", s.jpeg_quality, 1, 100);
    return s;
  }

  std::string base_dir_;
};

// ---------------------------------------------------------------------------------------------
// sampling

template <typename T>
const T& Pick(const std::vector<T>& items, std::mt19937_64& engine) {
  GLASSBOT_CHECK(!items.empty());
  return items[std::uniform_int_distribution<std::size_t>(0, items.size() - 1)(engine)];
}

nlohmann::json Json(const Eigen::Vector3f& v) { return {v.x(), v.y(), v.z()}; }
nlohmann::json Json(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// a copy of the mesh scaled per axis (normals by the inverse scale, renormalised)
std::shared_ptr<const Mesh> Scaled(const Mesh& mesh, const Eigen::Vector3f& s) {
  auto out = std::make_shared<Mesh>(mesh);
  for (auto& p : out->positions) p = p.cwiseProduct(s);
  for (auto& n : out->normals) n = n.cwiseQuotient(s).normalized();
  return out;
}

class Sampler {
 public:
  Sampler(const DatagenSpec& spec, std::uint64_t seed, int index)
      : spec_(spec),
        seed_(seed),
        engine_(SampleEngine(seed, static_cast<std::uint64_t>(index))),
        look_(SampleEngine(seed ^ Fnv1a("look"), static_cast<std::uint64_t>(index))),
        // a stream of its own: a spec with fittings draws everything else as one without
        fittings_engine_(SampleEngine(seed ^ Fnv1a("datagen fittings"),
                                      static_cast<std::uint64_t>(index))) {
    sample_.index = index;
    char name[16];
    std::snprintf(name, sizeof(name), "%06d", index);
    sample_.name = name;
  }

  DatagenSample Run() {
    // base layout
    std::vector<double> weights;
    for (const BaseScene& b : spec_.bases) weights.push_back(b.weight);
    const int base_index = std::discrete_distribution<int>(weights.begin(), weights.end())(engine_);
    base_ = &spec_.bases[base_index];
    Scene& scene = sample_.scene;
    scene = base_->scene;
    meta_["index"] = sample_.index;
    meta_["name"] = sample_.name;
    meta_["seed"] = seed_;
    meta_["base"] = base_->scene.name;
    meta_["width"] = spec_.camera.width;
    meta_["height"] = spec_.camera.height;

    SampleCamera();
    SampleSurfaces();
    SampleLights();
    SampleGlass();
    SampleDistractors();
    SampleGlassFittings();
    SampleEmptyFrame();
    SampleSensor();
    sample_.meta_json = meta_.dump();
    return std::move(sample_);
  }

 private:
  double Uniform(const Range& r) { return r.Sample(engine_); }

  void SampleCamera() {
    const CameraSampleSpec& c = spec_.camera;
    const Scene& base = base_->scene;
    const Eigen::Vector2d start(base.robot.start.x, base.robot.start.y);
    const Eigen::Vector2d along = base.goal.position - start;
    const double t = Uniform(c.path), lateral = Uniform(c.lateral);
    const double heading = std::atan2(along.y(), along.x());
    const Eigen::Vector2d left(-std::sin(heading), std::cos(heading));
    Eigen::Vector2d xy = start + t * along + lateral * left;
    const Eigen::AlignedBox2d inside(base_->floor_bounds.min().array() + 0.2,
                                     base_->floor_bounds.max().array() - 0.2);
    if (!inside.isEmpty()) xy = xy.cwiseMax(inside.min()).cwiseMin(inside.max());
    yaw_ = heading + Uniform(c.yaw) * kDegToRad;
    CameraSpec camera;
    camera.width = c.width;
    camera.height = c.height;
    camera.hfov_deg = Uniform(c.hfov);
    camera.mount_x = 0.0;
    camera.mount_height = Uniform(c.height_m);
    camera.mount_pitch_deg = Uniform(c.pitch);
    sample_.scene.robot.camera = camera;
    sample_.scene.robot.start = {xy.x(), xy.y(), yaw_};
    sample_.X_WC = Scene::RobotPose({xy.x(), xy.y(), yaw_}) * camera.X_RC();
    sample_.width = c.width;
    sample_.height = c.height;
    sample_.hfov_deg = camera.hfov_deg;
    eye_ = xy;
    half_tan_ = std::tan(camera.hfov_deg * kDegToRad / 2.0);
    meta_["camera"] = {{"x", xy.x()},
                       {"y", xy.y()},
                       {"yaw_deg", yaw_ / kDegToRad},
                       {"path", t},
                       {"lateral", lateral},
                       {"height", camera.mount_height},
                       {"pitch_deg", camera.mount_pitch_deg},
                       {"hfov_deg", camera.hfov_deg}};
  }

  // A material for a surface: one of the spec's texture variants, with this view's tint, scale
  // and shine. `what` names the surface in the texture seeds and the meta.
  Material SurfaceMaterial(const SurfaceSpec& s, const std::string& what, nlohmann::json& meta) {
    return SurfaceMaterial(s, what, meta, engine_);
  }
  // the same, drawn from `engine`
  Material SurfaceMaterial(const SurfaceSpec& s, const std::string& what, nlohmann::json& meta,
                           std::mt19937_64& engine) {
    const TextureKind kind = Pick(s.textures, engine);
    const int variant = std::uniform_int_distribution<int>(0, s.variants - 1)(engine);
    Material m;
    m.name = "datagen_" + what + std::to_string(sample_.scene.materials.size());
    m.opaque.color = s.tint.Sample(engine);
    m.opaque.specular = static_cast<float>(s.specular.Sample(engine));
    m.opaque.shininess = static_cast<float>(s.shininess.Sample(engine));
    m.opaque.texture.kind = kind;
    m.opaque.texture.scale_m = s.scale.Sample(engine);
    // the variant's pattern and colours come from their own stream of (seed, surface, kind,
    // variant), the same in every image
    std::mt19937_64 variant_engine(
        SplitMix64(seed_ ^ Fnv1a(what + "/" + ToString(kind) + "/" + std::to_string(variant))));
    m.opaque.texture.seed = variant_engine() % 100000;
    m.opaque.texture.color_a = s.color_a.Sample(variant_engine);
    m.opaque.texture.color_b = s.color_b.Sample(variant_engine);
    if (kind == TextureKind::kNone) {
      m.opaque.color = m.opaque.color.cwiseProduct(m.opaque.texture.color_a);
      m.opaque.texture = Texture{};
    }
    // the look of the surfaces of a view comes from look_; fittings keep to their own engine
    std::mt19937_64& look = &engine == &engine_ ? look_ : engine;
    if (Chance(s.p_glossy, look))
      m.opaque.reflectivity = static_cast<float>(s.reflectivity.Sample(look));
    meta = {{"texture", ToString(kind)},
            {"variant", variant},
            {"scale", m.opaque.texture.scale_m},
            {"tint", Json(m.opaque.color)},
            {"specular", m.opaque.specular},
            {"reflectivity", m.opaque.reflectivity}};
    return m;
  }

  int AddMaterial(Material m) {
    sample_.scene.materials.push_back(std::move(m));
    return static_cast<int>(sample_.scene.materials.size()) - 1;
  }

  // Frost, dirt and safety markings of one glass material, from the look engine.
  void SampleMarksAndDirt(const GlassMaterialSpec& spec, GlassMaterial& m, nlohmann::json& meta) {
    if (Chance(spec.p_frosted, look_))
      m.scatter_deg = static_cast<float>(spec.scatter.Sample(look_));
    if (Chance(spec.p_dirty, look_)) {
      m.dirt.dust = static_cast<float>(spec.dust.Sample(look_));
      m.dirt.fingerprints = static_cast<float>(spec.fingerprints.Sample(look_));
      m.dirt.seed = look_() % 100000;
    }
    if (Chance(spec.p_marked, look_)) {
      Manifestation& mark = m.manifestation;
      mark.kind = Chance(0.5, look_) ? Manifestation::Kind::kBand : Manifestation::Kind::kDots;
      const double low = spec.mark_height.Sample(look_);
      mark.heights_m = {low};
      if (Chance(0.5, look_)) mark.heights_m.push_back(low + Range{0.4, 0.6}.Sample(look_));
      mark.band_m = spec.mark_band.Sample(look_);
      mark.dot_pitch_m = mark.band_m * Range{1.3, 2.5}.Sample(look_);
      // frosted-looking vinyl mostly, sometimes a colour
      const float grey = static_cast<float>(Range{0.75, 0.95}.Sample(look_));
      const Eigen::Vector3f colour = ColorRange{{0.05f, 0.05f, 0.05f}, {0.9f, 0.9f, 0.9f}}.Sample(look_);
      mark.color = Chance(0.7, look_) ? Eigen::Vector3f::Constant(grey) : colour;
      mark.opacity = static_cast<float>(Range{0.5, 0.95}.Sample(look_));
    }
    meta["scatter"] = m.scatter_deg;
    meta["dust"] = m.dirt.dust;
    meta["fingerprints"] = m.dirt.fingerprints;
    meta["marking"] = m.manifestation.kind == Manifestation::Kind::kNone   ? "none"
                      : m.manifestation.kind == Manifestation::Kind::kBand ? "band"
                                                                           : "dots";
  }

  void SampleSurfaces() {
    Scene& scene = sample_.scene;
    nlohmann::json floor_meta, wall_meta;
    const int floor = AddMaterial(SurfaceMaterial(spec_.floor, "floor", floor_meta));
    const int wall = AddMaterial(SurfaceMaterial(spec_.walls, "wall", wall_meta));
    for (Object& o : scene.objects) {
      // a base's kept door frame keeps its own finish
      if (o.role != Role::kStructure || o.fitting != Fitting::kNone) continue;
      o.material = o.name == base_->floor ? floor : wall;
    }
    meta_["floor"] = floor_meta;
    meta_["walls"] = wall_meta;
    meta_["floor_texture"] = floor_meta["texture"];
    meta_["wall_texture"] = wall_meta["texture"];
  }

  void SampleLights() {
    const LightSpec& l = spec_.lights;
    Scene& scene = sample_.scene;
    scene.lights.clear();
    const int directional = l.directional.Sample(engine_);
    const int point = l.point.Sample(engine_);
    nlohmann::json lights = nlohmann::json::array();
    // directional lights first: scenes with the same counts share the renderer's programs
    for (int i = 0; i < directional; ++i) {
      Light light;
      light.type = Light::Type::kDirectional;
      const double azimuth = Uniform(l.azimuth) * kDegToRad;
      const double elevation = Uniform(l.elevation) * kDegToRad;
      light.direction =
          Eigen::Vector3d(std::cos(elevation) * std::cos(azimuth),
                          std::cos(elevation) * std::sin(azimuth), -std::sin(elevation));
      light.color = l.color.Sample(engine_);
      light.intensity = static_cast<float>(Uniform(l.intensity));
      lights.push_back({{"type", "directional"},
                        {"direction", Json(light.direction)},
                        {"color", Json(light.color)},
                        {"intensity", light.intensity}});
      scene.lights.push_back(light);
    }
    const Eigen::Vector2d forward(std::cos(yaw_), std::sin(yaw_)), left(-forward.y(), forward.x());
    for (int i = 0; i < point; ++i) {
      Light light;
      light.type = Light::Type::kPoint;
      const Eigen::Vector2d xy =
          eye_ + Uniform(l.point_ahead) * forward + Uniform(l.point_side) * left;
      light.position = Eigen::Vector3d(xy.x(), xy.y(), Uniform(l.point_height));
      light.color = l.color.Sample(engine_);
      light.intensity = static_cast<float>(Uniform(l.intensity));
      light.radius_m = l.lamp_radius.Sample(look_);
      lights.push_back({{"type", "point"},
                        {"position", Json(light.position)},
                        {"color", Json(light.color)},
                        {"intensity", light.intensity},
                        {"radius", light.radius_m}});
      scene.lights.push_back(light);
    }
    const float ambient = static_cast<float>(Uniform(l.ambient));
    scene.ambient = Eigen::Vector3f::Constant(ambient);
    scene.sky = l.sky.Sample(engine_);
    meta_["lights"] = lights;
    meta_["ambient"] = ambient;
    meta_["sky"] = Json(scene.sky);
  }

  // A floor position in view: `distance` ahead, `lateral` share of the half view width to the
  // side, kept inside the floor and (when it can be) off the objects placed before.
  Eigen::Vector2d Place(const Range& distance, const Range& lateral, double radius) {
    return Place(distance, lateral, radius, engine_);
  }
  // the same, drawn from `engine`
  Eigen::Vector2d Place(const Range& distance, const Range& lateral, double radius,
                        std::mt19937_64& engine) {
    const Eigen::Vector2d forward(std::cos(yaw_), std::sin(yaw_)), left(-forward.y(), forward.x());
    const Eigen::AlignedBox2d& floor = base_->floor_bounds;
    const double margin = radius + kWallMargin_m;
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    for (int attempt = 0; attempt < kMaxPlacementTries; ++attempt) {
      const double d = distance.Sample(engine);
      xy = eye_ + d * forward + lateral.Sample(engine) * d * half_tan_ * left;
      for (int a = 0; a < 2; ++a)
        xy[a] = floor.max()[a] - floor.min()[a] > 2 * margin
                    ? std::clamp(xy[a], floor.min()[a] + margin, floor.max()[a] - margin)
                    : floor.center()[a];
      const bool free = std::none_of(placed_.begin(), placed_.end(), [&](const auto& p) {
        return (p.first - xy).norm() < p.second + radius;
      });
      if (free) break;
    }
    placed_.emplace_back(xy, radius);
    return xy;
  }

  Object NewObject(const std::string& name, Shape shape, std::shared_ptr<const Mesh> mesh,
                   int material) {
    Object o;
    o.name = name;
    o.shape = shape;
    o.mesh = std::move(mesh);
    o.material = material;
    o.physics = Physics::kNone;
    return o;
  }

  int AddObject(Object o) {
    sample_.scene.objects.push_back(std::move(o));
    return static_cast<int>(sample_.scene.objects.size()) - 1;
  }

  void SampleGlass() {
    const GlassSpec& g = spec_.glass;
    nlohmann::json glass = nlohmann::json::array();
    const bool none = Chance(g.p_none, engine_);
    const int count = none ? 0 : g.count.Sample(engine_);
    std::discrete_distribution<int> shape_of(g.weights.begin(), g.weights.end());
    for (int i = 0; i < count; ++i) {
      const GlassShape shape = g.shapes[shape_of(engine_)];
      nlohmann::json meta;
      meta["shape"] = ToString(shape);
      Material material;
      material.name = "datagen_glass" + std::to_string(i);
      material.transparent = true;
      GlassMaterial& m = material.glass;
      m.tint = g.material.tint.Sample(engine_);
      m.opacity = static_cast<float>(Uniform(g.material.opacity));
      m.ior = static_cast<float>(Uniform(g.material.ior));
      m.refraction_px = static_cast<float>(Uniform(g.material.refraction));
      m.blur_px = static_cast<float>(Uniform(g.material.blur));
      m.specular = static_cast<float>(Uniform(g.material.specular));
      m.shininess = static_cast<float>(Uniform(g.material.shininess));
      meta["material"] = {
          {"tint", Json(m.tint)},          {"opacity", m.opacity}, {"ior", m.ior},
          {"refraction", m.refraction_px}, {"blur", m.blur_px},    {"specular", m.specular},
          {"shininess", m.shininess}};
      SampleMarksAndDirt(g.material, m, meta["material"]);
      const int mat = AddMaterial(material);
      const double turn = Uniform(g.yaw) * kDegToRad;
      const std::string name = "glass" + std::to_string(i);
      Object o;
      switch (shape) {
        case GlassShape::kPane:
        case GlassShape::kDoor: {
          const bool door = shape == GlassShape::kDoor;
          const double width = Uniform(door ? g.door_width : g.pane_width);
          const double height = Uniform(door ? g.door_height : g.pane_height);
          const double thickness = Uniform(g.pane_thickness);
          const double lift = door ? 0.01 : Uniform(g.pane_lift);
          const double frame = door ? Uniform(g.door_frame) : 0.0;
          const Eigen::Vector2d xy = Place(g.DistanceOf(shape), g.lateral, width / 2 + frame);
          const Eigen::Vector3d size(thickness, width, height);
          o = NewObject(name, Shape::kPane, std::make_shared<const Mesh>(MakeBox(size)), mat);
          o.size = size;
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), lift + height / 2);
          o.pose.yaw = yaw_ + turn;
          meta["size"] = Json(size);
          meta["lift"] = lift;
          if (door) {
            meta["frame"] = frame;
            door_frames_.push_back({sample_.glass_objects.size(), frame,
                                    g.door_frame_color.Sample(engine_)});
          }
          break;
        }
        case GlassShape::kBox: {
          const Eigen::Vector3d size(Uniform(g.box_x), Uniform(g.box_y), Uniform(g.box_z));
          const Eigen::Vector2d xy =
              Place(g.DistanceOf(shape), g.lateral, size.head<2>().norm() / 2);
          o = NewObject(name, Shape::kBox, std::make_shared<const Mesh>(MakeBox(size)), mat);
          o.size = size;
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), size.z() / 2);
          o.pose.yaw = yaw_ + turn;
          meta["size"] = Json(size);
          break;
        }
        case GlassShape::kCylinder: {
          const double r = Uniform(g.cylinder_radius), h = Uniform(g.cylinder_height);
          const Eigen::Vector2d xy = Place(g.DistanceOf(shape), g.lateral, r);
          o = NewObject(name, Shape::kCylinder, std::make_shared<const Mesh>(MakeCylinder(r, h)),
                        mat);
          o.size = Eigen::Vector3d(r, r, h);
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
          meta["size"] = Json(o.size);
          break;
        }
        case GlassShape::kBottle:
        case GlassShape::kVase: {
          const bool bottle = shape == GlassShape::kBottle;
          const MeshChoice& choice = Pick(bottle ? g.bottle_meshes : g.vase_meshes, engine_);
          const float s = static_cast<float>(Uniform(bottle ? g.bottle_scale : g.vase_scale));
          const bool lying = bottle && Chance(g.bottle_lying, engine_);
          const Eigen::Vector3f extent = choice.bounds.sizes() * s;
          const double radius = (lying ? extent.z() : extent.head<2>().maxCoeff()) / 2;
          const Eigen::Vector2d xy = Place(g.DistanceOf(shape), g.lateral, radius);
          o = NewObject(name, Shape::kMesh, Scaled(*choice.mesh, Eigen::Vector3f::Constant(s)),
                        mat);
          o.mesh_file = choice.path;
          o.scale = Eigen::Vector3d::Constant(s);
          o.size = extent.cast<double>();
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
          o.pose.yaw = yaw_ + turn;
          if (lying) {
            // on its side: roll 90 deg turns the axis to -y; it rests on its widest radius
            o.pose.roll = std::numbers::pi / 2;
            o.pose.xyz.z() = extent.x() / 2 - choice.bounds.center().x() * s;
          }
          meta["mesh"] = std::filesystem::path(choice.path).filename().string();
          meta["scale"] = s;
          meta["lying"] = lying;
          break;
        }
        case GlassShape::kSpill: {
          const MeshChoice& choice = Pick(g.spill_meshes, engine_);
          const Eigen::Vector3f extent = choice.bounds.sizes();
          const Eigen::Vector3f s(static_cast<float>(Uniform(g.spill_length) / extent.x()),
                                  static_cast<float>(Uniform(g.spill_width) / extent.y()), 1.0f);
          const Eigen::Vector2d xy = Place(g.DistanceOf(shape), g.lateral,
                                           extent.head<2>().cwiseProduct(s.head<2>()).norm() / 2);
          o = NewObject(name, Shape::kMesh, Scaled(*choice.mesh, s), mat);
          o.mesh_file = choice.path;
          o.scale = s.cast<double>();
          o.size = extent.cwiseProduct(s).cast<double>();
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
          o.pose.yaw = yaw_ + turn;
          meta["mesh"] = std::filesystem::path(choice.path).filename().string();
          meta["size"] = Json(o.size);
          break;
        }
      }
      meta["xyz"] = Json(o.pose.xyz);
      meta["yaw_deg"] = o.pose.yaw / kDegToRad;
      sample_.glass_objects.push_back(AddObject(std::move(o)));
      sample_.glass_shapes.push_back(shape);
      glass.push_back(meta);
    }
    meta_["glass"] = glass;
  }

  // a door frame's finish: plain metal of the sampled colour
  int DoorFrameMaterial(const Eigen::Vector3f& color) {
    Material m;
    m.name = "datagen_door_frame" + std::to_string(sample_.scene.materials.size());
    m.opaque.color = color;
    m.opaque.specular = 0.5f;
    m.opaque.shininess = 60.0f;
    return AddMaterial(m);
  }

  // a door's frame: head and jambs to the floor, as deep as twice its face width (>= 4 cm)
  static FrameSpec DoorFrame(double face_width, int material) {
    FrameSpec frame;
    frame.face_width = face_width;
    frame.depth = std::max(0.04, 2 * face_width);
    frame.sill = false;
    frame.to_floor = true;
    frame.material = material;
    return frame;
  }

  // the parts of `pane`'s fittings, added after everything else
  void AddFittingObjects(const Object& pane, bool empty_frame) {
    for (Object& part : MakeFittings(pane)) {
      if (empty_frame) part.fitted_to.clear();
      AddObject(std::move(part));
    }
  }

  // What holds the placed panes and doors, from the fittings engine. Their objects come after the
  // distractors, so every object drawn before keeps its index.
  void SampleGlassFittings() {
    const GlassSpec& g = spec_.glass;
    for (std::size_t k = 0; k < sample_.glass_objects.size(); ++k) {
      const GlassShape shape = sample_.glass_shapes[k];
      if (shape != GlassShape::kPane && shape != GlassShape::kDoor) continue;
      Object pane = sample_.scene.objects[sample_.glass_objects[k]];
      const auto door = std::find_if(door_frames_.begin(), door_frames_.end(),
                                     [&](const DoorFrameDraw& d) { return d.glass == k; });
      if (door != door_frames_.end())
        pane.fittings.frame = DoorFrame(door->face_width, DoorFrameMaterial(door->color));
      nlohmann::json material_meta;
      const Material finish =
          SurfaceMaterial(g.fittings.material, "fitting", material_meta, fittings_engine_);
      const int material = static_cast<int>(sample_.scene.materials.size());
      const bool is_door = door != door_frames_.end();
      nlohmann::json meta = SampleFittings(g.fittings, is_door, material, fittings_engine_, pane);
      const Fittings& f = pane.fittings;
      // the finish is added when a fitting of its own uses it (a door's frame has another)
      if (f.mullions || f.transoms || f.floor_channel || f.clamps || f.handle ||
          (f.frame && !is_door)) {
        AddMaterial(finish);
        meta["material"] = material_meta;
      }
      meta_["glass"][k]["fittings"] = meta;
      sample_.scene.objects[sample_.glass_objects[k]].fittings = pane.fittings;
      AddFittingObjects(pane, false);
    }
  }

  // A view without glass may get an empty frame, of a pane or a door as the spec draws them,
  // standing where one would.
  void SampleEmptyFrame() {
    const GlassSpec& g = spec_.glass;
    meta_["empty_frame"] = nullptr;
    if (!sample_.glass_objects.empty() || !Chance(g.p_empty_frame, fittings_engine_)) return;
    std::vector<GlassShape> shapes;
    std::vector<double> weights;
    for (std::size_t i = 0; i < g.shapes.size(); ++i)
      if (g.shapes[i] == GlassShape::kPane || g.shapes[i] == GlassShape::kDoor) {
        shapes.push_back(g.shapes[i]);
        weights.push_back(g.weights[i]);
      }
    if (shapes.empty()) return;
    std::mt19937_64& e = fittings_engine_;
    const GlassShape shape = shapes[std::discrete_distribution<int>(weights.begin(),
                                                                    weights.end())(e)];
    const bool door = shape == GlassShape::kDoor;
    Object pane;
    pane.name = "empty_frame";
    pane.shape = Shape::kPane;
    pane.size = Eigen::Vector3d(g.pane_thickness.Sample(e),
                                (door ? g.door_width : g.pane_width).Sample(e),
                                (door ? g.door_height : g.pane_height).Sample(e));
    const double lift = door ? 0.01 : g.pane_lift.Sample(e);
    nlohmann::json material_meta;
    if (door) {
      const double face_width = g.door_frame.Sample(e);
      pane.fittings.frame = DoorFrame(face_width, DoorFrameMaterial(g.door_frame_color.Sample(e)));
    } else {
      const int material = AddMaterial(
          SurfaceMaterial(g.fittings.material, "fitting", material_meta, e));
      pane.fittings.frame = SampleFrame(g.fittings, lift, material, e);
    }
    const double width = pane.size.y() + 2 * pane.fittings.frame->face_width;
    const Eigen::Vector2d xy = Place(g.DistanceOf(shape), g.lateral, width / 2, e);
    pane.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), lift + pane.size.z() / 2);
    pane.pose.yaw = yaw_ + g.yaw.Sample(e) * kDegToRad;
    AddFittingObjects(pane, true);
    meta_["empty_frame"] = {{"shape", ToString(shape)},
                            {"size", Json(pane.size)},
                            {"xyz", Json(pane.pose.xyz)},
                            {"yaw_deg", pane.pose.yaw / kDegToRad},
                            {"fittings", FittingsJson(pane.fittings)}};
  }

  void SampleDistractors() {
    const DistractorSpec& d = spec_.distractors;
    nlohmann::json distractors = nlohmann::json::array();
    const int count = d.count.Sample(engine_);
    for (int i = 0; i < count; ++i) {
      const DistractorShape shape = Pick(d.shapes, engine_);
      nlohmann::json meta;
      meta["shape"] = kDistractorNames[static_cast<int>(shape)];
      const int mat = AddMaterial(SurfaceMaterial(d.surface, "distractor", meta["surface"]));
      const double a = Uniform(d.size), b = Uniform(d.size), c = Uniform(d.size);
      const std::string name = "distractor" + std::to_string(i);
      Object o;
      Eigen::Vector2d xy;
      switch (shape) {
        case DistractorShape::kBox: {
          const Eigen::Vector3d size(a, b, c);
          xy = Place(d.distance, d.lateral, size.head<2>().norm() / 2);
          o = NewObject(name, Shape::kBox, std::make_shared<const Mesh>(MakeBox(size)), mat);
          o.size = size;
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), c / 2);
          o.pose.yaw = Uniform(Range{-180.0, 180.0}) * kDegToRad;
          break;
        }
        case DistractorShape::kCylinder: {
          xy = Place(d.distance, d.lateral, a / 2);
          o = NewObject(name, Shape::kCylinder,
                        std::make_shared<const Mesh>(MakeCylinder(a / 2, c)), mat);
          o.size = Eigen::Vector3d(a / 2, a / 2, c);
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), 0.0);
          break;
        }
        case DistractorShape::kSphere: {
          xy = Place(d.distance, d.lateral, a / 2);
          o = NewObject(name, Shape::kSphere, std::make_shared<const Mesh>(MakeSphere(a / 2)), mat);
          o.size = Eigen::Vector3d::Constant(a / 2);
          o.pose.xyz = Eigen::Vector3d(xy.x(), xy.y(), a / 2);
          break;
        }
      }
      meta["size"] = Json(o.size);
      meta["xyz"] = Json(o.pose.xyz);
      AddObject(std::move(o));
      distractors.push_back(meta);
    }
    meta_["distractors"] = distractors;
  }

  void SampleSensor() {
    const SensorSpec& s = spec_.sensor;
    SensorSample& out = sample_.sensor;
    out.noise_sigma = Uniform(s.noise);
    out.blur_sigma_px = Uniform(s.blur);
    out.vignetting = Uniform(s.vignetting);
    out.jpeg_quality = Chance(s.p_jpeg, engine_) ? s.jpeg_quality.Sample(engine_) : 0;
    sample_.noise_seed = engine_();
    meta_["sensor"] = {{"noise", out.noise_sigma},
                       {"blur", out.blur_sigma_px},
                       {"vignetting", out.vignetting},
                       {"jpeg_quality", out.jpeg_quality}};
  }

  // a door's frame as drawn (from engine_, where the door is drawn), built with the fittings
  struct DoorFrameDraw {
    std::size_t glass;  // index into sample_.glass_objects
    double face_width;
    Eigen::Vector3f color;
  };

  const DatagenSpec& spec_;
  std::uint64_t seed_;
  std::mt19937_64 engine_;
  // what makes glass look real (reflections of polished floors, lamps, markings, dirt, frost)
  // comes from an engine of its own, so adding it left every other draw of a sample unchanged
  std::mt19937_64 look_;
  std::mt19937_64 fittings_engine_;  // fittings and empty frames only (see SampleGlassFittings)
  std::vector<DoorFrameDraw> door_frames_;
  DatagenSample sample_;
  nlohmann::json meta_;
  const BaseScene* base_ = nullptr;
  Eigen::Vector2d eye_ = Eigen::Vector2d::Zero();           // camera on the floor
  double yaw_ = 0.0;                                        // camera heading (rad)
  double half_tan_ = 0.5;                                   // tan(hfov / 2)
  std::vector<std::pair<Eigen::Vector2d, double>> placed_;  // footprint centres and radii
};

}  // namespace
}  // namespace internal

double Range::Sample(std::mt19937_64& engine) const {
  if (min == max) return min;
  return std::uniform_real_distribution<double>(min, max)(engine);
}

int IntRange::Sample(std::mt19937_64& engine) const {
  return std::uniform_int_distribution<int>(min, max)(engine);
}

Eigen::Vector3f ColorRange::Sample(std::mt19937_64& engine) const {
  if (linked) {
    const float u = std::uniform_real_distribution<float>(0.0f, 1.0f)(engine);
    return min + u * (max - min);
  }
  Eigen::Vector3f c;
  for (int i = 0; i < 3; ++i)
    c[i] =
        min[i] == max[i] ? min[i] : std::uniform_real_distribution<float>(min[i], max[i])(engine);
  return c;
}

namespace {
constexpr EnumNames<GlassShape, 7> kGlassShapes{{{GlassShape::kPane, "pane"},
                                                 {GlassShape::kBox, "box"},
                                                 {GlassShape::kCylinder, "cylinder"},
                                                 {GlassShape::kBottle, "bottle"},
                                                 {GlassShape::kVase, "vase"},
                                                 {GlassShape::kDoor, "door"},
                                                 {GlassShape::kSpill, "spill"}}};
}  // namespace

std::string ToString(GlassShape shape) { return EnumName(kGlassShapes, shape); }
GlassShape GlassShapeFromString(const std::string& text) {
  return EnumFromName(kGlassShapes, text, "glass shape");
}

DatagenSpec ParseDatagenSpec(const std::string& yaml_text, const std::string& source_name,
                             const std::string& base_dir) {
  DatagenSpec spec = internal::SpecParser(base_dir).Parse(yaml::ParseYaml(yaml_text, &source_name));
  spec.source = source_name;
  spec.text_hash = Fnv1a(yaml_text);
  return spec;
}

DatagenSpec LoadDatagenSpec(const std::string& path) {
  const std::string text = ReadFile(path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return ParseDatagenSpec(text, path, parent.empty() ? "." : parent.string());
}

std::mt19937_64 SampleEngine(std::uint64_t seed, std::uint64_t index) {
  // two rounds: neighbouring (seed, index) pairs get unrelated streams
  return std::mt19937_64(internal::SplitMix64(internal::SplitMix64(seed) ^ index));
}

DatagenSample SampleDatagen(const DatagenSpec& spec, std::uint64_t seed, int index) {
  if (index < 0) throw Error("datagen: sample index " + std::to_string(index) + " is negative");
  return internal::Sampler(spec, seed, index).Run();
}

}  // namespace glassbot::scenes
