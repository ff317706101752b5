// Data-generation specs: the shipped train and test specs load and share nothing the test split
// must not have seen; samples are pure functions of (spec, seed, index); bad specs are one Error
// naming the file, line, key and value.
#include "glassbot/scenes/datagen_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "glassbot/error.hpp"

namespace glassbot::scenes {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

// A small spec on the office layout; tests edit one line of it. Paths resolve against the
// source root (tests run there).
constexpr const char* kSpec = R"(image: {width: 160, height: 120}
bases:
  - {scene: scenes/datagen/layouts/office.yaml}
floor: {textures: [tiles, wood], variants: 2, scale: [0.4, 0.8]}
walls: {textures: none}
glass:
  p_none: 0.0
  count: [1, 2]
  shapes: {pane: 1, bottle: 1}
  distance: [1.0, 3.0]
  bottle: {mesh: scenes/meshes/bottle.obj, scale: [1.0, 1.5]}
lights: {directional: 1, point: [0, 2]}
camera: {hfov: [55, 65]}
)";

std::string Edit(const std::string& from, const std::string& to) {
  std::string text = kSpec;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string ErrorOf(const std::string& text) {
  try {
    ParseDatagenSpec(text, "spec.yaml");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

TEST(DatagenSpecTest, TheTestSpecUsesNoLayoutShapeOrTextureOfTheTrainingSpec) {
  const DatagenSpec train = LoadDatagenSpec("scenes/datagen/train.yaml");
  const DatagenSpec test = LoadDatagenSpec("scenes/datagen/test.yaml");
  std::set<std::string> train_bases, train_textures;
  std::set<GlassShape> train_shapes(train.glass.shapes.begin(), train.glass.shapes.end());
  for (const BaseScene& b : train.bases) train_bases.insert(b.scene.name);
  for (const SurfaceSpec* s : {&train.floor, &train.walls, &train.distractors.surface})
    for (TextureKind k : s->textures)
      if (k != TextureKind::kNone) train_textures.insert(ToString(k));
  for (const BaseScene& b : test.bases) EXPECT_FALSE(train_bases.count(b.scene.name)) << b.path;
  for (GlassShape s : test.glass.shapes) EXPECT_FALSE(train_shapes.count(s)) << ToString(s);
  for (const SurfaceSpec* s : {&test.floor, &test.walls, &test.distractors.surface})
    for (TextureKind k : s->textures)
      EXPECT_FALSE(train_textures.count(ToString(k))) << ToString(k);
  // the bases keep only their structure: glass comes from the spec alone
  for (const DatagenSpec* spec : {&train, &test})
    for (const BaseScene& b : spec->bases)
      for (const Object& o : b.scene.objects) EXPECT_EQ(o.role, Role::kStructure) << o.name;
}

TEST(DatagenSpecTest, ASampleIsAPureFunctionOfSpecSeedAndIndex) {
  const DatagenSpec spec = ParseDatagenSpec(kSpec, "spec.yaml");
  const DatagenSample a = SampleDatagen(spec, 7, 3);
  EXPECT_EQ(a.name, "000003");
  EXPECT_EQ(SampleDatagen(spec, 7, 3).meta_json, a.meta_json);
  EXPECT_TRUE(SampleDatagen(spec, 7, 3).X_WC.isApprox(a.X_WC));
  // drawing other samples first changes nothing (each index has its own stream)
  for (int i = 0; i < 3; ++i) SampleDatagen(spec, 7, i);
  EXPECT_EQ(SampleDatagen(spec, 7, 3).meta_json, a.meta_json);
  EXPECT_NE(SampleDatagen(spec, 7, 4).meta_json, a.meta_json);
  EXPECT_NE(SampleDatagen(spec, 8, 3).meta_json, a.meta_json);
}

TEST(DatagenSpecTest, GlassIsPlacedOnTheFloorInFrontOfTheCameraWithTheSpecsMaterials) {
  const DatagenSpec spec = ParseDatagenSpec(kSpec, "spec.yaml");
  const Eigen::AlignedBox2d& floor = spec.bases[0].floor_bounds;
  for (int i = 0; i < 20; ++i) {
    const DatagenSample s = SampleDatagen(spec, 1, i);
    ASSERT_GE(s.glass_objects.size(), 1u);
    ASSERT_LE(s.glass_objects.size(), 2u);
    EXPECT_GE(s.scene.lights.size(), 1u);
    EXPECT_LE(s.scene.lights.size(), 3u);
    for (int g : s.glass_objects) {
      const Object& o = s.scene.objects[g];
      EXPECT_TRUE(s.scene.IsTransparent(o));
      EXPECT_TRUE(floor.contains(o.pose.xyz.head<2>())) << o.pose.xyz.transpose();
      // in front of the camera: positive depth along its optical axis
      const Eigen::Vector3d p_C = s.X_WC.inverse() * o.pose.xyz;
      EXPECT_GT(p_C.z(), 0.5) << i;
    }
    // every structure object got the view's floor or wall material, nothing else changed role
    for (const Object& o : s.scene.objects)
      if (o.role == Role::kStructure && o.name.rfind("glass", 0) != 0)
        EXPECT_EQ(s.scene.materials[o.material].name.rfind("datagen_", 0), 0u) << o.name;
  }
  // p_none 1: negatives only
  const DatagenSpec negatives = ParseDatagenSpec(Edit("p_none: 0.0", "p_none: 1.0"), "spec.yaml");
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(SampleDatagen(negatives, 1, i).glass_objects.empty());
}

TEST(DatagenSpecTest, BadSpecsNameTheFileLineKeyAndValue) {
  // an unknown key, with a suggestion
  EXPECT_THAT(ErrorOf(Edit("p_none: 0.0", "p_nnoe: 0.0")),
              AllOf(HasSubstr("spec.yaml:7:3: glass.p_nnoe: unknown key 'p_nnoe'"),
                    HasSubstr("did you mean 'p_none'?")));
  // an empty range, min > max, an empty list
  EXPECT_THAT(ErrorOf(Edit("distance: [1.0, 3.0]", "distance: []")),
              HasSubstr("spec.yaml:10:13: glass.distance: empty range: expected [min, max]"));
  EXPECT_THAT(ErrorOf(Edit("distance: [1.0, 3.0]", "distance: [3.0, 1.0]")),
              AllOf(HasSubstr("spec.yaml:10:13: glass.distance: min > max"),
                    HasSubstr("got the list [3.0, 1.0]")));
  EXPECT_THAT(ErrorOf(Edit("textures: [tiles, wood]", "textures: []")),
              HasSubstr("floor.textures: empty list"));
  EXPECT_THAT(ErrorOf(Edit("hfov: [55, 65]", "hfov: [55, 650]")),
              HasSubstr("camera.hfov[1]: must be in [1, 170], got '650'"));
  EXPECT_THAT(ErrorOf(Edit("shapes: {pane: 1, bottle: 1}", "shapes: [pane, bottel]")),
              HasSubstr("glass.shapes[1]: expected one of pane, box, cylinder, bottle, vase, "
                        "door, spill (did you mean 'bottle'?)"));
  EXPECT_THAT(ErrorOf(Edit("count: [1, 2]", "count: [1, 2.5]")),
              HasSubstr("glass.count[1]: expected a whole number, got '2.5'"));
  // a mesh family without its meshes, a base scene that is not there, no bases at all
  EXPECT_THAT(ErrorOf(Edit("shapes: {pane: 1, bottle: 1}", "shapes: [pane, vase]")),
              HasSubstr("shape 'vase' needs its mesh files: glass.vase.mesh"));
  EXPECT_THAT(ErrorOf(Edit("scenes/datagen/layouts/office.yaml", "nope.yaml")),
              AllOf(HasSubstr("spec.yaml:3:13: bases[0].scene: "), HasSubstr("nope.yaml")));
  EXPECT_THAT(ErrorOf("bases: []\n"), HasSubstr("spec.yaml:1:8: bases: empty list"));
  EXPECT_THAT(ErrorOf("bases: [\n"), HasSubstr("malformed YAML"));
}

}  // namespace
}  // namespace glassbot::scenes
