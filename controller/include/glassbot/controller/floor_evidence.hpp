// Sensor readings turned into evidence on the floor plane z = 0, robot frame: floor seen free
// (segments) and obstacles seen (points). The camera's glass: the lowest glass pixel of each
// image column is the foot of what stands there (a pane, a bottle, a door) or the near edge of
// what lies there (a spill), and the floor below it in the image is free. The laser: free up to
// each return, which is an opaque obstacle (it sees through glass and over spills).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "glassbot/controller/observation.hpp"
#include "glassbot/controller/planner_options.hpp"
#include "glassbot/detector/glass_columns.hpp"

namespace glassbot::controller {

struct FloorSegment {
  Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();  // m
};

struct FloorEvidence {
  std::vector<FloorSegment> free;     // floor seen free along each segment
  std::vector<Eigen::Vector2d> hits;  // obstacles seen at these points
  void clear() {
    free.clear();
    hits.clear();
  }
};

// The point of the floor plane (robot frame, z = 0) seen at pixel (u, v) of the camera (pixel
// centres at integer coordinates); none when that ray does not descend (at or above the horizon).
std::optional<Eigen::Vector3d> FloorPoint(const CameraGeometry& camera, double u, double v);

// Camera evidence of one frame (robot frame). Each column of `columns` (scaled to the camera's
// pixels when its size differs) is a line on the floor, seen from the image's bottom edge up:
// with glass whose foot lies within camera_max_range_m, a hit at the foot and free floor up to
// free_margin_m short of it; without (or farther), free floor up to camera_max_range_m or as far
// as the image's top edge reaches; with glass down to the bottom row, nothing (its foot is
// nearer than the camera sees the floor: the grid remembers it from farther away). Appends to
// `out`.
void AddCameraEvidence(const detector::GlassColumns& columns, const CameraGeometry& camera,
                       const PlannerOptions& options, FloorEvidence& out);

// Laser evidence of one scan (robot frame): free from the mount to each reading, a hit at each
// reading shorter than the sensor's max range. Appends to `out`.
void AddLaserEvidence(const RangeScan& scan, const LaserGeometry& laser, FloorEvidence& out);

}  // namespace glassbot::controller
