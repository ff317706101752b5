// Triangle meshes from files (OBJ, STL, PLY, glTF and whatever else assimp reads) and an OBJ
// writer for the meshes shipped with the scenes.
#pragma once

#include <Eigen/Core>
#include <string>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// Loads every triangle of every mesh in the file into one Mesh, node transforms applied, then
// multiplied per axis by `scale` (each component finite and > 0). Coordinates are taken as
// they are in the file (the scene convention is metres, z up; a y-up file needs a 90 degree
// roll in its object's pose). Polygons are triangulated, identical vertices joined, points and
// lines dropped; normals are generated (smooth, up to 80 degrees) when the file has none; uvs
// come from the first channel, or, without one, from a box projection in metres. Throws Error
// naming the file when it is missing, when assimp cannot parse it (assimp's message included),
// when it is not what its extension says (a .gltf no glTF reader takes), when an OFF file
// disagrees with its header (the line named) or when it holds no triangles, and naming the
// scale when that is invalid.
Mesh LoadMesh(const std::string& path, const Eigen::Vector3d& scale = Eigen::Vector3d::Ones());

// Writes `mesh` as a Wavefront OBJ (v, vt, vn, f v/vt/vn; 1-based) atomically, each line of
// `comment` as a leading '#' line. Throws Error naming the file if it cannot be written.
void WriteObj(const std::string& path, const Mesh& mesh, const std::string& comment = "");

}  // namespace glassbot::scenes
