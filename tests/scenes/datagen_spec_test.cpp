// Data-generation specs: the shipped train and test specs load and share nothing the test split
// must not have seen; samples are pure functions of (spec, seed, index); bad specs are one Error
// naming the file, line, key and value.
#include "glassbot/scenes/datagen_spec.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include <nlohmann/json.hpp>

#include "glassbot/error.hpp"
#include "glassbot/scenes/fittings.hpp"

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

std::string SpecErrorOf(const std::string& text) {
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
      if (o.role == Role::kStructure && o.fitting == Fitting::kNone) {
        EXPECT_EQ(s.scene.materials[o.material].name.rfind("datagen_", 0), 0u) << o.name;
      }
  }
  // a shape's own distance range overrides the section's
  const DatagenSpec near = ParseDatagenSpec(
      Edit("scale: [1.0, 1.5]}", "scale: [1.0, 1.5], distance: [0.5, 0.6]}"), "spec.yaml");
  EXPECT_EQ(near.glass.DistanceOf(GlassShape::kBottle).max, 0.6);
  EXPECT_EQ(near.glass.DistanceOf(GlassShape::kPane).max, 3.0);
  // p_none 1: negatives only
  const DatagenSpec negatives = ParseDatagenSpec(Edit("p_none: 0.0", "p_none: 1.0"), "spec.yaml");
  for (int i = 0; i < 5; ++i) EXPECT_TRUE(SampleDatagen(negatives, 1, i).glass_objects.empty());
}

// kSpec with every fitting certain and an empty frame in every view without glass
std::string WithFittings(const std::string& spec = kSpec) {
  std::string text = spec;
  const std::string glass = "glass:\n";
  text.insert(text.find(glass) + glass.size(), R"(  p_empty_frame: 1.0
  fittings:
    frame: {p: 1.0, p_sill: 0.5, face_width: [0.03, 0.08], depth: [0.05, 0.12]}
    mullions: {p: 1.0, count: [1, 3]}
    transoms: {p: 1.0}
    floor_channel: {p: 1.0}
    clamps: {p: 1.0, p_top: 0.5}
    handle: {p: 1.0, types: [pull_bar, knob, push_plate]}
)");
  return text;
}

// the meta of a sample without what fittings add to it
nlohmann::json WithoutFittings(const std::string& meta_json) {
  nlohmann::json meta = nlohmann::json::parse(meta_json);
  for (auto& glass : meta["glass"]) glass.erase("fittings");
  meta.erase("empty_frame");
  return meta;
}

TEST(DatagenFittingsTest, FittingsChangeNoOtherDrawOfAView) {
  const DatagenSpec plain = ParseDatagenSpec(Edit("p_none: 0.0", "p_none: 0.3"), "spec.yaml");
  const DatagenSpec fitted =
      ParseDatagenSpec(WithFittings(Edit("p_none: 0.0", "p_none: 0.3")), "spec.yaml");
  int parts = 0, empty_frames = 0;
  for (int i = 0; i < 30; ++i) {
    const DatagenSample a = SampleDatagen(plain, 5, i), b = SampleDatagen(fitted, 5, i);
    EXPECT_EQ(WithoutFittings(a.meta_json), WithoutFittings(b.meta_json)) << i;
    EXPECT_TRUE(a.X_WC.isApprox(b.X_WC)) << i;
    EXPECT_EQ(a.noise_seed, b.noise_seed) << i;
    EXPECT_EQ(a.glass_objects, b.glass_objects) << i;
    // every object of the plain view is in the fitted one, where it was, as it was
    ASSERT_LE(a.scene.objects.size(), b.scene.objects.size());
    for (std::size_t k = 0; k < a.scene.objects.size(); ++k) {
      const Object &x = a.scene.objects[k], &y = b.scene.objects[k];
      EXPECT_EQ(x.name, y.name);
      EXPECT_TRUE(x.pose.ToIsometry().isApprox(y.pose.ToIsometry())) << x.name;
      EXPECT_TRUE(x.size.isApprox(y.size)) << x.name;
      EXPECT_EQ(a.scene.materials[x.material].name, b.scene.materials[y.material].name);
    }
    for (std::size_t k = a.scene.objects.size(); k < b.scene.objects.size(); ++k) {
      const Object& o = b.scene.objects[k];
      EXPECT_NE(o.fitting, Fitting::kNone) << o.name;
      EXPECT_EQ(o.role, Role::kStructure) << o.name;
      EXPECT_FALSE(b.scene.IsTransparent(o)) << o.name;
      ++parts;
      empty_frames += o.name.rfind("empty_frame/", 0) == 0;
    }
    // a pane carries what it was given, all of it fitting (MakeFittings would have thrown)
    for (int g : b.glass_objects) {
      const Object& glass = b.scene.objects[g];
      if (glass.shape == Shape::kPane) {
        EXPECT_TRUE(glass.fittings.Any()) << i;
      }
      EXPECT_FALSE(CheckFittings(glass).has_value()) << i;
    }
    if (b.glass_objects.empty()) {
      EXPECT_FALSE(nlohmann::json::parse(b.meta_json)["empty_frame"].is_null()) << i;
    }
  }
  EXPECT_GT(parts, 100);
  EXPECT_GT(empty_frames, 0);
  // and the fitted views are pure functions of (spec, seed, index) too
  EXPECT_EQ(SampleDatagen(fitted, 5, 7).meta_json, SampleDatagen(fitted, 5, 7).meta_json);
}

TEST(DatagenFittingsTest, GlassFreeViewsOfTheShippedSpecsKeepFramesWithoutGlass) {
  const DatagenSpec train = LoadDatagenSpec("scenes/datagen/train.yaml");
  const DatagenSpec test = LoadDatagenSpec("scenes/datagen/test.yaml");
  // the test split's partition keeps the glass door's frame, without its door and its handle
  for (const BaseScene& b : test.bases) {
    if (b.scene.name != "glass_door") continue;
    std::vector<std::string> fittings;
    for (const Object& o : b.scene.objects)
      if (o.fitting != Fitting::kNone) {
        fittings.push_back(o.name);
        EXPECT_TRUE(o.fitted_to.empty()) << o.name;
      }
    EXPECT_THAT(fittings, ::testing::ElementsAre("glass_door/frame_head",
                                                 "glass_door/frame_jamb_left",
                                                 "glass_door/frame_jamb_right"));
  }
  // empty frames of each split's own family: pane frames in training, door frames in the test
  for (const auto& [spec, family] : {std::pair{&train, "pane"}, std::pair{&test, "door"}}) {
    int frames = 0, negatives = 0;
    for (int i = 0; i < 80; ++i) {
      const DatagenSample s = SampleDatagen(*spec, 1, i);
      if (!s.glass_objects.empty()) continue;
      ++negatives;
      const nlohmann::json frame = nlohmann::json::parse(s.meta_json)["empty_frame"];
      if (frame.is_null()) continue;
      ++frames;
      EXPECT_EQ(frame["shape"], family);
    }
    EXPECT_GT(negatives, 5) << family;
    EXPECT_GT(frames, 0) << family;
    EXPECT_LT(frames, negatives) << family << ": some negatives have no frame";
  }
}

TEST(DatagenSpecTest, BadSpecsNameTheFileLineKeyAndValue) {
  // an unknown key, with a suggestion
  EXPECT_THAT(SpecErrorOf(Edit("p_none: 0.0", "p_nnoe: 0.0")),
              AllOf(HasSubstr("spec.yaml:7:3: glass.p_nnoe: unknown key 'p_nnoe'"),
                    HasSubstr("did you mean 'p_none'?")));
  // an empty range, min > max, an empty list
  EXPECT_THAT(SpecErrorOf(Edit("distance: [1.0, 3.0]", "distance: []")),
              HasSubstr("spec.yaml:10:13: glass.distance: empty range: expected [min, max]"));
  EXPECT_THAT(SpecErrorOf(Edit("distance: [1.0, 3.0]", "distance: [3.0, 1.0]")),
              AllOf(HasSubstr("spec.yaml:10:13: glass.distance: min > max"),
                    HasSubstr("got the list [3.0, 1.0]")));
  EXPECT_THAT(SpecErrorOf(Edit("textures: [tiles, wood]", "textures: []")),
              HasSubstr("floor.textures: empty list"));
  EXPECT_THAT(SpecErrorOf(Edit("hfov: [55, 65]", "hfov: [55, 650]")),
              HasSubstr("camera.hfov[1]: must be in [1, 170], got '650'"));
  EXPECT_THAT(SpecErrorOf(Edit("shapes: {pane: 1, bottle: 1}", "shapes: [pane, bottel]")),
              HasSubstr("glass.shapes[1]: expected one of pane, box, cylinder, bottle, vase, "
                        "door, spill (did you mean 'bottle'?)"));
  EXPECT_THAT(SpecErrorOf(Edit("count: [1, 2]", "count: [1, 2.5]")),
              HasSubstr("glass.count[1]: expected a whole number, got '2.5'"));
  // a mesh family without its meshes, a base scene that is not there, no bases at all
  EXPECT_THAT(SpecErrorOf(Edit("shapes: {pane: 1, bottle: 1}", "shapes: [pane, vase]")),
              HasSubstr("shape 'vase' needs its mesh files: glass.vase.mesh"));
  EXPECT_THAT(SpecErrorOf(Edit("scenes/datagen/layouts/office.yaml", "nope.yaml")),
              AllOf(HasSubstr("spec.yaml:3:13: bases[0].scene: "), HasSubstr("nope.yaml")));
  EXPECT_THAT(SpecErrorOf("bases: []\n"), HasSubstr("spec.yaml:1:8: bases: empty list"));
  // fittings: a misspelt one, a depth the glass would stick out of, an unknown handle
  EXPECT_THAT(SpecErrorOf(Edit("p_none: 0.0", "p_none: 0.0\n  fittings: {mullion: {p: 0.5}}")),
              AllOf(HasSubstr("glass.fittings.mullion: unknown key"),
                    HasSubstr("did you mean 'mullions'?")));
  EXPECT_THAT(SpecErrorOf(Edit("p_none: 0.0",
                               "p_none: 0.0\n  fittings: {clamps: {p: 0.5, depth: [0.01, 0.3]}}")),
              AllOf(HasSubstr("glass.fittings.clamps.depth: min must exceed the largest pane "
                              "thickness (glass.pane.thickness max 0.015 m)"),
                    HasSubstr("got the list [0.01, 0.3]")));
  EXPECT_THAT(SpecErrorOf(Edit("p_none: 0.0",
                               "p_none: 0.0\n  fittings: {handle: {p: 1.5, types: [lever]}}")),
              HasSubstr("glass.fittings.handle.p: must be in [0, 1], got '1.5'"));
  EXPECT_THAT(
      SpecErrorOf(Edit("p_none: 0.0", "p_none: 0.0\n  fittings: {handle: {types: [lever]}}")),
      HasSubstr("glass.fittings.handle.types[0]: expected one of pull_bar, knob, push_plate"));
  EXPECT_THAT(SpecErrorOf("bases: [\n"), HasSubstr("malformed YAML"));
}

}  // namespace
}  // namespace glassbot::scenes
