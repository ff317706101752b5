// Shared geometric checks on triangle meshes for the scenes tests: closedness after welding,
// winding agreeing with normals, enclosed volume.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>
#include <utility>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes::testing {

// Index arrays and attribute counts agree.
inline ::testing::AssertionResult WellFormed(const Mesh& mesh) {
  if (mesh.positions.empty() || mesh.indices.empty())
    return ::testing::AssertionFailure() << "empty mesh";
  if (mesh.normals.size() != mesh.positions.size() || mesh.uvs.size() != mesh.positions.size())
    return ::testing::AssertionFailure() << "attribute counts differ";
  if (mesh.indices.size() % 3 != 0) return ::testing::AssertionFailure() << "indices % 3 != 0";
  for (std::uint32_t i : mesh.indices)
    if (i >= mesh.positions.size()) return ::testing::AssertionFailure() << "index out of range";
  for (const auto& n : mesh.normals)
    if (std::abs(n.norm() - 1.0f) > 1e-3f)
      return ::testing::AssertionFailure() << "normal not unit: " << n.transpose();
  return ::testing::AssertionSuccess();
}

// Every non-degenerate triangle's geometric normal (CCW) points the way its vertex normals do.
inline ::testing::AssertionResult WindingMatchesNormals(const Mesh& mesh) {
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const auto& a = mesh.positions[mesh.indices[t]];
    const auto& b = mesh.positions[mesh.indices[t + 1]];
    const auto& c = mesh.positions[mesh.indices[t + 2]];
    const Eigen::Vector3f g = (b - a).cross(c - a);
    if (g.norm() < 1e-12f) continue;
    for (int k = 0; k < 3; ++k)
      if (g.dot(mesh.normals[mesh.indices[t + k]]) <= 0.0f)
        return ::testing::AssertionFailure() << "triangle " << t / 3 << " winds against its normals";
  }
  return ::testing::AssertionSuccess();
}

// After welding coincident positions, every directed edge is matched by exactly one opposite
// edge: a closed, consistently oriented surface.
inline ::testing::AssertionResult ClosedAndOriented(const Mesh& mesh) {
  std::map<std::tuple<long, long, long>, int> ids;
  std::vector<int> weld(mesh.positions.size());
  for (std::size_t i = 0; i < mesh.positions.size(); ++i) {
    const auto& p = mesh.positions[i];
    const auto key = std::make_tuple(std::lround(p.x() * 1e5), std::lround(p.y() * 1e5),
                                     std::lround(p.z() * 1e5));
    weld[i] = ids.emplace(key, static_cast<int>(ids.size())).first->second;
  }
  std::map<std::pair<int, int>, int> edges;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const int v[3] = {weld[mesh.indices[t]], weld[mesh.indices[t + 1]], weld[mesh.indices[t + 2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) continue;
    for (int k = 0; k < 3; ++k) ++edges[{v[k], v[(k + 1) % 3]}];
  }
  for (const auto& [e, count] : edges) {
    if (count != 1) return ::testing::AssertionFailure() << "edge used " << count << " times";
    const auto it = edges.find({e.second, e.first});
    if (it == edges.end() || it->second != 1)
      return ::testing::AssertionFailure() << "open or flipped edge " << e.first << "-" << e.second;
  }
  return ::testing::AssertionSuccess();
}

// Signed enclosed volume (divergence theorem); positive for outward winding.
inline double SignedVolume(const Mesh& mesh) {
  double v = 0.0;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Eigen::Vector3d a = mesh.positions[mesh.indices[t]].cast<double>();
    const Eigen::Vector3d b = mesh.positions[mesh.indices[t + 1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions[mesh.indices[t + 2]].cast<double>();
    v += a.dot(b.cross(c)) / 6.0;
  }
  return v;
}

}  // namespace glassbot::scenes::testing
