// Whole-scene checks of the loader: point lights outside every opaque solid.
#include "scene_checks.hpp"

#include <sstream>

#include "glassbot/error.hpp"

namespace glassbot::scenes::internal {
namespace {

// Whether p_O (object frame) is strictly inside the object's solid: the mesh's box, narrowed to
// the round shape for cylinders and spheres (their tessellation lies within it).
bool Inside(const Object& object, const Eigen::Vector3d& p_O) {
  if (!object.mesh || object.mesh->positions.empty() || object.shape == Shape::kPlane) return false;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const Eigen::Vector3f& q : object.mesh->positions) {
    lo = lo.cwiseMin(q.cast<double>());
    hi = hi.cwiseMax(q.cast<double>());
  }
  if ((p_O.array() <= lo.array()).any() || (p_O.array() >= hi.array()).any()) return false;
  const Eigen::Vector3d c = (lo + hi) / 2.0, r = (hi - lo) / 2.0;
  const Eigen::Vector3d d = (p_O - c).cwiseQuotient(r);
  if (object.shape == Shape::kCylinder) return d.head<2>().squaredNorm() < 1.0;
  if (object.shape == Shape::kSphere) return d.squaredNorm() < 1.0;
  return true;
}

}  // namespace

void CheckLights(const Scene& scene) {
  for (std::size_t i = 0; i < scene.lights.size(); ++i) {
    const Light& light = scene.lights[i];
    if (light.type != Light::Type::kPoint) continue;
    for (const Object& object : scene.objects) {
      if (scene.IsTransparent(object)) continue;  // a lamp in a glass shade is a lamp
      if (!Inside(object, object.pose.ToIsometry().inverse() * light.position)) continue;
      std::ostringstream out;
      out << scene.source_path << ": lights[" << i << "].position: [" << light.position.x() << ", "
          << light.position.y() << ", " << light.position.z() << "] is inside '" << object.name
          << "'; lights cast no shadows, so it would light the room through it: move it out";
      throw Error(out.str());
    }
  }
}

}  // namespace glassbot::scenes::internal
