// Small scenes built in code for the renderer tests: a floor, a striped wall (texture made of
// geometry, so it does not depend on the texture generator), glass panes and opaque boxes.
#pragma once

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "glassbot/scenes/primitives.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::testing {

inline int AddMaterial(scenes::Scene& scene, const Eigen::Vector3f& colour) {
  scenes::Material m;
  m.name = "m" + std::to_string(scene.materials.size());
  m.opaque.color = colour;
  scene.materials.push_back(m);
  return static_cast<int>(scene.materials.size()) - 1;
}

inline int AddGlassMaterial(scenes::Scene& scene, const scenes::GlassMaterial& glass = {}) {
  scenes::Material m;
  m.name = "glass" + std::to_string(scene.materials.size());
  m.transparent = true;
  m.glass = glass;
  scene.materials.push_back(m);
  return static_cast<int>(scene.materials.size()) - 1;
}

inline int AddBox(scenes::Scene& scene, const std::string& name, const Eigen::Vector3d& size,
                  const Eigen::Vector3d& xyz, int material, scenes::Role role,
                  double yaw = 0.0) {
  scenes::Object o;
  o.name = name;
  o.shape = scenes::Shape::kBox;
  o.role = role;
  o.size = size;
  o.pose.xyz = xyz;
  o.pose.yaw = yaw;
  o.material = material;
  o.mesh = std::make_shared<const scenes::Mesh>(scenes::MakeBox(size));
  scene.objects.push_back(o);
  return static_cast<int>(scene.objects.size()) - 1;
}

// A room seen along +x: floor, a wall at x = 4 striped in saturated colours (a textured
// background), a ceiling light. Optionally a glass pane (0.01 x 1.2 x 1.5 m) at x = 2.
inline scenes::Scene StripedRoom(bool with_pane, bool with_box = false) {
  scenes::Scene scene;
  scene.name = "striped_room";
  const int floor = AddMaterial(scene, {0.55f, 0.5f, 0.45f});
  AddBox(scene, "floor", {10, 10, 0.02}, {2, 0, -0.01}, floor, scenes::Role::kStructure);
  const Eigen::Vector3f colours[] = {{0.8f, 0.15f, 0.1f}, {0.9f, 0.85f, 0.7f},
                                     {0.1f, 0.3f, 0.75f}, {0.2f, 0.6f, 0.2f}};
  int stripe_materials[4];
  for (int i = 0; i < 4; ++i) stripe_materials[i] = AddMaterial(scene, colours[i]);
  for (int i = 0; i < 24; ++i)
    AddBox(scene, "stripe" + std::to_string(i), {0.05, 0.2, 3.0}, {4, -2.3 + 0.2 * i, 1.5},
           stripe_materials[i % 4], scenes::Role::kStructure);
  if (with_pane)
    AddBox(scene, "pane", {0.01, 1.2, 1.5}, {2, 0, 0.75}, AddGlassMaterial(scene),
           scenes::Role::kObstacle);
  if (with_box)
    AddBox(scene, "box", {0.4, 0.4, 0.4}, {2.5, 0.9, 0.2}, AddMaterial(scene, {0.6f, 0.4f, 0.2f}),
           scenes::Role::kObstacle);
  scenes::Light sun;
  sun.direction = {0.3, 0.4, -1.0};
  sun.intensity = 0.7f;
  scenes::Light lamp;
  lamp.type = scenes::Light::Type::kPoint;
  lamp.position = {1.0, 0.5, 2.5};
  lamp.intensity = 0.6f;
  scene.lights = {sun, lamp};
  return scene;
}

// A camera at (0, 0, h) looking along world +x (OpenCV frame: x right = world -y, y down = -z).
inline Eigen::Isometry3d CameraLookingAlongX(double height_m) {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear().col(0) = -Eigen::Vector3d::UnitY();
  X_WC.linear().col(1) = -Eigen::Vector3d::UnitZ();
  X_WC.linear().col(2) = Eigen::Vector3d::UnitX();
  X_WC.translation() = Eigen::Vector3d(0, 0, height_m);
  return X_WC;
}

}  // namespace glassbot::render::testing
