// Primitive tessellation. Every round shape is a surface of revolution built from rings of
// vertices, so the cylinder, sphere and lathe share one code path and one winding rule.
#include "glassbot/scenes/primitives.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <string>

#include "glassbot/angles.hpp"
#include "glassbot/error.hpp"

namespace glassbot::scenes {
namespace internal {
namespace {

// profile corners sharper than this get split normals (a crisp rim)
constexpr double kCreaseAngleDeg = 40.0;

void RequirePositive(double value, const char* what) {
  if (!std::isfinite(value) || value <= 0.0) {
    std::ostringstream out;
    out << what << " must be finite and > 0, got " << value;
    throw Error(out.str());
  }
}

void RequireSegments(int segments, int minimum, const char* what) {
  if (segments < minimum) {
    std::ostringstream out;
    out << what << ": segments must be >= " << minimum << ", got " << segments;
    throw Error(out.str());
  }
}

std::uint32_t AddVertex(Mesh& mesh, const Eigen::Vector3f& p, const Eigen::Vector3f& n,
                        const Eigen::Vector2f& uv) {
  mesh.positions.push_back(p);
  mesh.normals.push_back(n);
  mesh.uvs.push_back(uv);
  return static_cast<std::uint32_t>(mesh.positions.size() - 1);
}

void AddTriangle(Mesh& mesh, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  mesh.indices.insert(mesh.indices.end(), {a, b, c});
}

// One circle of vertices of a surface of revolution: a profile point and its normal in the
// (r, z) half-plane, and its v coordinate (arc length along the profile).
struct Ring {
  double r, z;    // m
  double nr, nz;  // unit normal in the (r, z) half-plane
  double v;       // m
};

// Cosine and sine of the j-th of `segments` angles; j == segments wraps to exactly 0 so the
// seam vertices coincide bit for bit with the first column.
Eigen::Vector2d Direction(int j, int segments) {
  if (j % segments == 0) return {1.0, 0.0};
  const double theta = 2.0 * std::numbers::pi * j / segments;
  return {std::cos(theta), std::sin(theta)};
}

// Emits the vertices of `ring` (segments + 1 columns, the seam duplicated for u) and returns
// the index of its first vertex.
std::uint32_t EmitRing(Mesh& mesh, const Ring& ring, int segments, double u_radius) {
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.positions.size());
  for (int j = 0; j <= segments; ++j) {
    const Eigen::Vector2d d = Direction(j, segments);
    const double u = 2.0 * std::numbers::pi * j / segments * u_radius;
    AddVertex(mesh,
              Eigen::Vector3d(ring.r * d.x(), ring.r * d.y(), ring.z).cast<float>(),
              Eigen::Vector3d(ring.nr * d.x(), ring.nr * d.y(), ring.nz).normalized().cast<float>(),
              Eigen::Vector2d(u, ring.v).cast<float>());
  }
  return first;
}

// Connects ring `a` to ring `b` (in profile order). Quads are split into two triangles; the
// one that would collapse onto the axis (radius 0) is dropped.
void EmitBand(Mesh& mesh, const Ring& ra, std::uint32_t a0, const Ring& rb, std::uint32_t b0,
              int segments) {
  for (int j = 0; j < segments; ++j) {
    const std::uint32_t a = a0 + j, b = a0 + j + 1, c = b0 + j + 1, d = b0 + j;
    // (theta direction) x (profile tangent) is the outward normal, so a -> b -> c is CCW
    if (ra.r > 0.0) AddTriangle(mesh, a, b, c);
    if (rb.r > 0.0) AddTriangle(mesh, a, c, d);
  }
}

// A flat disc closing a profile end at height z, facing +z (`up`) or -z.
void EmitCap(Mesh& mesh, double r, double z, bool up, int segments) {
  const Eigen::Vector3f n(0.0f, 0.0f, up ? 1.0f : -1.0f);
  const std::uint32_t centre = AddVertex(mesh, Eigen::Vector3f(0.0f, 0.0f, float(z)), n,
                                         Eigen::Vector2f(float(r), float(r)));
  const std::uint32_t first = static_cast<std::uint32_t>(mesh.positions.size());
  for (int j = 0; j < segments; ++j) {
    const Eigen::Vector2d d = Direction(j, segments);
    const Eigen::Vector3d p(r * d.x(), r * d.y(), z);
    AddVertex(mesh, p.cast<float>(), n, Eigen::Vector2d(p.x() + r, p.y() + r).cast<float>());
  }
  for (int j = 0; j < segments; ++j) {
    const std::uint32_t p = first + j, q = first + (j + 1) % segments;
    if (up)
      AddTriangle(mesh, centre, p, q);
    else
      AddTriangle(mesh, centre, q, p);
  }
}

// Rings in profile order, consecutive pairs listed in `bands` get connected.
Mesh Revolve(const std::vector<Ring>& rings, const std::vector<std::pair<int, int>>& bands,
             int segments, double u_radius) {
  Mesh mesh;
  std::vector<std::uint32_t> first(rings.size());
  for (std::size_t i = 0; i < rings.size(); ++i)
    first[i] = EmitRing(mesh, rings[i], segments, u_radius);
  for (const auto& [a, b] : bands)
    EmitBand(mesh, rings[a], first[a], rings[b], first[b], segments);
  return mesh;
}

}  // namespace
}  // namespace internal

Mesh MakeBox(const Eigen::Vector3d& size) {
  internal::RequirePositive(size.x(), "box size x");
  internal::RequirePositive(size.y(), "box size y");
  internal::RequirePositive(size.z(), "box size z");
  const Eigen::Vector3d half = size / 2.0;
  // (normal axis, sign, u axis, v axis) with e_u x e_v = normal, so corners in (u, v) order
  // (-,-), (+,-), (+,+), (-,+) are counter-clockwise seen from outside
  struct Face {
    int axis;
    double sign;
    int u, v;
  };
  constexpr Face kFaces[6] = {{0, +1, 1, 2}, {0, -1, 2, 1}, {1, +1, 2, 0},
                              {1, -1, 0, 2}, {2, +1, 0, 1}, {2, -1, 1, 0}};
  constexpr double kCorners[4][2] = {{-1, -1}, {+1, -1}, {+1, +1}, {-1, +1}};
  Mesh mesh;
  for (const Face& f : kFaces) {
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    n[f.axis] = static_cast<float>(f.sign);
    const std::uint32_t first = static_cast<std::uint32_t>(mesh.positions.size());
    for (const auto& c : kCorners) {
      Eigen::Vector3d p;
      p[f.axis] = f.sign * half[f.axis];
      p[f.u] = c[0] * half[f.u];
      p[f.v] = c[1] * half[f.v];
      const Eigen::Vector2d uv(p[f.u] + half[f.u], p[f.v] + half[f.v]);
      internal::AddVertex(mesh, p.cast<float>(), n, uv.cast<float>());
    }
    internal::AddTriangle(mesh, first, first + 1, first + 2);
    internal::AddTriangle(mesh, first, first + 2, first + 3);
  }
  return mesh;
}

Mesh MakeCylinder(double radius, double height, int segments) {
  internal::RequirePositive(radius, "cylinder radius");
  internal::RequirePositive(height, "cylinder height");
  internal::RequireSegments(segments, 3, "cylinder");
  return MakeLathe({{radius, 0.0}, {radius, height}}, segments);
}

Mesh MakeSphere(double radius, int segments) {
  internal::RequirePositive(radius, "sphere radius");
  internal::RequireSegments(segments, 4, "sphere");
  const int stacks = std::max(2, segments / 2);
  std::vector<internal::Ring> rings;
  std::vector<std::pair<int, int>> bands;
  for (int k = 0; k <= stacks; ++k) {
    const double phi = -std::numbers::pi / 2 + std::numbers::pi * k / stacks;
    // exact zeros at the poles so the triangles there collapse onto one point
    const double c = (k == 0 || k == stacks) ? 0.0 : std::cos(phi);
    const double s = k == 0 ? -1.0 : k == stacks ? 1.0 : std::sin(phi);
    rings.push_back({radius * c, radius * s, c, s, radius * (phi + std::numbers::pi / 2)});
    if (k > 0) bands.emplace_back(k - 1, k);
  }
  return internal::Revolve(rings, bands, segments, radius);
}

Mesh MakePlane(const Eigen::Vector2d& size) {
  internal::RequirePositive(size.x(), "plane size x");
  internal::RequirePositive(size.y(), "plane size y");
  const Eigen::Vector2d half = size / 2.0;
  Mesh mesh;
  const Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
  constexpr double kCorners[4][2] = {{-1, -1}, {+1, -1}, {+1, +1}, {-1, +1}};
  for (const auto& c : kCorners) {
    const Eigen::Vector2d p(c[0] * half.x(), c[1] * half.y());
    internal::AddVertex(mesh, Eigen::Vector3f(float(p.x()), float(p.y()), 0.0f), n,
                        (p + half).cast<float>());
  }
  internal::AddTriangle(mesh, 0, 1, 2);
  internal::AddTriangle(mesh, 0, 2, 3);
  return mesh;
}

Mesh MakeLathe(const std::vector<Eigen::Vector2d>& profile, int segments) {
  using internal::Ring;
  internal::RequireSegments(segments, 3, "lathe");
  if (profile.size() < 2)
    throw Error("lathe profile needs at least 2 points, got " + std::to_string(profile.size()));
  double r_max = 0.0;
  for (std::size_t i = 0; i < profile.size(); ++i) {
    const Eigen::Vector2d& p = profile[i];
    if (!p.allFinite() || p.x() < 0.0) {
      std::ostringstream out;
      out << "lathe profile[" << i << "] = (" << p.x() << ", " << p.y()
          << "): radius must be >= 0 and both finite";
      throw Error(out.str());
    }
    if (i > 0 && (p - profile[i - 1]).norm() < 1e-9)
      throw Error("lathe profile[" + std::to_string(i) + "] repeats the previous point");
    r_max = std::max(r_max, p.x());
  }
  if (r_max <= 0.0) throw Error("lathe profile lies on the axis (all radii 0)");

  // segment normals: the tangent turned clockwise in the (r, z) plane points outward
  const std::size_t n_seg = profile.size() - 1;
  std::vector<Eigen::Vector2d> seg_normal(n_seg);
  std::vector<double> arc(profile.size(), 0.0);
  for (std::size_t s = 0; s < n_seg; ++s) {
    const Eigen::Vector2d t = profile[s + 1] - profile[s];
    seg_normal[s] = Eigen::Vector2d(t.y(), -t.x()).normalized();
    arc[s + 1] = arc[s] + t.norm();
  }
  const double cos_crease = std::cos(internal::kCreaseAngleDeg * kDegToRad);
  auto smooth_at = [&](std::size_t i) {  // interior point i joins segments i-1 and i
    return i > 0 && i < n_seg && seg_normal[i - 1].dot(seg_normal[i]) >= cos_crease;
  };
  auto make_ring = [&](std::size_t i, Eigen::Vector2d n) {
    // on the axis the only rotation-invariant normal is along the axis
    if (profile[i].x() == 0.0) n = Eigen::Vector2d(0.0, n.y() >= 0.0 ? 1.0 : -1.0);
    return Ring{profile[i].x(), profile[i].y(), n.x(), n.y(), arc[i]};
  };

  std::vector<Ring> rings;
  std::vector<std::pair<int, int>> bands;
  for (std::size_t s = 0; s < n_seg; ++s) {
    int start;
    if (smooth_at(s)) {
      start = static_cast<int>(rings.size()) - 1;  // shared with the previous segment's end
    } else {
      rings.push_back(make_ring(s, seg_normal[s]));
      start = static_cast<int>(rings.size()) - 1;
    }
    const Eigen::Vector2d n_end =
        smooth_at(s + 1) ? (seg_normal[s] + seg_normal[s + 1]).normalized() : seg_normal[s];
    rings.push_back(make_ring(s + 1, n_end));
    bands.emplace_back(start, static_cast<int>(rings.size()) - 1);
  }
  Mesh mesh = internal::Revolve(rings, bands, segments, r_max);
  if (profile.front().x() > 0.0)
    internal::EmitCap(mesh, profile.front().x(), profile.front().y(), false, segments);
  if (profile.back().x() > 0.0)
    internal::EmitCap(mesh, profile.back().x(), profile.back().y(), true, segments);
  return mesh;
}

Eigen::AlignedBox3f Bounds(const Mesh& mesh) {
  Eigen::AlignedBox3f box;  // default-constructed: empty
  for (const Eigen::Vector3f& p : mesh.positions) box.extend(p);
  return box;
}

}  // namespace glassbot::scenes
