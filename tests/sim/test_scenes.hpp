// Tiny scenes built in code for the simulator tests: an empty floor, a box ahead, a spill.
#pragma once

#include <memory>
#include <string>

#include "glassbot/scenes/primitives.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::sim::testing {

inline std::shared_ptr<const scenes::Mesh> BoxMesh(const Eigen::Vector3d& size) {
  return std::make_shared<const scenes::Mesh>(scenes::MakeBox(size));
}

inline scenes::Scene EmptyScene() {
  scenes::Scene scene;
  scene.name = "empty";
  scene.source_path = "test";
  scenes::Material grey;
  grey.name = "grey";
  scene.materials.push_back(grey);
  scenes::Object floor;
  floor.name = "floor";
  floor.role = scenes::Role::kStructure;
  floor.shape = scenes::Shape::kBox;
  floor.size = {20.0, 20.0, 0.02};
  floor.pose.xyz = {0.0, 0.0, -0.01};
  floor.mesh = BoxMesh(floor.size);
  scene.objects.push_back(floor);
  return scene;
}

// Adds a box obstacle of `size` standing on the floor at (x, y).
inline void AddBox(scenes::Scene& scene, const std::string& name, double x, double y,
                   const Eigen::Vector3d& size,
                   scenes::Physics physics = scenes::Physics::kStatic) {
  scenes::Object box;
  box.name = name;
  box.shape = scenes::Shape::kBox;
  box.size = size;
  box.pose.xyz = {x, y, size.z() / 2};
  box.physics = physics;
  box.mass_kg = physics == scenes::Physics::kDynamic ? 2.0 : 0.0;
  box.mesh = BoxMesh(size);
  scene.objects.push_back(box);
}

}  // namespace glassbot::sim::testing
