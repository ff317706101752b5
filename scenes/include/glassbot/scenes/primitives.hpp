// Tessellated primitive meshes (box, pane, cylinder, sphere, plane, lathed profiles) in their
// local frames, with per-vertex normals and uv coordinates in metres.
#pragma once

#include <Eigen/Geometry>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// Every function returns triangles wound counter-clockwise seen from outside (the geometric
// normal of each triangle points the same way as its vertex normals), and uv coordinates in
// metres of surface, so a texture's `scale_m` is its world size on every primitive. Hard
// edges duplicate vertices (one normal per face); welding positions gives a closed surface for
// every solid here (all but MakePlane). Each throws Error naming the argument when a size is
// not finite and positive or `segments` is below its minimum.

// An axis-aligned box of extents `size` (m), centred at the origin. A glass pane is a thin box
// (thickness along x). 24 vertices, 12 triangles.
Mesh MakeBox(const Eigen::Vector3d& size);

// A cylinder with its axis on z, base disc at z = 0 and top at z = height (so it stands on the
// floor at pose z = 0). `segments` >= 3 around the axis; the side is smooth-shaded.
Mesh MakeCylinder(double radius, double height, int segments = 32);

// A sphere centred at the origin; `segments` >= 4 around the axis (half as many rings).
Mesh MakeSphere(double radius, int segments = 24);

// A rectangle of extents `size` (m) in z = 0, centred at the origin, facing +z (one-sided).
Mesh MakePlane(const Eigen::Vector2d& size);

// A surface of revolution about z. `profile` is a polyline of (radius, z) points (m), radius
// >= 0, at least two points, no two consecutive points equal. The outward side is to the right
// of the direction of travel in the (r, z) half-plane: walk the outside upwards, and the inside
// of a hollow vessel downwards. A first point with radius > 0 is closed by a disc facing -z and
// a last one by a disc facing +z; a point on the axis (radius 0) closes the surface by itself.
// Normals are smooth across profile corners gentler than 40 degrees and split at sharper ones
// (a bottle's shoulder stays smooth, its base rim stays crisp). u runs around the axis (m, at
// the largest radius), v along the profile (m of arc length).
Mesh MakeLathe(const std::vector<Eigen::Vector2d>& profile, int segments = 32);

// Axis-aligned bounds of the positions; empty box for an empty mesh.
Eigen::AlignedBox3f Bounds(const Mesh& mesh);

}  // namespace glassbot::scenes
