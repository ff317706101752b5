// The pinhole camera of the renderer: intrinsics in the OpenCV convention (x right, y down,
// z forward; pixel centres at integer coordinates), no distortion.
#pragma once

#include <Eigen/Core>

namespace glassbot::scenes {
struct CameraSpec;
}

namespace glassbot::render {

struct CameraModel {
  int width = 320, height = 240;          // pixels, > 0
  double fx = 0, fy = 0, cx = 0, cy = 0;  // pixels, OpenCV convention; fx, fy > 0

  // Square pixels, principal point at the image centre ((width - 1) / 2, (height - 1) / 2).
  // Throws Error if a size is not positive or hfov_deg is outside (0, 180).
  static CameraModel FromFov(int width, int height, double hfov_deg);
  // The camera a scene's robot carries (its size and horizontal field of view).
  static CameraModel FromSpec(const scenes::CameraSpec& spec);

  // Pixel (u, v) of a point in the camera frame; p_C.z() must be > 0 (not checked).
  Eigen::Vector2d Project(const Eigen::Vector3d& p_C) const;

  // Throws Error naming the field if a size or focal length is not positive or a value is NaN.
  void Validate() const;
};

}  // namespace glassbot::render
