// Footprints in the floor plane: convex hulls of projected vertices and polygon distances, for
// the clearance the episode reports and the top-down map.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace glassbot::sim::internal {

using Polygon = std::vector<Eigen::Vector2d>;  // counter-clockwise, no repeated last vertex

// m: a structure lying wholly below this height is the floor (our own plane): it has no
// footprint to collide with and the top-down map does not draw it
inline constexpr double kFloorLevel = 0.01;

// Convex hull of the points projected onto z = 0 (Andrew's monotone chain). Fewer than three
// distinct points give a degenerate polygon (a point or a segment), still usable for distances.
Polygon ConvexHull(const std::vector<Eigen::Vector3d>& points);

// Smallest distance between two convex polygons (0 when they overlap or touch).
double PolygonDistance(const Polygon& a, const Polygon& b);

}  // namespace glassbot::sim::internal
