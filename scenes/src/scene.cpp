// Pose conversion and the string forms of the scene enums (as written in scene files).
#include "glassbot/scenes/scene.hpp"

#include <array>
#include <utility>

#include "glassbot/angles.hpp"
#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"

namespace glassbot::scenes {
namespace {

constexpr EnumNames<TextureKind, 9> kTextureKinds{{
    {TextureKind::kNone, "none"},
    {TextureKind::kTiles, "tiles"},
    {TextureKind::kWood, "wood"},
    {TextureKind::kCarpet, "carpet"},
    {TextureKind::kBrick, "brick"},
    {TextureKind::kStripes, "stripes"},
    {TextureKind::kPoster, "poster"},
    {TextureKind::kRandom, "random"},
    {TextureKind::kImage, "image"},
}};
constexpr EnumNames<Shape, 6> kShapes{{
    {Shape::kMesh, "mesh"},
    {Shape::kBox, "box"},
    {Shape::kCylinder, "cylinder"},
    {Shape::kSphere, "sphere"},
    {Shape::kPlane, "plane"},
    {Shape::kPane, "pane"},
}};
constexpr EnumNames<Physics, 4> kPhysics{{
    {Physics::kStatic, "static"},
    {Physics::kDynamic, "dynamic"},
    {Physics::kHazard, "hazard"},
    {Physics::kNone, "none"},
}};

constexpr EnumNames<Edge, 4> kEdges{{
    {Edge::kBottom, "bottom"},
    {Edge::kTop, "top"},
    {Edge::kLeft, "left"},
    {Edge::kRight, "right"},
}};
constexpr EnumNames<HandleType, 3> kHandleTypes{{
    {HandleType::kPullBar, "pull_bar"},
    {HandleType::kKnob, "knob"},
    {HandleType::kPushPlate, "push_plate"},
}};
constexpr EnumNames<Fitting, 7> kFittings{{
    {Fitting::kNone, "none"},
    {Fitting::kFrame, "frame"},
    {Fitting::kMullion, "mullions"},
    {Fitting::kTransom, "transoms"},
    {Fitting::kFloorChannel, "floor_channel"},
    {Fitting::kClamp, "clamps"},
    {Fitting::kHandle, "handle"},
}};

}  // namespace

Eigen::Isometry3d Pose::ToIsometry() const {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                   .toRotationMatrix();
  X.translation() = xyz;
  return X;
}

Eigen::Isometry3d CameraSpec::X_RC() const {
  // the optical axis is the robot's x axis pitched down; image x is the robot's -y
  Eigen::Matrix3d R_level;
  R_level.col(0) = -Eigen::Vector3d::UnitY();  // camera x (right)
  R_level.col(1) = -Eigen::Vector3d::UnitZ();  // camera y (down)
  R_level.col(2) = Eigen::Vector3d::UnitX();   // camera z (forward)
  const double pitch = mount_pitch_deg * kDegToRad;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * R_level;
  X.translation() = Eigen::Vector3d(mount_x, 0.0, mount_height);
  return X;
}

double RangeSensorSpec::Bearing(int ray) const {
  const double fov = fov_deg * kDegToRad;
  return fov / 2.0 - fov * ray / (rays - 1);
}

Eigen::Isometry3d Scene::RobotPose(const Pose2& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::AngleAxisd(pose.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(pose.x, pose.y, 0.0);
  return X;
}

std::string ToString(TextureKind kind) { return EnumName(kTextureKinds, kind); }
TextureKind TextureKindFromString(const std::string& text) {
  return EnumFromName(kTextureKinds, text, "texture");
}
std::vector<std::string> TextureKindNames() {
  std::vector<std::string> names;
  for (const auto& [kind, name] : kTextureKinds) names.emplace_back(name);
  return names;
}
std::string ToString(Shape shape) { return EnumName(kShapes, shape); }
Shape ShapeFromString(const std::string& text) { return EnumFromName(kShapes, text, "shape"); }
std::string ToString(Physics physics) { return EnumName(kPhysics, physics); }
Physics PhysicsFromString(const std::string& text) { return EnumFromName(kPhysics, text, "physics"); }

std::string ToString(Edge edge) { return EnumName(kEdges, edge); }
std::string ToString(HandleType type) { return EnumName(kHandleTypes, type); }
std::string ToString(Fitting fitting) { return EnumName(kFittings, fitting); }

}  // namespace glassbot::scenes
