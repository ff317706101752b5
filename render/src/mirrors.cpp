// Mirror planes of flat surfaces, reflections about them, cube-map face cameras and the
// per-frame choice of the planes worth a mirror pass.
#include "mirrors.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "glassbot/angles.hpp"

namespace glassbot::render::internal {

std::optional<Plane> FlatPlaneOf(const scenes::Mesh& mesh, double tolerance_m) {
  if (mesh.positions.size() < 3) return std::nullopt;
  // principal axes of the vertices: the flattest one is the normal of a flat mesh
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : mesh.positions) mean += p.cast<double>();
  mean /= static_cast<double>(mesh.positions.size());
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3f& p : mesh.positions) {
    const Eigen::Vector3d q = p.cast<double>() - mean;
    covariance += q * q.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0);  // smallest eigenvalue first
  if (!(solver.eigenvalues()(1) > 0.0)) return std::nullopt;    // a line or a point
  for (const Eigen::Vector3f& p : mesh.positions)
    if (std::abs(normal.dot(p.cast<double>() - mean)) > tolerance_m) return std::nullopt;
  return Plane(normal.x(), normal.y(), normal.z(), -normal.dot(mean));
}

Plane TopPlaneOf(const scenes::Mesh& mesh) {
  float top = -std::numeric_limits<float>::infinity();
  for (const Eigen::Vector3f& p : mesh.positions) top = std::max(top, p.z());
  return Plane(0.0, 0.0, 1.0, -static_cast<double>(top));
}

Plane Transformed(const Eigen::Isometry3d& X_WO, const Plane& plane_O) {
  const Eigen::Vector3d n_W = X_WO.linear() * plane_O.head<3>();
  const Eigen::Vector3d point_W = X_WO * (-plane_O.w() * plane_O.head<3>());
  return Plane(n_W.x(), n_W.y(), n_W.z(), -n_W.dot(point_W));
}

Eigen::Matrix4d MirrorMatrix(const Plane& plane) {
  const Eigen::Vector3d n = plane.head<3>();
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  M.topLeftCorner<3, 3>() -= 2.0 * n * n.transpose();
  M.topRightCorner<3, 1>() = -2.0 * plane.w() * n;
  return M;
}

Eigen::Matrix4d CubeFaceView(int face, const Eigen::Vector3d& centre) {
  // camera axes (x right = texel s, y down = texel t, z forward = the major axis) per face, as
  // the GL specification's cube-map face selection table defines s and t
  static const double kAxes[6][3][3] = {
      {{0, 0, -1}, {0, -1, 0}, {1, 0, 0}},  {{0, 0, 1}, {0, -1, 0}, {-1, 0, 0}},
      {{1, 0, 0}, {0, 0, 1}, {0, 1, 0}},    {{1, 0, 0}, {0, 0, -1}, {0, -1, 0}},
      {{1, 0, 0}, {0, -1, 0}, {0, 0, 1}},   {{-1, 0, 0}, {0, -1, 0}, {0, 0, -1}},
  };
  Eigen::Matrix3d R_CW;
  for (int row = 0; row < 3; ++row)
    for (int col = 0; col < 3; ++col) R_CW(row, col) = kAxes[face][row][col];
  Eigen::Matrix4d X_CW = Eigen::Matrix4d::Identity();
  X_CW.topLeftCorner<3, 3>() = R_CW;
  X_CW.topRightCorner<3, 1>() = -R_CW * centre;
  return X_CW;
}

std::vector<MirrorGroup> SelectMirrors(const std::vector<MirrorCandidate>& candidates,
                                       const CameraModel& camera, const Eigen::Isometry3d& X_CW,
                                       double near_m, int max_groups) {
  const Eigen::Vector3d eye_W = X_CW.inverse().translation();
  const Eigen::AlignedBox2d frame(Eigen::Vector2d::Zero(),
                                  Eigen::Vector2d(camera.width, camera.height));
  const double cos_tolerance = std::cos(0.5 * kDegToRad);
  std::vector<MirrorGroup> groups;
  for (const MirrorCandidate& candidate : candidates) {
    Plane plane = candidate.plane_W;
    const double eye_side = plane.head<3>().dot(eye_W) + plane.w();
    if (std::abs(eye_side) < 1e-3) continue;
    if (eye_side < 0) plane = -plane;
    // the screen rectangle of the box's corners, or the whole frame if one is behind the eye
    Eigen::AlignedBox2d roi;
    for (int i = 0; i < 8; ++i) {
      const Eigen::Vector3d p_C =
          X_CW * candidate.box_W.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i));
      if (p_C.z() <= near_m) {
        roi = frame;
        break;
      }
      roi.extend(camera.Project(p_C));
    }
    roi = roi.intersection(frame);
    if (roi.isEmpty() || roi.volume() <= 0.0) continue;
    auto same = std::find_if(groups.begin(), groups.end(), [&](const MirrorGroup& g) {
      return g.plane_W.head<3>().dot(plane.head<3>()) > cos_tolerance &&
             std::abs(g.plane_W.w() - plane.w()) < 0.01;
    });
    if (same == groups.end()) {
      groups.push_back({plane, roi, {candidate.object}});
    } else {
      same->roi_px.extend(roi);
      same->objects.push_back(candidate.object);
    }
  }
  std::stable_sort(groups.begin(), groups.end(), [](const MirrorGroup& a, const MirrorGroup& b) {
    return a.roi_px.volume() > b.roi_px.volume();
  });
  if (static_cast<int>(groups.size()) > max_groups) groups.resize(max_groups);
  return groups;
}

}  // namespace glassbot::render::internal
