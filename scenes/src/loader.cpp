// Scene files: YAML to scenes::Scene. Each section has one parse function that validates
// every key it reads; shorthand sections (floor, walls, room) expand into structure objects.
#include "glassbot/scenes/loader.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "glassbot/angles.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/scenes/fittings.hpp"
#include "glassbot/scenes/mesh_io.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "glassbot/scenes/yaml_reader.hpp"
#include "scene_checks.hpp"

namespace glassbot::scenes {
namespace internal {
namespace {

using yaml::Map;
using yaml::PositiveNumbers;
using yaml::ResolvePath;
using yaml::Value;

// defaults of the shorthand sections (m)
constexpr double kWallHeight = 2.5;
constexpr double kWallThickness = 0.1;
constexpr double kFloorThickness = 0.1;
constexpr double kPaneThickness = 0.012;
constexpr int kCylinderSegments = 32;
constexpr int kSphereSegments = 24;

Eigen::Vector2d Vec2(const Value& v) { return v.Numbers(2); }
Eigen::Vector3d Vec3(const Value& v) { return v.Numbers(3); }

class SceneParser {
 public:
  explicit SceneParser(const std::string& base_dir) : base_dir_(base_dir) {}

  Scene Parse(const Value& top) {
    if (!top.node().IsDefined() || top.node().IsNull())
      top.FailWithoutValue("the scene file is empty; expected a mapping with objects, robot, ...");
    const Map map(top, {"description", "materials", "floor", "room", "walls", "objects", "lights",
                        "robot", "goal", "time_limit", "ambient", "sky"});
    Scene scene;
    scene.description = map.String("description", "");
    if (auto v = map.Get("materials"))
      for (const Value& item : v->Items()) scene.materials.push_back(ParseMaterial(item));
    if (auto v = map.Get("floor")) AddObject(scene, ParseFloor(*v));
    if (auto v = map.Get("room")) ParseRoom(*v, scene);
    if (auto v = map.Get("walls")) {
      const std::vector<Value> items = v->Items();
      for (std::size_t i = 0; i < items.size(); ++i) AddObject(scene, ParseWall(items[i], i));
    }
    if (auto v = map.Get("objects"))
      for (const Value& item : v->Items()) {
        AddObject(scene, ParseObject(item));
        AddFittings(item, scene);
      }
    if (auto v = map.Get("lights")) {
      for (const Value& item : v->Items()) scene.lights.push_back(ParseLight(item));
    } else {
      Light light;  // without a lights section the scene is not left dark
      light.direction.normalize();
      scene.lights.push_back(light);
    }
    if (auto v = map.Get("robot")) scene.robot = ParseRobot(*v);
    if (auto v = map.Get("goal")) scene.goal = ParseGoal(*v);
    scene.time_limit_s = map.Positive("time_limit", scene.time_limit_s);
    scene.ambient = map.Color("ambient", scene.ambient);
    scene.sky = map.Color("sky", scene.sky);
    return scene;
  }

 private:
  Material ParseMaterial(const Value& v) {
    const Map m(v, {"name", "type", "color", "texture", "specular", "shininess", "reflectivity",
                    "gloss_blur", "tint", "opacity", "ior", "refraction", "blur", "scatter",
                    "manifestation", "dirt"});
    Material material;
    const Value name = m.Required("name");
    material.name = name.String();
    if (const auto it = material_lines_.find(material.name); it != material_lines_.end())
      name.Fail("duplicate material name (first defined on line " + std::to_string(it->second) +
                ")");
    material_lines_[material.name] = name.mark().line + 1;
    material_index_[material.name] = static_cast<int>(material_index_.size());
    if (auto t = m.Get("type")) material.transparent = t->Choice({"opaque", "glass"}) == 1;

    if (material.transparent) {
      for (const char* key : {"color", "texture", "reflectivity", "gloss_blur"})
        m.Forbid(key,
                 "glass takes tint, opacity, ior, refraction, blur, scatter, specular, shininess, "
                 "manifestation, dirt");
      GlassMaterial& g = material.glass;
      g.tint = m.Color("tint", g.tint);
      g.opacity = float(m.InRange("opacity", 0.0, 1.0, g.opacity));
      if (auto ior = m.Get("ior")) {
        g.ior = float(ior->Number());
        if (g.ior < 1.0f) ior->Fail("index of refraction must be >= 1");
      }
      g.refraction_px = float(m.NonNegative("refraction", g.refraction_px));
      g.blur_px = float(m.NonNegative("blur", g.blur_px));
      g.specular = float(m.InRange("specular", 0.0, 1.0, g.specular));
      g.shininess = float(m.Positive("shininess", g.shininess));
      g.scatter_deg = float(m.InRange("scatter", 0.0, 45.0, g.scatter_deg));
      if (auto v = m.Get("manifestation")) g.manifestation = ParseManifestation(*v);
      if (auto v = m.Get("dirt")) g.dirt = ParseDirt(*v);
    } else {
      for (const char* key :
           {"tint", "opacity", "ior", "refraction", "blur", "scatter", "manifestation", "dirt"})
        m.Forbid(key, "it is a glass property; add 'type: glass' or remove it");
      OpaqueMaterial& o = material.opaque;
      // a texture carries its own colours; `color` then only tints it
      o.color = m.Color("color", m.Has("texture") ? Eigen::Vector3f::Ones() : o.color);
      if (auto t = m.Get("texture")) o.texture = ParseTexture(*t);
      o.specular = float(m.InRange("specular", 0.0, 1.0, o.specular));
      o.shininess = float(m.Positive("shininess", o.shininess));
      o.reflectivity = float(m.InRange("reflectivity", 0.0, 1.0, o.reflectivity));
      o.gloss_blur_px = float(m.InRange("gloss_blur", 0.0, 50.0, o.gloss_blur_px));
    }
    return material;
  }

  // `manifestation: {kind: band | dots, heights: [1.0, 1.5], band, pitch, color, opacity}`
  Manifestation ParseManifestation(const Value& v) {
    const Map m(v, {"kind", "heights", "band", "pitch", "color", "opacity"});
    Manifestation mark;
    mark.kind = m.Required("kind").Choice({"band", "dots"}) == 0 ? Manifestation::Kind::kBand
                                                                 : Manifestation::Kind::kDots;
    if (auto h = m.Get("heights")) {
      const std::vector<Value> items = h->Items();
      if (items.empty() || items.size() > 2) h->Fail("give one or two heights (m above the floor)");
      mark.heights_m.clear();
      for (const Value& item : items) mark.heights_m.push_back(item.InRange(0.0, 10.0));
    }
    mark.band_m = m.Positive("band", mark.band_m);
    if (mark.kind == Manifestation::Kind::kDots)
      mark.dot_pitch_m = m.Positive("pitch", mark.dot_pitch_m);
    else
      m.Forbid("pitch", "only 'kind: dots' has a dot pitch");
    mark.color = m.Color("color", mark.color);
    mark.opacity = float(m.InRange("opacity", 0.0, 1.0, mark.opacity));
    return mark;
  }

  // `dirt: {dust: 0.3, fingerprints: 0.5, scale: 0.6, seed: 4}`
  Dirt ParseDirt(const Value& v) {
    const Map m(v, {"dust", "fingerprints", "scale", "seed"});
    Dirt dirt;
    dirt.dust = float(m.InRange("dust", 0.0, 1.0, dirt.dust));
    dirt.fingerprints = float(m.InRange("fingerprints", 0.0, 1.0, dirt.fingerprints));
    dirt.scale_m = m.Positive("scale", dirt.scale_m);
    if (auto seed = m.Get("seed")) dirt.seed = seed->Uint64();
    return dirt;
  }

  // `texture: brick` or `texture: {kind: brick, scale: 0.25, ...}`
  Texture ParseTexture(const Value& v) {
    static const std::vector<std::string> kKinds = TextureKindNames();
    Texture texture;
    if (v.IsScalar()) {
      texture.kind = TextureKindFromString(kKinds[v.Choice(kKinds)]);
      if (texture.kind == TextureKind::kImage)
        v.Fail("an image texture needs its file: texture: {kind: image, image: FILE}");
      return texture;
    }
    const Map m(v, {"kind", "scale", "color_a", "color_b", "seed", "image"});
    texture.kind = TextureKindFromString(kKinds[m.Required("kind").Choice(kKinds)]);
    texture.scale_m = m.Positive("scale", texture.scale_m);
    texture.color_a = m.Color("color_a", texture.color_a);
    texture.color_b = m.Color("color_b", texture.color_b);
    if (auto seed = m.Get("seed")) texture.seed = seed->Uint64();
    if (texture.kind == TextureKind::kImage) {
      const Value image = m.Required("image");
      texture.image = ResolvePath(base_dir_, image.String());
      std::error_code ec;
      if (!std::filesystem::is_regular_file(texture.image, ec))
        image.Fail("image file not found (looked for " + texture.image + ")");
    } else {
      m.Forbid("image", "only 'kind: image' reads a file");
    }
    return texture;
  }

  int MaterialRef(const Value& v) {
    const std::string name = v.String();
    if (const auto it = material_index_.find(name); it != material_index_.end()) return it->second;
    std::vector<std::string> names;
    for (const auto& [n, i] : material_index_) names.push_back(n);
    const std::string guess = yaml::ClosestMatch(name, names);
    if (names.empty()) v.Fail("unknown material: the scene defines no materials");
    std::string list;
    for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
    v.Fail("unknown material" +
           (guess.empty() ? " (defined: " + list + ")" : " (did you mean '" + guess + "'?)"));
  }

  Pose ParsePose(const Value& v) {
    const Map m(v, {"xyz", "roll", "pitch", "yaw"});
    Pose pose;
    if (auto xyz = m.Get("xyz")) pose.xyz = Vec3(*xyz);
    pose.roll = m.Number("roll", 0.0) * kDegToRad;
    pose.pitch = m.Number("pitch", 0.0) * kDegToRad;
    pose.yaw = m.Number("yaw", 0.0) * kDegToRad;
    return pose;
  }

  Object ParseObject(const Value& v) {
    const Map m(v, {"name", "shape", "size", "width", "height", "thickness", "radius", "segments",
                    "mesh", "scale", "pose", "material", "physics", "mass", "role", "frame",
                    "mullions", "transoms", "floor_channel", "clamps", "handle"});
    Object object;
    const Value name = m.Required("name");
    object.name = ClaimName(name, name.String());
    static const std::vector<std::string> kShapes = {"mesh",   "box",   "cylinder",
                                                     "sphere", "plane", "pane"};
    if (auto s = m.Get("shape"))
      object.shape = ShapeFromString(kShapes[s->Choice(kShapes)]);
    else if (m.Has("mesh"))
      object.shape = Shape::kMesh;
    else
      v.FailWithoutValue(
          "missing required key 'shape' (box, pane, cylinder, sphere, plane, or "
          "give 'mesh: FILE')");

    // each shape reads its own dimension keys and refuses the others
    const std::string shape_name = ToString(object.shape);
    auto forbid_all_but = [&](std::initializer_list<const char*> own, const char* takes) {
      for (const char* key :
           {"size", "width", "height", "thickness", "radius", "segments", "mesh", "scale"}) {
        if (std::find_if(own.begin(), own.end(),
                         [&](const char* k) { return std::string(k) == key; }) == own.end())
          m.Forbid(key, "shape " + shape_name + " takes " + takes);
      }
    };
    auto segments = [&](int fallback) {
      const auto s = m.Get("segments");
      const int n = s ? s->PositiveInt() : fallback;
      if (s && n < 3) s->Fail("must be >= 3");
      return n;
    };
    Mesh mesh;
    switch (object.shape) {
      case Shape::kBox: {
        forbid_all_but({"size"}, "size: [x, y, z]");
        object.size = PositiveNumbers(m.Required("size"), 3);
        mesh = MakeBox(object.size);
        break;
      }
      case Shape::kPane: {
        forbid_all_but({"width", "height", "thickness"}, "width, height and thickness");
        const double width = m.Required("width").Positive();
        const double height = m.Required("height").Positive();
        const double thickness = m.Positive("thickness", kPaneThickness);
        object.size = Eigen::Vector3d(thickness, width, height);
        mesh = MakeBox(object.size);
        break;
      }
      case Shape::kCylinder: {
        forbid_all_but({"radius", "height", "segments"}, "radius, height and segments");
        const double radius = m.Required("radius").Positive();
        const double height = m.Required("height").Positive();
        object.size = Eigen::Vector3d(radius, radius, height);
        mesh = MakeCylinder(radius, height, segments(kCylinderSegments));
        break;
      }
      case Shape::kSphere: {
        forbid_all_but({"radius", "segments"}, "radius and segments");
        const double radius = m.Required("radius").Positive();
        object.size = Eigen::Vector3d::Constant(radius);
        const int n = segments(kSphereSegments);
        if (n < 4) m.Get("segments")->Fail("a sphere needs >= 4");
        mesh = MakeSphere(radius, n);
        break;
      }
      case Shape::kPlane: {
        forbid_all_but({"size"}, "size: [x, y]");
        const Eigen::Vector2d size = PositiveNumbers(m.Required("size"), 2);
        object.size = Eigen::Vector3d(size.x(), size.y(), 0.0);
        mesh = MakePlane(size);
        break;
      }
      case Shape::kMesh: {
        forbid_all_but({"mesh", "scale"}, "mesh: FILE and scale");
        const Value file = m.Required("mesh");
        if (auto s = m.Get("scale"))
          object.scale = s->IsScalar() ? Eigen::Vector3d::Constant(s->Positive())
                                       : Eigen::Vector3d(PositiveNumbers(*s, 3));
        object.mesh_file = ResolvePath(base_dir_, file.String());
        object.mesh = LoadCached(file, object.mesh_file, object.scale);
        object.size = Bounds(*object.mesh).sizes().cast<double>();
        break;
      }
    }
    if (!object.mesh) object.mesh = std::make_shared<const Mesh>(std::move(mesh));

    if (auto p = m.Get("pose")) object.pose = ParsePose(*p);
    object.material = MaterialRef(m.Required("material"));
    static const std::vector<std::string> kPhysicsNames = {"static", "dynamic", "hazard", "none"};
    if (auto p = m.Get("physics"))
      object.physics = PhysicsFromString(kPhysicsNames[p->Choice(kPhysicsNames)]);
    if (object.physics == Physics::kDynamic)
      object.mass_kg = m.Required("mass").Positive();
    else
      m.Forbid("mass", "only 'physics: dynamic' bodies have a mass");
    if (auto r = m.Get("role"))
      object.role = r->Choice({"obstacle", "structure"}) == 0 ? Role::kObstacle : Role::kStructure;
    ParseFittings(m, object);
    return object;
  }

  // --- fittings (scenes/README.md, "Fittings"): what holds a pane, read and range-checked here;
  // whether they fit the pane is CheckFittings' call, and MakeFittings makes their objects

  void ParseFittings(const Map& m, Object& object) {
    static const char* const kKeys[] = {"frame",         "mullions", "transoms",
                                        "floor_channel", "clamps",   "handle"};
    if (object.shape != Shape::kPane) {
      for (const char* key : kKeys)
        m.Forbid(key, "fittings hold panes (shape: pane), not a " + ToString(object.shape));
      return;
    }
    Fittings& f = object.fittings;
    if (auto v = m.Get("frame")) f.frame = ParseFrame(*v);
    if (auto v = m.Get("mullions")) f.mullions = ParseBars(*v);
    if (auto v = m.Get("transoms")) f.transoms = ParseBars(*v);
    if (auto v = m.Get("floor_channel")) {
      const Map c(*v, {"height", "depth", "material"});
      FloorChannelSpec& s = f.floor_channel.emplace();
      s.height = c.Positive("height", s.height);
      s.depth = c.Positive("depth", s.depth);
      s.material = MaterialRef(c.Required("material"));
    }
    if (auto v = m.Get("clamps")) f.clamps = ParseClamps(*v);
    if (auto v = m.Get("handle")) f.handle = ParseHandle(*v, object.size.y());
  }

  // `false` or `true`
  static bool Flag(const Value& v) { return v.Choice({"false", "true"}) == 1; }

  FrameSpec ParseFrame(const Value& v) {
    const Map m(v, {"face_width", "depth", "sides", "to_floor", "material"});
    FrameSpec s;
    s.face_width = m.Positive("face_width", s.face_width);
    s.depth = m.Positive("depth", s.depth);
    if (auto sides = m.Get("sides")) {
      s.head = s.sill = s.jamb_left = s.jamb_right = false;
      const std::vector<Value> items = sides->Items();
      if (items.empty()) sides->Fail("empty list: name the members (head, sill, jambs, ...)");
      for (const Value& item : items) {
        const int k = item.Choice({"head", "sill", "jamb_left", "jamb_right", "jambs"});
        bool* const members[] = {&s.head, &s.sill, &s.jamb_left, &s.jamb_right};
        const bool given = k == 4 ? s.jamb_left || s.jamb_right : *members[k];
        if (given) item.Fail("member given twice");
        if (k == 4)
          s.jamb_left = s.jamb_right = true;
        else
          *members[k] = true;
      }
    }
    if (auto t = m.Get("to_floor")) s.to_floor = Flag(*t);
    s.material = MaterialRef(m.Required("material"));
    return s;
  }

  // mullions or transoms
  BarSpec ParseBars(const Value& v) {
    const Map m(v, {"count", "face_width", "depth", "material"});
    BarSpec s;
    if (auto c = m.Get("count")) s.count = c->PositiveInt();
    s.face_width = m.Positive("face_width", s.face_width);
    s.depth = m.Positive("depth", s.depth);
    s.material = MaterialRef(m.Required("material"));
    return s;
  }

  ClampSpec ParseClamps(const Value& v) {
    const Map m(v, {"count", "edges", "length", "depth", "height", "inset", "material"});
    ClampSpec s;
    if (auto c = m.Get("count")) s.count = c->PositiveInt();
    if (auto e = m.Get("edges")) {
      static const std::vector<std::string> kEdges = {"bottom", "top", "left", "right"};
      const std::vector<Value> items = e->IsScalar() ? std::vector<Value>{*e} : e->Items();
      if (items.empty()) e->Fail("empty list: name at least one edge (bottom, top, left, right)");
      s.edges.clear();
      for (const Value& item : items) {
        const Edge edge = static_cast<Edge>(item.Choice(kEdges));
        if (std::find(s.edges.begin(), s.edges.end(), edge) != s.edges.end())
          item.Fail("edge given twice");
        s.edges.push_back(edge);
      }
    }
    s.length = m.Positive("length", s.length);
    s.depth = m.Positive("depth", s.depth);
    s.height = m.Positive("height", s.height);
    if (s.count == 1)
      m.Forbid("inset", "one clamp sits in the middle of its edge");
    else
      s.inset = m.Positive("inset", s.inset);
    s.material = MaterialRef(m.Required("material"));
    return s;
  }

  // each type has its own default sizes (HandleDefaults); the offset defaults to 0.1 m in from the
  // left edge
  HandleSpec ParseHandle(const Value& v, double pane_width) {
    const Map m(v, {"type", "height", "offset", "length", "width", "projection", "faces",
                    "material"});
    const auto type = m.Get("type");
    HandleSpec s = HandleDefaults(type ? static_cast<HandleType>(type->Choice(
                                             {"pull_bar", "knob", "push_plate"}))
                                       : HandleType::kPullBar);
    if (s.type == HandleType::kKnob)
      m.Forbid("length", "a knob is round: its size is its width (diameter)");
    else
      s.length = m.Positive("length", s.length);
    s.width = m.Positive("width", s.width);
    s.projection = m.Positive("projection", s.projection);
    s.height = m.Positive("height", s.height);
    s.offset = m.Number("offset", std::max(0.0, pane_width / 2 - 0.1));
    if (auto f = m.Get("faces")) {
      const int faces = f->Choice({"front", "back", "both"});
      s.front = faces != 1;
      s.back = faces != 0;
    }
    s.material = MaterialRef(m.Required("material"));
    return s;
  }

  // The value at `key` ("clamps.inset") under the object entry `item`, or the deepest part of
  // that path the file gives (a default was used).
  static Value ValueAt(const Value& item, const std::string& key) {
    Value at = item;
    for (std::size_t start = 0; !key.empty() && start <= key.size();) {
      const std::size_t dot = key.find('.', start);
      const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
      if (!at.IsMap() || !at.node()[part].IsDefined()) break;
      at = Value(&at.source(), at.node()[part], at.path() + "." + part, at.mark());
      if (dot == std::string::npos) break;
      start = dot + 1;
    }
    return at;
  }

  // the fittings of the pane just added (scene.objects.back()), checked against it and added
  // after it as structure objects
  void AddFittings(const Value& item, Scene& scene) {
    const Object& pane = scene.objects.back();
    const Fittings& f = pane.fittings;
    if (!f.Any()) return;
    // opaque structure: a glass material would make them transparent in the ground truth
    const std::pair<const char*, std::optional<int>> materials[] = {
        {"frame", f.frame ? std::optional(f.frame->material) : std::nullopt},
        {"mullions", f.mullions ? std::optional(f.mullions->material) : std::nullopt},
        {"transoms", f.transoms ? std::optional(f.transoms->material) : std::nullopt},
        {"floor_channel", f.floor_channel ? std::optional(f.floor_channel->material) : std::nullopt},
        {"clamps", f.clamps ? std::optional(f.clamps->material) : std::nullopt},
        {"handle", f.handle ? std::optional(f.handle->material) : std::nullopt}};
    for (const auto& [key, material] : materials)
      if (material && scene.materials[*material].transparent)
        ValueAt(item, std::string(key) + ".material")
            .Fail("fittings are opaque: this is a glass material");
    if (const auto problem = CheckFittings(pane)) {
      const Value at = ValueAt(item, problem->key);
      // a key left at its default is named in the message, which points at its section
      if (!problem->key.empty() && at.path() != item.path() + "." + problem->key)
        at.Fail(problem->key.substr(problem->key.find('.') + 1) + ": " + problem->what);
      at.Fail(problem->what);
    }
    for (Object& part : MakeFittings(pane)) {  // made before the first AddObject moves `pane`
      ClaimName(item, part.name);
      AddObject(scene, std::move(part));
    }
  }

  std::shared_ptr<const Mesh> LoadCached(const Value& at, const std::string& path,
                                         const Eigen::Vector3d& scale) {
    const auto key = std::make_pair(path, std::array<double, 3>{scale.x(), scale.y(), scale.z()});
    if (const auto it = mesh_cache_.find(key); it != mesh_cache_.end()) return it->second;
    try {
      auto mesh = std::make_shared<const Mesh>(LoadMesh(path, scale));
      mesh_cache_.emplace(key, mesh);
      return mesh;
    } catch (const Error& e) {
      at.FailWithoutValue(e.what());
    }
  }

  // a structure box: walls, floor
  Object StructureBox(const std::string& name, const Eigen::Vector3d& size, const Pose& pose,
                      int material) {
    Object o;
    o.name = name;
    o.shape = Shape::kBox;
    o.role = Role::kStructure;
    o.size = size;
    o.pose = pose;
    o.material = material;
    o.physics = Physics::kStatic;
    o.mesh = std::make_shared<const Mesh>(MakeBox(size));
    return o;
  }

  // floor: {material: tiles, size: [x, y], center: [x, y], thickness: 0.1}: a slab whose top is
  // the plane z = 0
  Object ParseFloor(const Value& v) {
    const Map m(v, {"material", "size", "center", "thickness", "name"});
    const int material = MaterialRef(m.Required("material"));
    const Eigen::Vector2d size = PositiveNumbers(m.Required("size"), 2);
    const Eigen::Vector2d center = m.Has("center") ? Vec2(*m.Get("center")) : Eigen::Vector2d(0, 0);
    const double thickness = m.Positive("thickness", kFloorThickness);
    Pose pose;
    pose.xyz = Eigen::Vector3d(center.x(), center.y(), -thickness / 2.0);
    return StructureBox(NameOr(m, "floor"), {size.x(), size.y(), thickness}, pose, material);
  }

  // one wall standing on the floor (or from `bottom` up, for a lintel over a door) between
  // two points
  Object ParseWall(const Value& v, std::size_t index) {
    const Map m(v, {"from", "to", "height", "thickness", "bottom", "material", "name"});
    const Eigen::Vector2d from = Vec2(m.Required("from"));
    const Value to_value = m.Required("to");
    const Eigen::Vector2d to = Vec2(to_value);
    const double length = (to - from).norm();
    if (length < 1e-6) to_value.Fail("a wall must have length: 'to' equals 'from'");
    const double height = m.Positive("height", kWallHeight);
    const double bottom = m.NonNegative("bottom", 0.0);
    if (bottom >= height) m.Required("bottom").Fail("must be below the wall's height");
    const double thickness = m.Positive("thickness", kWallThickness);
    const int material = MaterialRef(m.Required("material"));
    Pose pose;
    const Eigen::Vector2d mid = (from + to) / 2.0;
    pose.xyz = Eigen::Vector3d(mid.x(), mid.y(), (bottom + height) / 2.0);
    pose.yaw = std::atan2(to.y() - from.y(), to.x() - from.x());
    return StructureBox(NameOr(m, "wall" + std::to_string(index)),
                        {length, thickness, height - bottom}, pose, material);
  }

  // room: {size: [x, y], center: [x, y], height, thickness, material}: four walls whose inner
  // faces bound the rectangle
  void ParseRoom(const Value& v, Scene& scene) {
    const Map m(v, {"size", "center", "height", "thickness", "material", "name"});
    const Eigen::Vector2d size = PositiveNumbers(m.Required("size"), 2);
    const Eigen::Vector2d c = m.Has("center") ? Vec2(*m.Get("center")) : Eigen::Vector2d(0, 0);
    const double height = m.Positive("height", kWallHeight);
    const double t = m.Positive("thickness", kWallThickness);
    const int material = MaterialRef(m.Required("material"));
    const auto name = m.Get("name");
    const std::string prefix = name ? name->String() : "room";
    const double hx = size.x() / 2.0 + t / 2.0, hy = size.y() / 2.0 + t / 2.0;
    struct Side {
      const char* suffix;
      Eigen::Vector2d offset;
      double length, yaw;
    };
    // walls along x run past the corners to close them
    const Side sides[4] = {{"_north", {0.0, hy}, size.x() + 2.0 * t, 0.0},
                           {"_south", {0.0, -hy}, size.x() + 2.0 * t, 0.0},
                           {"_east", {hx, 0.0}, size.y(), std::numbers::pi / 2},
                           {"_west", {-hx, 0.0}, size.y(), std::numbers::pi / 2}};
    for (const Side& s : sides) {
      Pose pose;
      pose.xyz = Eigen::Vector3d(c.x() + s.offset.x(), c.y() + s.offset.y(), height / 2.0);
      pose.yaw = s.yaw;
      const std::string wall = ClaimName(name ? *name : v, prefix + s.suffix);
      AddObject(scene, StructureBox(wall, {s.length, t, height}, pose, material));
    }
  }

  Light ParseLight(const Value& v) {
    const Map m(v, {"type", "direction", "position", "color", "intensity", "radius"});
    Light light;
    if (auto t = m.Get("type"))
      light.type = t->Choice({"directional", "point"}) == 0 ? Light::Type::kDirectional
                                                            : Light::Type::kPoint;
    if (light.type == Light::Type::kDirectional) {
      m.Forbid("position", "a directional light has a direction; use 'type: point' for a position");
      m.Forbid("radius", "only a point light is drawn as a lamp");
      if (auto d = m.Get("direction")) {
        light.direction = Vec3(*d);
        if (light.direction.norm() < 1e-9) d->Fail("a direction must not be zero");
      }
      light.direction.normalize();
    } else {
      m.Forbid("direction", "a point light has a position");
      light.position = Vec3(m.Required("position"));
      light.radius_m = m.InRange("radius", 0.0, 1.0, light.radius_m);
    }
    light.color = m.Color("color", light.color);
    light.intensity = float(m.NonNegative("intensity", light.intensity));
    return light;
  }

  RobotSpec ParseRobot(const Value& v) {
    const Map m(v,
                {"start", "camera", "range_sensor", "wheel_radius", "track_width", "chassis_size",
                 "chassis_mass", "wheel_mass", "max_wheel_speed", "max_wheel_torque", "max_speed"});
    RobotSpec robot;
    if (auto s = m.Get("start")) {
      const Map start(*s, {"x", "y", "yaw"});
      robot.start.x = start.Number("x", 0.0);
      robot.start.y = start.Number("y", 0.0);
      robot.start.yaw = start.Number("yaw", 0.0) * kDegToRad;
    }
    if (auto c = m.Get("camera")) robot.camera = ParseCamera(*c);
    if (auto r = m.Get("range_sensor")) robot.range_sensor = ParseRangeSensor(*r);
    robot.wheel_radius = m.Positive("wheel_radius", robot.wheel_radius);
    robot.track_width = m.Positive("track_width", robot.track_width);
    if (auto s = m.Get("chassis_size")) robot.chassis_size = PositiveNumbers(*s, 3);
    robot.chassis_mass = m.Positive("chassis_mass", robot.chassis_mass);
    robot.wheel_mass = m.Positive("wheel_mass", robot.wheel_mass);
    robot.max_wheel_speed = m.Positive("max_wheel_speed", robot.max_wheel_speed);
    robot.max_wheel_torque = m.Positive("max_wheel_torque", robot.max_wheel_torque);
    robot.max_speed = m.Positive("max_speed", robot.max_speed);
    if (robot.max_speed > robot.max_wheel_speed * robot.wheel_radius)
      m.Required("max_speed")
          .Fail("exceeds what the wheels can do (max_wheel_speed * wheel_radius = " +
                std::to_string(robot.max_wheel_speed * robot.wheel_radius) + " m/s)");
    return robot;
  }

  CameraSpec ParseCamera(const Value& v) {
    const Map m(v, {"width", "height", "hfov", "mount_x", "mount_height", "pitch", "rate"});
    CameraSpec camera;
    if (auto w = m.Get("width")) camera.width = w->PositiveInt();
    if (auto h = m.Get("height")) camera.height = h->PositiveInt();
    if (auto f = m.Get("hfov")) camera.hfov_deg = f->OpenRange(0.0, 180.0);
    camera.mount_x = m.Number("mount_x", camera.mount_x);
    camera.mount_height = m.Positive("mount_height", camera.mount_height);
    if (auto p = m.Get("pitch")) camera.mount_pitch_deg = p->OpenRange(-90.0, 90.0);
    camera.rate_hz = m.Positive("rate", camera.rate_hz);
    return camera;
  }

  RangeSensorSpec ParseRangeSensor(const Value& v) {
    const Map m(v, {"mount_x", "mount_height", "fov", "rays", "max_range"});
    RangeSensorSpec sensor;
    sensor.enabled = true;
    sensor.mount_x = m.Number("mount_x", sensor.mount_x);
    sensor.mount_height = m.Positive("mount_height", sensor.mount_height);
    if (auto f = m.Get("fov")) sensor.fov_deg = f->OpenRange(0.0, 360.0);
    if (auto r = m.Get("rays")) {
      sensor.rays = r->PositiveInt();
      if (sensor.rays < 2 || sensor.rays > 4096) r->Fail("must be in [2, 4096]");
    }
    sensor.max_range_m = m.Positive("max_range", sensor.max_range_m);
    return sensor;
  }

  Goal ParseGoal(const Value& v) {
    const Map m(v, {"position", "radius"});
    Goal goal;
    goal.position = Vec2(m.Required("position"));
    goal.radius = m.Positive("radius", goal.radius);
    return goal;
  }

  void AddObject(Scene& scene, Object object) { scene.objects.push_back(std::move(object)); }

  // Records `name` as taken, failing at `at` when an earlier object has it: collision reports
  // and instance ids must be unambiguous.
  std::string ClaimName(const Value& at, const std::string& name) {
    if (const auto it = object_lines_.find(name); it != object_lines_.end())
      at.Fail("duplicate object name '" + name + "' (first used on line " +
              std::to_string(it->second) + ")");
    object_lines_[name] = at.mark().line + 1;
    return name;
  }

  // the `name` key of a shorthand section, or its default
  std::string NameOr(const Map& m, const std::string& fallback) {
    const auto name = m.Get("name");
    return ClaimName(name ? *name : m.value(), name ? name->String() : fallback);
  }

  std::string base_dir_;
  std::map<std::string, int> material_index_;
  std::map<std::string, int> material_lines_;
  std::map<std::string, int> object_lines_;
  std::map<std::pair<std::string, std::array<double, 3>>, std::shared_ptr<const Mesh>> mesh_cache_;
};

}  // namespace
}  // namespace internal

Scene ParseScene(const std::string& yaml_text, const std::string& source_name,
                 const std::string& base_dir) {
  Scene scene = internal::SceneParser(base_dir).Parse(yaml::ParseYaml(yaml_text, &source_name));
  scene.name = std::filesystem::path(source_name).stem().string();
  scene.source_path = source_name;
  internal::CheckLights(scene);
  return scene;
}

Scene LoadScene(const std::string& path) {
  const std::string text = ReadFile(path);
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return ParseScene(text, path, parent.empty() ? "." : parent.string());
}

}  // namespace glassbot::scenes
