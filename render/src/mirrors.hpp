// The geometry of scene reflections, without GL: which surfaces are flat mirrors (and their
// planes), the reflection about a plane, the cube-map face cameras, and which mirror planes a
// frame renders (grouped, on screen, largest first).
#pragma once

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <optional>
#include <vector>

#include "glassbot/render/camera.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::render::internal {

// A plane n . p + d = 0 as (n, d), n of unit length.
using Plane = Eigen::Vector4d;

// The plane every vertex of `mesh` lies within `tolerance_m` of (a pane, a spill, a plane), in
// the mesh's frame; none for a curved or solid mesh or one without extent.
std::optional<Plane> FlatPlaneOf(const scenes::Mesh& mesh, double tolerance_m);
// The plane of the mesh's top face, z = max z facing +z (a floor slab's walking surface).
Plane TopPlaneOf(const scenes::Mesh& mesh);
// `plane_O` of a frame O moved into the world by X_WO.
Plane Transformed(const Eigen::Isometry3d& X_WO, const Plane& plane_O);

// The reflection about `plane`: p -> p - 2 (n . p + d) n (determinant -1).
Eigen::Matrix4d MirrorMatrix(const Plane& plane);

// World-to-camera transform of cube-map face `face` (GL order +X, -X, +Y, -Y, +Z, -Z) seen from
// `centre`, in the OpenCV camera frame with the renderer's image-row-down projection, so that
// image row v and column u are the face's t and s texel coordinates. Mirrored (determinant -1),
// as the cube-map convention is.
Eigen::Matrix4d CubeFaceView(int face, const Eigen::Vector3d& centre);

// A surface that may mirror the scene this frame.
struct MirrorCandidate {
  int object = 0;
  Plane plane_W;
  Eigen::AlignedBox3d box_W;  // world bounds of the object, to find it on screen
};

// The planes a frame mirrors: candidates on one plane (normals within 0.5 deg, offsets within
// 1 cm) form one group, whose region of interest is the union of their screen rectangles.
struct MirrorGroup {
  Plane plane_W;                       // oriented so that the camera lies on its positive side
  Eigen::AlignedBox2d roi_px;          // frame pixels [0, width] x [0, height] it covers
  std::vector<int> objects;            // the candidates' objects
};

// Groups the candidates visible from the camera (X_CW) and keeps the `max_groups` largest on
// screen, largest first. A candidate whose box reaches behind the camera covers the whole frame;
// one whose plane passes within a millimetre of the eye (seen edge-on) mirrors nothing.
std::vector<MirrorGroup> SelectMirrors(const std::vector<MirrorCandidate>& candidates,
                                       const CameraModel& camera, const Eigen::Isometry3d& X_CW,
                                       double near_m, int max_groups);

}  // namespace glassbot::render::internal
