// Floor-plane footprints: hulls of projected meshes and the distances clearances are made of.
#include "footprint.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace glassbot::sim::internal {
namespace {

TEST(FootprintTest, HullOfABoxIsItsFourFloorCorners) {
  std::vector<Eigen::Vector3d> box;
  for (int i = 0; i < 8; ++i)
    box.emplace_back(i & 1 ? 1.0 : -1.0, i & 2 ? 0.5 : -0.5, i & 4 ? 2.0 : 0.0);
  box.emplace_back(0.0, 0.0, 1.0);  // an interior point is dropped
  const Polygon hull = ConvexHull(box);
  ASSERT_EQ(hull.size(), 4u);
  double area = 0;  // shoelace: positive = counter-clockwise
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_NEAR(area / 2, 2.0, 1e-12);
}

TEST(FootprintTest, DistanceBetweenSeparateOverlappingAndDegeneratePolygons) {
  const Polygon unit = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Polygon right = unit;
  for (auto& p : right) p.x() += 3.0;
  EXPECT_NEAR(PolygonDistance(unit, right), 2.0, 1e-12);
  Polygon overlap = unit;
  for (auto& p : overlap) p += Eigen::Vector2d(0.5, 0.5);
  EXPECT_EQ(PolygonDistance(unit, overlap), 0.0);
  const Polygon inner = {{0.4, 0.4}, {0.6, 0.4}, {0.5, 0.6}};
  EXPECT_EQ(PolygonDistance(unit, inner), 0.0);  // one inside the other
  // a pane seen from above degenerates to a segment
  const Polygon pane = {{2.0, -1.0}, {2.0, 1.0}};
  EXPECT_NEAR(PolygonDistance(unit, pane), 1.0, 1e-12);
  // a diagonal gap, corner to corner
  Polygon corner = unit;
  for (auto& p : corner) p += Eigen::Vector2d(2.0, 2.0);
  EXPECT_NEAR(PolygonDistance(unit, corner), std::sqrt(2.0), 1e-12);
  EXPECT_TRUE(std::isinf(PolygonDistance(unit, {})));
}

}  // namespace
}  // namespace glassbot::sim::internal
