// Primitive meshes are closed, outward-wound, of the requested size, with uvs in metres.
#include "glassbot/scenes/primitives.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <numbers>

#include "glassbot/error.hpp"
#include "mesh_checks.hpp"

namespace glassbot::scenes {
namespace {

using testing::ClosedAndOriented;
using testing::SignedVolume;
using testing::WellFormed;
using testing::WindingMatchesNormals;

constexpr double kPi = std::numbers::pi;

void ExpectBounds(const Mesh& mesh, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi) {
  const Eigen::AlignedBox3f box = Bounds(mesh);
  EXPECT_TRUE((box.min() - lo).norm() < 1e-5f) << box.min().transpose();
  EXPECT_TRUE((box.max() - hi).norm() < 1e-5f) << box.max().transpose();
}

// normals of a convex solid point away from an interior point
void ExpectOutwardFrom(const Mesh& mesh, const Eigen::Vector3f& inside) {
  for (std::size_t i = 0; i < mesh.positions.size(); ++i)
    ASSERT_GT(mesh.normals[i].dot(mesh.positions[i] - inside), 0.0f) << "vertex " << i;
}

TEST(MakeBoxTest, ClosedOutwardAndSized) {
  const Mesh box = MakeBox({0.02, 1.0, 1.5});  // a pane
  ASSERT_TRUE(WellFormed(box));
  EXPECT_EQ(box.positions.size(), 24u);
  EXPECT_EQ(box.indices.size(), 36u);
  EXPECT_TRUE(ClosedAndOriented(box));
  EXPECT_TRUE(WindingMatchesNormals(box));
  ExpectOutwardFrom(box, Eigen::Vector3f::Zero());
  ExpectBounds(box, {-0.01f, -0.5f, -0.75f}, {0.01f, 0.5f, 0.75f});
  EXPECT_NEAR(SignedVolume(box), 0.02 * 1.0 * 1.5, 1e-6);
}

TEST(MakeBoxTest, UvsAreMetresOfSurface) {
  const Mesh box = MakeBox({2.0, 3.0, 4.0});
  float max_u = 0.0f, max_v = 0.0f;
  for (const auto& uv : box.uvs) max_u = std::max(max_u, uv.x()), max_v = std::max(max_v, uv.y());
  // the largest face side is 4 m, so some uv reaches 4 and none exceeds it
  EXPECT_FLOAT_EQ(std::max(max_u, max_v), 4.0f);
}

TEST(MakeCylinderTest, StandsOnTheFloorClosedAndOutward) {
  const Mesh cyl = MakeCylinder(0.1, 0.3, 24);
  ASSERT_TRUE(WellFormed(cyl));
  EXPECT_TRUE(ClosedAndOriented(cyl));
  EXPECT_TRUE(WindingMatchesNormals(cyl));
  ExpectOutwardFrom(cyl, {0.0f, 0.0f, 0.15f});
  ExpectBounds(cyl, {-0.1f, -0.1f, 0.0f}, {0.1f, 0.1f, 0.3f});
  // an inscribed 24-gon prism: area 0.5 n r^2 sin(2 pi / n)
  EXPECT_NEAR(SignedVolume(cyl), 0.5 * 24 * 0.01 * std::sin(2 * kPi / 24) * 0.3, 1e-6);
}

TEST(MakeSphereTest, CentredClosedAndOutward) {
  const Mesh sphere = MakeSphere(0.5, 32);
  ASSERT_TRUE(WellFormed(sphere));
  EXPECT_TRUE(ClosedAndOriented(sphere));
  EXPECT_TRUE(WindingMatchesNormals(sphere));
  ExpectOutwardFrom(sphere, Eigen::Vector3f::Zero());
  ExpectBounds(sphere, Eigen::Vector3f::Constant(-0.5f), Eigen::Vector3f::Constant(0.5f));
  EXPECT_NEAR(SignedVolume(sphere), 4.0 / 3.0 * kPi * 0.125, 0.02);  // tessellation is inside
  EXPECT_LT(SignedVolume(sphere), 4.0 / 3.0 * kPi * 0.125);
  for (std::size_t i = 0; i < sphere.positions.size(); ++i)
    EXPECT_NEAR(sphere.normals[i].dot(sphere.positions[i].normalized()), 1.0f, 1e-4f);
}

TEST(MakePlaneTest, FacesUpAndIsSized) {
  const Mesh plane = MakePlane({4.0, 2.0});
  ASSERT_TRUE(WellFormed(plane));
  EXPECT_TRUE(WindingMatchesNormals(plane));
  for (const auto& n : plane.normals) EXPECT_EQ(n, Eigen::Vector3f::UnitZ());
  ExpectBounds(plane, {-2.0f, -1.0f, 0.0f}, {2.0f, 1.0f, 0.0f});
  EXPECT_FALSE(ClosedAndOriented(plane));  // one-sided: open by design
}

TEST(MakeLatheTest, BottleProfileIsClosedWithCrispBaseAndSmoothShoulder) {
  // base rim (sharp 90 deg corner to the floor cap), straight body, gentle shoulder, neck
  const std::vector<Eigen::Vector2d> profile = {
      {0.04, 0.0}, {0.04, 0.16}, {0.035, 0.19}, {0.02, 0.21}, {0.014, 0.23}, {0.014, 0.26}};
  const Mesh bottle = MakeLathe(profile, 24);
  ASSERT_TRUE(WellFormed(bottle));
  EXPECT_TRUE(ClosedAndOriented(bottle));
  EXPECT_TRUE(WindingMatchesNormals(bottle));
  ExpectBounds(bottle, {-0.04f, -0.04f, 0.0f}, {0.04f, 0.04f, 0.26f});
  EXPECT_GT(SignedVolume(bottle), 0.0);
  // the base rim keeps the side normal horizontal right at z = 0
  bool saw_horizontal_rim = false;
  for (std::size_t i = 0; i < bottle.positions.size(); ++i)
    if (bottle.positions[i].z() == 0.0f && std::abs(bottle.normals[i].z()) < 1e-6f)
      saw_horizontal_rim = true;
  EXPECT_TRUE(saw_horizontal_rim);
}

TEST(MakeLatheTest, HollowVaseWithInnerWallIsClosedAndOrientedBothSides) {
  // outside up, over the lip, inside down to the axis: a solid shell with a cavity
  const std::vector<Eigen::Vector2d> profile = {{0.06, 0.0},  {0.08, 0.15}, {0.05, 0.3},
                                                {0.045, 0.3}, {0.075, 0.15}, {0.055, 0.01},
                                                {0.0, 0.01}};
  const Mesh vase = MakeLathe(profile, 32);
  ASSERT_TRUE(WellFormed(vase));
  EXPECT_TRUE(ClosedAndOriented(vase));
  EXPECT_TRUE(WindingMatchesNormals(vase));
  // the shell is much smaller than the solid of the outer profile alone
  EXPECT_GT(SignedVolume(vase), 0.0);
  EXPECT_LT(SignedVolume(vase), 0.5 * kPi * 0.07 * 0.07 * 0.3);
  // inner-wall normals point towards the axis (into the cavity, out of the glass)
  bool inward = false;
  for (std::size_t i = 0; i < vase.positions.size(); ++i) {
    const Eigen::Vector3f& p = vase.positions[i];
    const float r = std::hypot(p.x(), p.y());
    if (std::abs(r - 0.075f) < 1e-4f && std::abs(p.z() - 0.15f) < 1e-4f) {
      const Eigen::Vector3f radial(p.x() / r, p.y() / r, 0.0f);
      inward = inward || vase.normals[i].dot(radial) < -0.5f;
    }
  }
  EXPECT_TRUE(inward);
}

TEST(PrimitivesTest, BadSizesThrowNamingTheArgument) {
  auto message = [](auto&& make) {
    try {
      make();
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message([] { MakeBox({1.0, -1.0, 1.0}); }), ::testing::HasSubstr("box size y"));
  EXPECT_THAT(message([] { MakeCylinder(std::nan(""), 1.0); }),
              ::testing::HasSubstr("cylinder radius"));
  EXPECT_THAT(message([] { MakeSphere(1.0, 2); }), ::testing::HasSubstr("segments"));
  EXPECT_THAT(message([] { MakePlane({0.0, 1.0}); }), ::testing::HasSubstr("plane size x"));
  EXPECT_THAT(message([] { MakeLathe({{0.1, 0.0}}); }), ::testing::HasSubstr("at least 2"));
  EXPECT_THAT(message([] { MakeLathe({{0.1, 0.0}, {-0.1, 1.0}}); }),
              ::testing::HasSubstr("profile[1]"));
}

}  // namespace
}  // namespace glassbot::scenes
