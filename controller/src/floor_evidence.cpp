// Camera and laser readings as free floor and obstacles on the floor plane (robot frame).
#include "glassbot/controller/floor_evidence.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "glassbot/error.hpp"

namespace glassbot::controller {
namespace {

void RequireCamera(bool ok, const char* field, double value) {
  if (!ok)
    throw Error("camera geometry " + std::string(field) + " = " + std::to_string(value) +
                " is invalid (sizes and focal lengths > 0, finite, camera above the floor)");
}

}  // namespace

void CameraGeometry::Validate() const {
  RequireCamera(width > 0, "width", width);
  RequireCamera(height > 0, "height", height);
  RequireCamera(std::isfinite(fx) && fx > 0, "fx", fx);
  RequireCamera(std::isfinite(fy) && fy > 0, "fy", fy);
  RequireCamera(std::isfinite(cx), "cx", cx);
  RequireCamera(std::isfinite(cy), "cy", cy);
  RequireCamera(X_RC.matrix().allFinite(), "X_RC", 0.0);
  RequireCamera(X_RC.translation().z() > 0, "X_RC.z", X_RC.translation().z());
}

void LaserGeometry::Validate() const {
  if (!(std::isfinite(max_range_m) && max_range_m > 0) || !p_RL.allFinite())
    throw Error("laser geometry max_range_m = " + std::to_string(max_range_m) +
                " must be > 0 (and the mount finite)");
}

std::optional<Eigen::Vector3d> FloorPoint(const CameraGeometry& camera, double u, double v) {
  const Eigen::Vector3d d_C((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
  const Eigen::Vector3d d_R = camera.X_RC.linear() * d_C;
  const Eigen::Vector3d o_R = camera.X_RC.translation();
  // a ray that does not descend meets the floor nowhere ahead
  if (!(d_R.z() < -1e-12)) return std::nullopt;
  Eigen::Vector3d p = o_R + (-o_R.z() / d_R.z()) * d_R;
  p.z() = 0.0;
  return p;
}

void AddCameraEvidence(const detector::GlassColumns& columns, const CameraGeometry& camera,
                       const PlannerOptions& options, FloorEvidence& out) {
  if (columns.width <= 0 || columns.height <= 0) return;
  GLASSBOT_CHECK(static_cast<int>(columns.lowest_row.size()) == columns.width);
  const double sx = static_cast<double>(camera.width) / columns.width;
  const double sy = static_cast<double>(camera.height) / columns.height;
  const Eigen::Vector2d c = camera.X_RC.translation().head<2>();
  const double range = options.camera_max_range_m;
  // pixel-centre coordinates: the image's bottom edge is at height - 0.5, its top at -0.5
  const double v_bottom = camera.height - 0.5, v_top = -0.5;
  auto within = [&](const Eigen::Vector2d& p) { return (p - c).norm() <= range; };
  // free floor from every stride-th column only: neighbouring columns are much closer than a
  // grid cell even at the range (every column's glass foot is still a hit)
  const int stride =
      std::max(1, static_cast<int>(options.grid_resolution_m * camera.fx / (range * sx)));

  for (int u = 0; u < columns.width; ++u) {
    const double uc = (u + 0.5) * sx - 0.5;
    const std::optional<Eigen::Vector3d> near3 = FloorPoint(camera, uc, v_bottom);
    if (!near3) continue;  // this column sees no floor at all
    const Eigen::Vector2d near = near3->head<2>();
    if (!within(near)) continue;

    // what lies below the lowest glass pixel (its lower edge) is floor seen free
    double v_limit = v_top;
    const int row = columns.lowest_row[u];
    // glass down to the image's bottom edge stands nearer than the floor the camera sees: its
    // foot is somewhere in the blind zone, not at the bottom edge's floor point (which lies
    // behind the glass); nothing is known of this column then
    if (row == columns.height - 1) continue;
    if (row >= 0) {
      v_limit = (row + 1) * sy - 0.5;
      if (const auto foot3 = FloorPoint(camera, uc, v_limit); foot3 && within(foot3->head<2>())) {
        const Eigen::Vector2d foot = foot3->head<2>();
        out.hits.push_back(foot);
        const double length = (foot - near).norm();
        if (u % stride == 0 && length > options.free_margin_m)
          out.free.push_back(
              {near, near + (foot - near) * ((length - options.free_margin_m) / length)});
        continue;
      }
    }
    // no glass within range: free as far as the column sees the floor, or to the range
    if (u % stride != 0) continue;
    if (const auto far3 = FloorPoint(camera, uc, v_limit); far3 && within(far3->head<2>())) {
      out.free.push_back({near, far3->head<2>()});
      continue;
    }
    // the column's floor line runs from `near` away from the camera; cut it at the range
    const std::optional<Eigen::Vector3d> next3 = FloorPoint(camera, uc, v_bottom - 1.0);
    if (!next3) continue;
    const Eigen::Vector2d e = (next3->head<2>() - near).normalized();
    const Eigen::Vector2d w = near - c;
    const double b = w.dot(e);
    const double s = -b + std::sqrt(std::max(0.0, b * b - (w.squaredNorm() - range * range)));
    out.free.push_back({near, near + s * e});
  }
}

void AddLaserEvidence(const RangeScan& scan, const LaserGeometry& laser, FloorEvidence& out) {
  GLASSBOT_CHECK_MSG(scan.bearing_rad.size() == scan.range_m.size(),
                     scan.bearing_rad.size() << " bearings, " << scan.range_m.size() << " ranges");
  for (std::size_t i = 0; i < scan.range_m.size(); ++i) {
    const double r = scan.range_m[i], b = scan.bearing_rad[i];
    if (!(r > 0) || !std::isfinite(b)) continue;  // no reading
    const bool hit = r < laser.max_range_m;
    const Eigen::Vector2d end =
        laser.p_RL + std::min(r, laser.max_range_m) * Eigen::Vector2d(std::cos(b), std::sin(b));
    out.free.push_back({laser.p_RL, end});
    if (hit) out.hits.push_back(end);
  }
}

}  // namespace glassbot::controller
