// What a scene is: materials, objects with their triangle meshes, lights, the robot and its
// camera, the goal. Immutable after loading and shared by the physics world and the renderer.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace glassbot::scenes {

// A pose as written in scene files: position (m) and roll/pitch/yaw (rad, applied as
// R = Rz(yaw) * Ry(pitch) * Rx(roll)).
struct Pose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  double roll = 0.0, pitch = 0.0, yaw = 0.0;

  Eigen::Isometry3d ToIsometry() const;
};

// A planar pose of the robot on the floor: x, y (m), yaw (rad).
struct Pose2 {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

enum class TextureKind {
  kNone,
  kTiles,
  kWood,
  kCarpet,
  kBrick,
  kStripes,
  kPoster,
  kRandom,  // domain randomisation: a pattern of no named family (scenes/README.md)
  kImage
};
std::string ToString(TextureKind kind);
TextureKind TextureKindFromString(const std::string& text);  // throws Error naming the value
std::vector<std::string> TextureKindNames();  // every kind's name, in declaration order

// A procedural or image texture, mapped by the mesh's uv coordinates (in metres for
// primitives, so `scale_m` is the world size of one repeat).
struct Texture {
  TextureKind kind = TextureKind::kNone;
  Eigen::Vector3f color_a{0.8f, 0.8f, 0.8f};  // linear RGB in [0, 1]
  Eigen::Vector3f color_b{0.3f, 0.3f, 0.3f};
  double scale_m = 0.5;   // world size of one repeat of the pattern
  std::string image;      // path of the image file, resolved against the scene file (kImage)
  std::uint64_t seed = 1; // for the noise of procedural families
};

struct OpaqueMaterial {
  Eigen::Vector3f color{0.7f, 0.7f, 0.7f};  // linear RGB, multiplies the texture
  Texture texture;
  float specular = 0.2f;   // Blinn-Phong specular weight in [0, 1]
  float shininess = 16.0f; // Blinn-Phong exponent, > 0
  // Mirror reflection of the scene in the top face of each object using the material (a
  // polished or wet floor), in [0, 1]: scales the Fresnel reflectance of a dielectric (F0 = 0.04,
  // rising to 1 at grazing incidence). 0 = matte.
  float reflectivity = 0.0f;
  float gloss_blur_px = 3.0f;  // blur of that reflection (surface roughness), px at 640 px, >= 0
};

// Safety markings on glass (the stickers building codes put on glass doors and partitions):
// opaque-looking bands or rows of dots at given heights above the floor. They lie on the glass
// and are part of it in the ground truth.
struct Manifestation {
  enum class Kind { kNone, kBand, kDots };
  Kind kind = Kind::kNone;
  std::vector<double> heights_m{1.0, 1.5};  // centre heights above the floor (m), 1 or 2 of them
  double band_m = 0.05;        // height of a band, or the diameter of the dots (m), > 0
  double dot_pitch_m = 0.08;   // dots: centre distance along the row (m), > 0
  Eigen::Vector3f color{0.9f, 0.9f, 0.9f};  // linear RGB (frosted vinyl looks near white)
  float opacity = 0.85f;       // coverage of a marking in [0, 1]
};

// Dust, streaks and fingerprints on a glass surface: a seeded procedural layer that scatters
// light where it lies (it brightens, hazes and blurs what is seen through).
struct Dirt {
  float dust = 0.0f;          // [0, 1]: share of the surface under dust and dried streaks
  float fingerprints = 0.0f;  // [0, 1]: density of smudges, most of them at hand height
  double scale_m = 0.6;       // world size of one repeat of the pattern (m), > 0
  std::uint64_t seed = 1;     // varies the pattern
  bool Any() const { return dust > 0.0f || fingerprints > 0.0f; }
};

struct GlassMaterial {
  Eigen::Vector3f tint{0.92f, 0.97f, 0.95f};  // transmitted colour, linear RGB in [0, 1]
  float opacity = 0.15f;           // alpha of the surface colour in [0, 1]
  float ior = 1.5f;                // index of refraction, >= 1 (drives Fresnel)
  float refraction_px = 12.0f;     // screen-space refraction offset at 640 px width, >= 0
  float blur_px = 2.0f;            // blur radius of what is seen through, at 640 px width, >= 0
  float specular = 1.0f;           // highlight weight in [0, 1]
  float shininess = 200.0f;        // highlight exponent, > 0: high = small sharp highlights
  // Angular spread of the light scattered on its way through (deg, [0, 45]): frosted glass
  // blurs what lies behind it the more the farther behind it lies. 0 = clear.
  float scatter_deg = 0.0f;
  Manifestation manifestation;
  Dirt dirt;
};

struct Material {
  std::string name;
  bool transparent = false;  // selects glass over opaque
  OpaqueMaterial opaque;
  GlassMaterial glass;
};

// A triangle mesh in the object's local frame, scale already applied.
struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // one per position
  std::vector<Eigen::Vector2f> uvs;      // one per position
  std::vector<std::uint32_t> indices;    // three per triangle, counter-clockwise outward
};

enum class Shape { kMesh, kBox, kCylinder, kSphere, kPlane, kPane };
std::string ToString(Shape shape);
Shape ShapeFromString(const std::string& text);

enum class Physics {
  kStatic,   // immovable collider
  kDynamic,  // rigid body with mass
  kHazard,   // no solid: a trigger volume reported when entered (a water spill)
  kNone,     // visual only
};
std::string ToString(Physics physics);
Physics PhysicsFromString(const std::string& text);

// Which ground-truth class an object's pixels get.
enum class Role {
  kStructure,  // floor, walls, ceiling: background
  kObstacle,   // an object placed in the scene (opaque or transparent, by its material)
};

// Fittings: the opaque parts that hold a glass pane, as the building trade names them (keys,
// units and defaults in scenes/README.md, "Fittings"). A pane keeps what its file wrote here; the
// loader (MakeFittings, fittings.hpp) turns it into ordinary structure objects right after the
// pane. Lengths in m, in the pane's frame: x across the glass (thickness), y along its width
// (+y = left seen from the front, the -x side), z up its height. `material` indexes
// Scene::materials.
struct FrameSpec {
  double face_width = 0.05;  // sightline: the profile's width seen head-on, > 0
  double depth = 0.10;       // the profile's depth across the glass, > the pane's thickness
  bool head = true, sill = true, jamb_left = true, jamb_right = true;  // which members
  bool to_floor = false;     // jambs run down to the floor past the pane's foot (a door frame)
  int material = 0;
};

// Mullions (vertical) or transoms (horizontal): bars across the glass dividing it into `count`
// + 1 equal lights.
struct BarSpec {
  int count = 1;             // >= 1
  double face_width = 0.04;  // seen head-on, > 0
  double depth = 0.05;       // across the glass, > the pane's thickness
  int material = 0;
};

// A U-channel standing on the floor that the pane's foot sits in (a glass partition's floor
// channel, a balustrade's base shoe).
struct FloorChannelSpec {
  double height = 0.05;  // how far up the glass it reaches from the pane's foot, > 0
  double depth = 0.04;   // across the glass, > the pane's thickness
  int material = 0;
};

enum class Edge { kBottom, kTop, kLeft, kRight };  // of a pane, seen from the front
std::string ToString(Edge edge);

// Clamps, patch fittings or a free-standing panel's feet: blocks gripping an edge of the glass.
struct ClampSpec {
  int count = 2;                           // per edge, >= 1
  std::vector<Edge> edges{Edge::kBottom};  // the edges clamped, each once
  double length = 0.10;  // along the edge, > 0
  double depth = 0.04;   // across the glass, > the pane's thickness (feet: 0.2-0.4)
  double height = 0.05;  // from the edge over the glass, > 0
  double inset = 0.15;   // from the corner to the outer clamps' centres (count >= 2)
  int material = 0;
};

enum class HandleType { kPullBar, kKnob, kPushPlate };
std::string ToString(HandleType type);

// A door's handle on one or both faces of the glass.
struct HandleSpec {
  HandleType type = HandleType::kPullBar;
  double height = 1.0;       // centre above the floor (an upright pane)
  double offset = 0.0;       // centre along the width from the pane's middle, + = left (+y)
  double length = 0.3;       // along the height: the bar's grip, the plate (not a knob)
  double width = 0.025;      // the bar's or knob's diameter, the plate's width
  double projection = 0.065; // from the glass face to the front of the handle
  bool front = true, back = true;  // faces: front = the -x side
  int material = 0;
};

struct Fittings {
  std::optional<FrameSpec> frame;
  std::optional<BarSpec> mullions, transoms;
  std::optional<FloorChannelSpec> floor_channel;
  std::optional<ClampSpec> clamps;
  std::optional<HandleSpec> handle;

  bool Any() const {
    return frame || mullions || transoms || floor_channel || clamps || handle;
  }
};

// Which fitting a generated object is part of.
enum class Fitting { kNone, kFrame, kMullion, kTransom, kFloorChannel, kClamp, kHandle };
std::string ToString(Fitting fitting);

struct Object {
  std::string name;            // unique in the scene; collision reports use it
  Shape shape = Shape::kBox;
  Role role = Role::kObstacle;
  // Primitive dimensions (m): box/pane: x, y, z extents (a pane is a thin box, thickness x);
  // cylinder: radius, radius, height; sphere: radius in x; plane: x, y extents.
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  std::string mesh_file;       // kMesh: path resolved against the scene file
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();  // applied to mesh files
  Pose pose;                   // X_WO
  int material = 0;            // index into Scene::materials
  Physics physics = Physics::kStatic;
  double mass_kg = 0.0;        // kDynamic only, > 0
  std::shared_ptr<const Mesh> mesh;  // always filled by the loader (primitives tessellated)
  // fittings (see Fittings): a pane's own, as written; a generated part's kind and its pane
  Fittings fittings;
  Fitting fitting = Fitting::kNone;  // kNone: an object of the file, not a generated part
  std::string fitted_to;             // the name of the pane a generated part holds, else ""
};

struct Light {
  enum class Type { kDirectional, kPoint };
  Type type = Type::kDirectional;
  Eigen::Vector3d direction{-0.3, 0.2, -1.0};  // kDirectional: direction light travels (world)
  Eigen::Vector3d position{0.0, 0.0, 2.5};     // kPoint: world position (m)
  Eigen::Vector3f color{1.0f, 1.0f, 1.0f};
  float intensity = 1.0f;                       // >= 0
  // kPoint: the lamp is drawn as a glowing sphere of this radius (m), so glass and glossy floors
  // reflect it as a highlight; 0 = an invisible light (only its illumination)
  double radius_m = 0.05;
};

struct CameraSpec {
  int width = 320, height = 240;  // pixels
  double hfov_deg = 60.0;         // horizontal field of view, (0, 180)
  double mount_x = 0.10;          // forward of the robot origin (m)
  double mount_height = 0.35;     // above the floor (m)
  double mount_pitch_deg = 15.0;  // downward tilt (deg), positive looks at the floor
  double rate_hz = 10.0;          // frames per simulated second, > 0

  // X_RC: the camera C (OpenCV frame: x right, y down, z forward) in the robot frame R
  // (x forward, y left, z up, origin on the floor between the wheels).
  Eigen::Isometry3d X_RC() const;
};

// A planar range sensor (a laser scanner): rays fanned out level with the floor at one height.
// Like a real one it answers from opaque surfaces and sees straight through glass (the reason
// the paper's camera is needed) and over a spill on the floor. Off unless the scene has one:
// the paper's robot has the camera alone.
struct RangeSensorSpec {
  bool enabled = false;
  double mount_x = 0.12;       // forward of the robot origin (m): the chassis front
  double mount_height = 0.15;  // above the floor (m), > 0
  double fov_deg = 80.0;       // fan of the rays, centred on the heading (deg), (0, 360)
  int rays = 29;               // >= 2, evenly spread from +fov/2 (left) to -fov/2 (right)
  double max_range_m = 4.0;    // reading when nothing answers (m), > 0

  // Bearing of ray i in the robot frame (rad, + = left).
  double Bearing(int ray) const;
};

// The differential-drive robot: chassis box, two wheels, a caster.
struct RobotSpec {
  Pose2 start;
  CameraSpec camera;
  RangeSensorSpec range_sensor;
  double wheel_radius = 0.05;        // m
  double track_width = 0.30;         // distance between the wheels (m)
  Eigen::Vector3d chassis_size{0.36, 0.28, 0.12};  // m
  double chassis_mass = 5.0;         // kg
  double wheel_mass = 0.3;           // kg
  double max_wheel_speed = 20.0;     // rad/s
  double max_wheel_torque = 2.0;     // N m
  double max_speed = 0.5;            // cruise forward speed (m/s)
};

struct Goal {
  Eigen::Vector2d position{5.0, 0.0};  // m
  double radius = 0.3;                 // m
};

struct Scene {
  // X_WR for a planar robot pose.
  static Eigen::Isometry3d RobotPose(const Pose2& pose);

  std::string name;         // file stem
  std::string source_path;  // the file it was loaded from, for messages
  std::string description;  // free text from the file: what case of the paper it shows
  std::vector<Material> materials;
  std::vector<Object> objects;
  std::vector<Light> lights;
  Eigen::Vector3f ambient{0.25f, 0.25f, 0.25f};
  Eigen::Vector3f sky{0.85f, 0.88f, 0.9f};  // clear colour
  RobotSpec robot;
  Goal goal;
  double time_limit_s = 60.0;

  const Material& MaterialOf(const Object& object) const { return materials[object.material]; }
  bool IsTransparent(const Object& object) const { return MaterialOf(object).transparent; }
};

}  // namespace glassbot::scenes
