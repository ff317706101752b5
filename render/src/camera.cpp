// Pinhole intrinsics from a field of view, and the projection every test compares renders with.
#include "glassbot/render/camera.hpp"

#include <cmath>
#include <string>

#include "glassbot/angles.hpp"
#include "glassbot/error.hpp"
#include "glassbot/scenes/scene.hpp"

namespace glassbot::render {

CameraModel CameraModel::FromFov(int width, int height, double hfov_deg) {
  if (width <= 0 || height <= 0)
    throw Error("camera: size " + std::to_string(width) + "x" + std::to_string(height) +
                " must be positive");
  if (!(hfov_deg > 0.0 && hfov_deg < 180.0))
    throw Error("camera: hfov_deg " + std::to_string(hfov_deg) + " must be in (0, 180)");
  CameraModel camera;
  camera.width = width;
  camera.height = height;
  // the image spans [-0.5, width - 0.5] in pixel coordinates, so half its width is width / 2
  camera.fx = 0.5 * width / std::tan(0.5 * hfov_deg * kDegToRad);
  camera.fy = camera.fx;
  camera.cx = 0.5 * (width - 1);
  camera.cy = 0.5 * (height - 1);
  return camera;
}

CameraModel CameraModel::FromSpec(const scenes::CameraSpec& spec) {
  return FromFov(spec.width, spec.height, spec.hfov_deg);
}

Eigen::Vector2d CameraModel::Project(const Eigen::Vector3d& p_C) const {
  return {fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy};
}

void CameraModel::Validate() const {
  if (width <= 0) throw Error("camera: width " + std::to_string(width) + " must be > 0");
  if (height <= 0) throw Error("camera: height " + std::to_string(height) + " must be > 0");
  if (!(fx > 0.0) || !std::isfinite(fx))
    throw Error("camera: fx " + std::to_string(fx) + " must be finite and > 0");
  if (!(fy > 0.0) || !std::isfinite(fy))
    throw Error("camera: fy " + std::to_string(fy) + " must be finite and > 0");
  if (!std::isfinite(cx)) throw Error("camera: cx must be finite");
  if (!std::isfinite(cy)) throw Error("camera: cy must be finite");
}

}  // namespace glassbot::render
