// Tiny scenes built in code for the simulator tests: an empty floor, a box ahead, a spill.
#pragma once

#include <memory>
#include <string>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::sim::testing {

// Axis-aligned box mesh centred at the origin (the primitives' convention).
inline std::shared_ptr<const scenes::Mesh> BoxMesh(const Eigen::Vector3d& size) {
  auto mesh = std::make_shared<scenes::Mesh>();
  const Eigen::Vector3f h = (size / 2).cast<float>();
  for (int i = 0; i < 8; ++i) {
    mesh->positions.emplace_back(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(),
                                 i & 4 ? h.z() : -h.z());
    mesh->normals.push_back(mesh->positions.back().normalized());
    mesh->uvs.emplace_back(0.f, 0.f);
  }
  const std::uint32_t faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},
                                      {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},
                                      {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};
  for (const auto& f : faces) mesh->indices.insert(mesh->indices.end(), f, f + 3);
  return mesh;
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
