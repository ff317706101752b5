// The scene format: a complete small scene parses into the model; every kind of bad input is
// one Error that names the file, line, key path and value.
#include "glassbot/scenes/loader.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <numbers>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/scenes/mesh_io.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "temp_dir.hpp"

namespace glassbot::scenes {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;
using testing::TempDir;

// A small but complete scene; the bad-input tests edit one line of it.
constexpr const char* kScene = R"(description: a pane in a room
materials:
  - {name: tiles, texture: {kind: tiles, scale: 0.5, seed: 7}, specular: 0.3}
  - name: glass
    type: glass
    tint: [0.9, 0.95, 1.0]
    opacity: 0.2
    ior: 1.5
floor: {material: tiles, size: [8, 4]}
walls:
  - {from: [-1, 2], to: [7, 2], material: tiles, height: 2.4}
objects:
  - name: pane
    shape: pane
    width: 1.0
    height: 1.2
    pose: {xyz: [3, 0, 0.6], yaw: 90}
    material: glass
  - {name: ball, shape: sphere, radius: 0.2, pose: {xyz: [2, 1, 0.2]}, material: glass, physics: dynamic, mass: 1.5}
lights:
  - {type: point, position: [0, 0, 2.5], intensity: 0.8}
robot:
  start: {x: 0, y: 0, yaw: 0}
  camera: {width: 320, height: 240, hfov: 60, pitch: 15}
goal: {position: [6, 0], radius: 0.4}
time_limit: 40
)";

// kScene with the first occurrence of `from` replaced by `to`
std::string Edit(const std::string& from, const std::string& to) {
  std::string text = kScene;
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string SceneErrorOf(const std::string& text, const std::string& base_dir = ".") {
  try {
    ParseScene(text, "test.yaml", base_dir);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  return "no error";
}

TEST(ParseSceneTest, CompleteSceneFillsTheModel) {
  const Scene scene = ParseScene(kScene, "dir/small.yaml");
  EXPECT_EQ(scene.name, "small");
  EXPECT_EQ(scene.description, "a pane in a room");
  ASSERT_EQ(scene.materials.size(), 2u);
  EXPECT_FALSE(scene.materials[0].transparent);
  EXPECT_EQ(scene.materials[0].opaque.texture.kind, TextureKind::kTiles);
  EXPECT_EQ(scene.materials[0].opaque.texture.seed, 7u);
  EXPECT_EQ(scene.materials[0].opaque.color, Eigen::Vector3f::Ones());  // a texture brings its colours
  EXPECT_TRUE(scene.materials[1].transparent);
  EXPECT_FLOAT_EQ(scene.materials[1].glass.opacity, 0.2f);

  // floor and wall expand into structure objects, then the listed objects in order
  ASSERT_EQ(scene.objects.size(), 4u);
  const Object& floor = scene.objects[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.role, Role::kStructure);
  const Eigen::AlignedBox3f floor_box = Bounds(*floor.mesh);
  EXPECT_NEAR(floor.pose.xyz.z() + floor_box.max().z(), 0.0, 1e-6);  // top face at z = 0
  const Object& wall = scene.objects[1];
  EXPECT_EQ(wall.name, "wall0");
  EXPECT_NEAR(wall.size.x(), 8.0, 1e-12);
  EXPECT_NEAR(wall.pose.xyz.x(), 3.0, 1e-12);
  EXPECT_NEAR(wall.pose.xyz.z(), 1.2, 1e-12);

  const Object& pane = scene.objects[2];
  EXPECT_EQ(pane.shape, Shape::kPane);
  EXPECT_EQ(pane.role, Role::kObstacle);
  EXPECT_TRUE(scene.IsTransparent(pane));
  EXPECT_NEAR(pane.pose.yaw, std::numbers::pi / 2,
              1e-12);  // degrees in the file, radians in the model
  EXPECT_TRUE(pane.size.isApprox(Eigen::Vector3d(0.012, 1.0, 1.2)));
  EXPECT_TRUE(Bounds(*pane.mesh).sizes().isApprox(Eigen::Vector3f(0.012f, 1.0f, 1.2f)));

  const Object& ball = scene.objects[3];
  EXPECT_EQ(ball.physics, Physics::kDynamic);
  EXPECT_DOUBLE_EQ(ball.mass_kg, 1.5);
  for (const Object& o : scene.objects) ASSERT_TRUE(o.mesh) << o.name;

  ASSERT_EQ(scene.lights.size(), 1u);
  EXPECT_EQ(scene.lights[0].type, Light::Type::kPoint);
  EXPECT_FLOAT_EQ(scene.lights[0].intensity, 0.8f);
  EXPECT_DOUBLE_EQ(scene.goal.radius, 0.4);
  EXPECT_DOUBLE_EQ(scene.time_limit_s, 40.0);
  EXPECT_DOUBLE_EQ(scene.robot.camera.mount_pitch_deg, 15.0);
}

TEST(ParseSceneTest, TextureShorthandNamesEveryProceduralKind) {
  for (const std::string name :
       {"none", "tiles", "wood", "carpet", "brick", "stripes", "poster", "random"}) {
    const Scene scene = ParseScene(
        Edit("texture: {kind: tiles, scale: 0.5, seed: 7}", "texture: " + name), "t.yaml");
    EXPECT_EQ(ToString(scene.materials[0].opaque.texture.kind), name);
  }
  EXPECT_THAT(SceneErrorOf(Edit("texture: {kind: tiles, scale: 0.5, seed: 7}", "texture: marble")),
              AllOf(HasSubstr("marble"), HasSubstr("random")));
}

TEST(ParseSceneTest, DefaultsApplyWhenSectionsAreLeftOut) {
  const Scene scene = ParseScene("materials: [{name: m}]\n", "tiny.yaml");
  EXPECT_TRUE(scene.objects.empty());
  ASSERT_EQ(scene.lights.size(), 1u);  // one default directional light
  EXPECT_NEAR(scene.lights[0].direction.norm(), 1.0, 1e-12);
  EXPECT_EQ(scene.robot.camera.width, 320);
  EXPECT_DOUBLE_EQ(scene.robot.camera.rate_hz, 10.0);
}

// kScene with the robot fitted with `range_sensor: BODY`
std::string WithRangeSensor(const std::string& body) {
  return Edit("  camera: {", "  range_sensor: " + body + "\n  camera: {");
}

TEST(ParseSceneTest, ARangeSensorIsThereOnlyWhenTheRobotHasOne) {
  EXPECT_FALSE(ParseScene(kScene, "s.yaml").robot.range_sensor.enabled);
  const RangeSensorSpec s =
      ParseScene(WithRangeSensor("{fov: 120, rays: 7, max_range: 3}"), "s.yaml")
          .robot.range_sensor;
  EXPECT_TRUE(s.enabled);
  EXPECT_DOUBLE_EQ(s.fov_deg, 120.0);
  EXPECT_EQ(s.rays, 7);
  EXPECT_DOUBLE_EQ(s.max_range_m, 3.0);
  EXPECT_DOUBLE_EQ(s.mount_height, RangeSensorSpec{}.mount_height);
  EXPECT_NEAR(s.Bearing(0), 60.0 * M_PI / 180.0, 1e-12);  // left edge of the fan first
  EXPECT_NEAR(s.Bearing(3), 0.0, 1e-12);
  EXPECT_NEAR(s.Bearing(6), -60.0 * M_PI / 180.0, 1e-12);
}

TEST(ParseSceneTest, RoomShorthandBoundsTheRectangle) {
  const Scene scene = ParseScene(
      "materials: [{name: paint}]\nroom: {size: [6, 3], center: [2, 0], material: paint}\n",
      "room.yaml");
  ASSERT_EQ(scene.objects.size(), 4u);
  for (const Object& wall : scene.objects) {
    EXPECT_EQ(wall.role, Role::kStructure);
    // every wall's inner face lies on the rectangle x in [-1, 5], y in [-1.5, 1.5]
    const Eigen::Vector3d c = wall.pose.xyz;
    const bool along_x = std::abs(std::sin(wall.pose.yaw)) < 0.5;
    const double inner = along_x ? std::abs(c.y()) - wall.size.y() / 2
                                 : std::abs(c.x() - 2.0) - wall.size.y() / 2;
    EXPECT_NEAR(inner, along_x ? 1.5 : 3.0, 1e-9) << wall.name;
  }
}

TEST(ParseSceneTest, MeshObjectsLoadOnceAndScale) {
  TempDir dir;
  WriteObj(dir.File("cube.obj"), MakeBox({1.0, 1.0, 1.0}));
  const std::string text =
      "materials: [{name: m}]\nobjects:\n"
      "  - {name: a, mesh: cube.obj, scale: [1, 2, 3], material: m}\n"
      "  - {name: b, mesh: cube.obj, scale: [1, 2, 3], material: m}\n"
      "  - {name: c, mesh: cube.obj, scale: 0.5, material: m}\n";
  const Scene scene = ParseScene(text, "meshes.yaml", dir.path().string());
  ASSERT_EQ(scene.objects.size(), 3u);
  EXPECT_EQ(scene.objects[0].shape, Shape::kMesh);
  EXPECT_TRUE(scene.objects[0].size.isApprox(Eigen::Vector3d(1, 2, 3), 1e-6));
  EXPECT_EQ(scene.objects[0].mesh, scene.objects[1].mesh);  // shared, loaded once
  EXPECT_TRUE(scene.objects[2].size.isApprox(Eigen::Vector3d::Constant(0.5), 1e-6));
}

TEST(LoadSceneTest, ResolvesMeshesAgainstTheSceneFolder) {
  TempDir dir;
  std::filesystem::create_directories(dir.path() / "meshes");
  WriteObj(dir.File("meshes/cube.obj"), MakeBox({1.0, 1.0, 1.0}));
  std::ofstream(dir.File("s.yaml"))
      << "materials: [{name: m}]\nobjects: [{name: a, mesh: meshes/cube.obj, material: m}]\n";
  const Scene scene = LoadScene(dir.File("s.yaml"));
  EXPECT_EQ(scene.name, "s");
  EXPECT_EQ(scene.objects.at(0).mesh_file, dir.File("meshes/cube.obj"));
}

TEST(LoadSceneTest, MissingFileNamesIt) {
  EXPECT_THAT(
      [] {
        try {
          LoadScene("no/such/scene.yaml");
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string();
      }(),
      HasSubstr("no/such/scene.yaml"));
}

// --- bad input: each case names the file, the 1-based line, the key path and the value ---

TEST(SceneErrorsTest, UnknownKeySuggestsTheClosest) {
  EXPECT_THAT(
      SceneErrorOf(Edit("pose: {xyz: [3, 0, 0.6], yaw: 90}", "pose: {xyz: [3, 0, 0.6], yaww: 90}")),
      AllOf(HasSubstr("test.yaml:17:"), HasSubstr("objects[0].pose.yaww"),
            HasSubstr("unknown key 'yaww'"), HasSubstr("did you mean 'yaw'?")));
  EXPECT_THAT(SceneErrorOf(Edit("time_limit: 40", "time_limt: 40")),
              AllOf(HasSubstr("test.yaml:26:1: time_limt"), HasSubstr("'time_limit'")));
}

TEST(SceneErrorsTest, WrongTypeNamesKeyAndValue) {
  EXPECT_THAT(SceneErrorOf(Edit("width: 1.0", "width: wide")),
              HasSubstr("test.yaml:15:12: objects[0].width: expected a number, got 'wide'"));
  EXPECT_THAT(SceneErrorOf(Edit("size: [8, 4]", "size: 8")), HasSubstr("test.yaml:9:"));
  EXPECT_THAT(SceneErrorOf(Edit("size: [8, 4]", "size: 8")),
              HasSubstr("floor.size: expected a list of 2 numbers, got '8'"));
  EXPECT_THAT(SceneErrorOf(Edit("camera: {width: 320", "camera: {width: 320.5")),
              HasSubstr("robot.camera.width: expected a whole number, got '320.5'"));
}

TEST(SceneErrorsTest, NonFiniteNumbersAreRejected) {
  EXPECT_THAT(SceneErrorOf(Edit("yaw: 90", "yaw: .nan")),
              AllOf(HasSubstr("test.yaml:17:"), HasSubstr("objects[0].pose.yaw"),
                    HasSubstr("finite"), HasSubstr("'.nan'")));
  EXPECT_THAT(SceneErrorOf(Edit("[3, 0, 0.6]", "[3, inf, 0.6]")),
              AllOf(HasSubstr("objects[0].pose.xyz[1]"), HasSubstr("'inf'")));
}

TEST(SceneErrorsTest, NonPositiveSizesAreRejected) {
  EXPECT_THAT(SceneErrorOf(Edit("height: 1.2", "height: -1.2")),
              AllOf(HasSubstr("test.yaml:16:13:"), HasSubstr("objects[0].height: must be > 0"),
                    HasSubstr("'-1.2'")));
  EXPECT_THAT(SceneErrorOf(Edit("radius: 0.2", "radius: 0")),
              AllOf(HasSubstr("test.yaml:19:"), HasSubstr("objects[1].radius: must be > 0")));
  EXPECT_THAT(SceneErrorOf(Edit("size: [8, 4]", "size: [8, 0]")),
              HasSubstr("floor.size[1]: must be > 0, got '0'"));
  // zero-size and zero-mass objects
  EXPECT_THAT(SceneErrorOf(Edit("width: 1.0", "width: 0")),
              HasSubstr("objects[0].width: must be > 0, got '0'"));
  EXPECT_THAT(SceneErrorOf(Edit("mass: 1.5", "mass: 0")),
              HasSubstr("objects[1].mass: must be > 0, got '0'"));
}

TEST(SceneErrorsTest, OutOfRangeValuesNameTheBound) {
  EXPECT_THAT(SceneErrorOf(Edit("opacity: 0.2", "opacity: 1.2")),
              AllOf(HasSubstr("test.yaml:7:"), HasSubstr("materials[1].opacity: must be in [0, 1]"),
                    HasSubstr("'1.2'")));
  EXPECT_THAT(SceneErrorOf(Edit("hfov: 60", "hfov: 180")),
              HasSubstr("robot.camera.hfov: must be in (0, 180), got '180'"));
  EXPECT_THAT(SceneErrorOf(Edit("ior: 1.5", "ior: 0.9")), HasSubstr("materials[1].ior"));
  EXPECT_THAT(SceneErrorOf(WithRangeSensor("{rays: 1}")),
              HasSubstr("robot.range_sensor.rays: must be in [2, 4096], got '1'"));
  EXPECT_THAT(SceneErrorOf(WithRangeSensor("{fov: 0}")),
              HasSubstr("robot.range_sensor.fov: must be in (0, 360), got '0'"));
  EXPECT_THAT(SceneErrorOf(WithRangeSensor("{max_rang: 3}")),
              HasSubstr("did you mean 'max_range'?"));
}

TEST(SceneErrorsTest, UnknownMaterialSuggestsOne) {
  EXPECT_THAT(SceneErrorOf(Edit("material: glass", "material: glas")),
              AllOf(HasSubstr("test.yaml:18:15: objects[0].material: unknown material"),
                    HasSubstr("did you mean 'glass'?"), HasSubstr("'glas'")));
}

TEST(SceneErrorsTest, DuplicateNamesPointAtTheSecond) {
  EXPECT_THAT(SceneErrorOf(Edit("{name: ball,", "{name: pane,")),
              AllOf(HasSubstr("test.yaml:19:12: objects[1].name: duplicate object name 'pane'"),
                    HasSubstr("first used on line 13")));
  EXPECT_THAT(SceneErrorOf(Edit("- name: glass", "- name: tiles")),
              AllOf(HasSubstr("materials[1].name: duplicate material name"), HasSubstr("'tiles'")));
  // a shorthand wall's generated name counts too
  EXPECT_THAT(SceneErrorOf(Edit("- name: pane", "- name: wall0")),
              HasSubstr("duplicate object name 'wall0'"));
}

TEST(SceneErrorsTest, KeysOfAnotherShapeOrMaterialTypeAreRefused) {
  EXPECT_THAT(SceneErrorOf(Edit("radius: 0.2,", "size: [1, 1, 1],")),
              AllOf(HasSubstr("objects[1].size"), HasSubstr("shape sphere takes radius")));
  EXPECT_THAT(SceneErrorOf(Edit("specular: 0.3", "opacity: 0.3")),
              AllOf(HasSubstr("materials[0].opacity"), HasSubstr("type: glass")));
  EXPECT_THAT(SceneErrorOf(Edit("physics: dynamic, mass: 1.5", "mass: 1.5")),
              HasSubstr("objects[1].mass: 'mass' does not apply here"));
  EXPECT_THAT(
      SceneErrorOf(Edit("physics: dynamic, mass: 1.5", "physics: dynamic")),
      AllOf(HasSubstr("test.yaml:19:"), HasSubstr("objects[1]: missing required key 'mass'")));
  EXPECT_THAT(SceneErrorOf(Edit("shape: pane", "shape: panes")),
              AllOf(HasSubstr("objects[0].shape: expected one of"), HasSubstr("'pane'?"),
                    HasSubstr("got 'panes'")));
}

TEST(ParseSceneTest, WhatMarksAndSoilsGlassAndWhatShinesParses) {
  const Scene scene = ParseScene(
      Edit("    ior: 1.5\n",
           "    ior: 1.5\n    scatter: 6\n    manifestation: {kind: dots, heights: [0.9], band: "
           "0.04, pitch: 0.1, color: [0.2, 0.3, 0.8], opacity: 0.7}\n    dirt: {dust: 0.3, "
           "fingerprints: 0.6, scale: 0.5, seed: 9}\n") +
          "",
      "test.yaml");
  const GlassMaterial& g = scene.materials[1].glass;
  EXPECT_FLOAT_EQ(g.scatter_deg, 6.0f);
  EXPECT_EQ(g.manifestation.kind, Manifestation::Kind::kDots);
  EXPECT_THAT(g.manifestation.heights_m, ::testing::ElementsAre(0.9));
  EXPECT_DOUBLE_EQ(g.manifestation.band_m, 0.04);
  EXPECT_DOUBLE_EQ(g.manifestation.dot_pitch_m, 0.1);
  EXPECT_FLOAT_EQ(g.manifestation.opacity, 0.7f);
  EXPECT_FLOAT_EQ(g.dirt.dust, 0.3f);
  EXPECT_FLOAT_EQ(g.dirt.fingerprints, 0.6f);
  EXPECT_DOUBLE_EQ(g.dirt.scale_m, 0.5);
  EXPECT_EQ(g.dirt.seed, 9u);
  // clean, unmarked and clear by default; lamps have a radius, floors do not mirror
  const Scene plain = ParseScene(kScene, "test.yaml");
  EXPECT_EQ(plain.materials[1].glass.manifestation.kind, Manifestation::Kind::kNone);
  EXPECT_FALSE(plain.materials[1].glass.dirt.Any());
  EXPECT_FLOAT_EQ(plain.materials[1].glass.scatter_deg, 0.0f);
  EXPECT_FLOAT_EQ(plain.materials[0].opaque.reflectivity, 0.0f);
  EXPECT_DOUBLE_EQ(plain.lights[0].radius_m, 0.05);
  const Scene shiny = ParseScene(
      Edit("specular: 0.3}", "specular: 0.3, reflectivity: 0.4, gloss_blur: 6}"), "test.yaml");
  EXPECT_FLOAT_EQ(shiny.materials[0].opaque.reflectivity, 0.4f);
  EXPECT_FLOAT_EQ(shiny.materials[0].opaque.gloss_blur_px, 6.0f);
  const Scene dark = ParseScene(Edit("intensity: 0.8}", "intensity: 0.8, radius: 0}"), "test.yaml");
  EXPECT_DOUBLE_EQ(dark.lights[0].radius_m, 0.0);
}

TEST(SceneErrorsTest, MarkingsDirtAndShineAreChecked) {
  const auto glass = [](const std::string& line) {
    return SceneErrorOf(Edit("    ior: 1.5\n", "    ior: 1.5\n    " + line + "\n"));
  };
  EXPECT_THAT(glass("manifestation: {kind: stripes}"),
              AllOf(HasSubstr("materials[1].manifestation.kind: expected one of"),
                    HasSubstr("got 'stripes'")));
  EXPECT_THAT(glass("manifestation: {heights: [1]}"),
              HasSubstr("materials[1].manifestation: missing required key 'kind'"));
  EXPECT_THAT(glass("manifestation: {kind: band, heights: [0.9, 1.2, 1.5]}"),
              HasSubstr("manifestation.heights: give one or two heights"));
  EXPECT_THAT(glass("manifestation: {kind: band, pitch: 0.1}"),
              HasSubstr("manifestation.pitch: 'pitch' does not apply here: only 'kind: dots'"));
  EXPECT_THAT(glass("manifestation: {kind: dots, band: 0}"),
              HasSubstr("manifestation.band: must be > 0, got '0'"));
  EXPECT_THAT(glass("dirt: {dust: 1.5}"),
              AllOf(HasSubstr("materials[1].dirt.dust: must be in [0, 1]"), HasSubstr("'1.5'")));
  EXPECT_THAT(glass("dirt: {fingerprint: 0.5}"), HasSubstr("did you mean 'fingerprints'?"));
  EXPECT_THAT(glass("scatter: 60"), HasSubstr("materials[1].scatter: must be in [0, 45], got '60'"));
  EXPECT_THAT(SceneErrorOf(Edit("specular: 0.3}", "specular: 0.3, reflectivity: 2}")),
              HasSubstr("materials[0].reflectivity: must be in [0, 1], got '2'"));
  EXPECT_THAT(SceneErrorOf(Edit("opacity: 0.2", "opacity: 0.2\n    reflectivity: 0.5")),
              AllOf(HasSubstr("materials[1].reflectivity"), HasSubstr("glass takes")));
  EXPECT_THAT(SceneErrorOf(Edit("specular: 0.3}", "specular: 0.3, dirt: {dust: 0.2}}")),
              AllOf(HasSubstr("materials[0].dirt"), HasSubstr("glass property")));
  EXPECT_THAT(SceneErrorOf(Edit("intensity: 0.8}", "intensity: 0.8, radius: -1}")),
              HasSubstr("lights[0].radius: must be in [0, 1], got '-1'"));
}

TEST(SceneErrorsTest, MissingOrBrokenMeshNamesFileAndKey) {
  TempDir dir;
  std::ofstream(dir.File("broken.ply")) << "ply\nformat ascii 1.0\nelement vertex x\n";
  const std::string missing = SceneErrorOf(
      "materials: [{name: m}]\nobjects:\n  - name: a\n    mesh: meshes/nope.obj\n    material: m\n",
      dir.path().string());
  EXPECT_THAT(missing, AllOf(HasSubstr("test.yaml:4:11: objects[0].mesh"),
                             HasSubstr("meshes/nope.obj: mesh file not found")));
  const std::string broken = SceneErrorOf(
      "materials: [{name: m}]\nobjects:\n  - {name: a, mesh: broken.ply, material: m}\n",
      dir.path().string());
  EXPECT_THAT(broken, AllOf(HasSubstr("test.yaml:3:"), HasSubstr("objects[0].mesh"),
                            HasSubstr("broken.ply: cannot read mesh")));
}

TEST(SceneErrorsTest, MalformedYamlGivesLineAndReason) {
  EXPECT_THAT(SceneErrorOf(Edit("  - {name: ball,", "  - {name: ball,]")),
              AllOf(HasSubstr("test.yaml:19:"), HasSubstr("malformed YAML")));
  EXPECT_THAT(SceneErrorOf("materials:\n  - name: a\n   bad indent: 1\n"),
              AllOf(HasSubstr("test.yaml:3:"), HasSubstr("malformed YAML")));
  EXPECT_THAT(SceneErrorOf(""), HasSubstr("test.yaml:1:1: the scene file is empty"));
  EXPECT_THAT(SceneErrorOf("- just\n- a list\n"), HasSubstr("expected a mapping"));
}

TEST(SceneErrorsTest, RepeatedKeyIsAnError) {
  EXPECT_THAT(SceneErrorOf(Edit("time_limit: 40", "time_limit: 40\ntime_limit: 50")),
              AllOf(HasSubstr("test.yaml:27:1: time_limit"), HasSubstr("given twice")));
}

TEST(SceneErrorsTest, ShorthandMistakes) {
  EXPECT_THAT(SceneErrorOf(Edit("to: [7, 2]", "to: [-1, 2]")),
              AllOf(HasSubstr("walls[0].to: a wall must have length"), HasSubstr("test.yaml:11:")));
  EXPECT_THAT(SceneErrorOf(Edit("height: 2.4", "height: 2.4, bottom: 3")),
              HasSubstr("walls[0].bottom: must be below the wall's height"));
}

// lights cast no shadows, so a lamp inside a wall would light the room through it; one inside a
// glass object is a lamp in a glass shade and stays
TEST(SceneErrorsTest, APointLightInsideAnOpaqueSolidIsRefused) {
  EXPECT_THAT(SceneErrorOf(Edit("position: [0, 0, 2.5]", "position: [3, 2.02, 1]")),
              AllOf(HasSubstr("test.yaml: lights[0].position: [3, 2.02, 1] is inside 'wall0'"),
                    HasSubstr("lights cast no shadows")));
  EXPECT_THAT(SceneErrorOf(Edit("position: [0, 0, 2.5]", "position: [3, 1, -0.05]")),
              HasSubstr("lights[0].position: [3, 1, -0.05] is inside 'floor'"));
  EXPECT_EQ(SceneErrorOf(Edit("position: [0, 0, 2.5]", "position: [2, 1, 0.2]")),
            "no error");  // the glass ball
  EXPECT_EQ(SceneErrorOf(Edit("position: [0, 0, 2.5]", "position: [3, 1.9, 1]")),
            "no error");  // beside the wall
}

TEST(SceneErrorsTest, ImageTextureNeedsAnExistingFile) {
  EXPECT_THAT(SceneErrorOf(Edit("kind: tiles", "kind: image, image: posters/missing.png")),
              AllOf(HasSubstr("materials[0].texture.image: image file not found"),
                    HasSubstr("posters/missing.png")));
}

}  // namespace
}  // namespace glassbot::scenes

namespace glassbot::scenes {
namespace {

// the example in scenes/README.md is a scene that loads, so the documentation cannot rot
TEST(ReadmeTest, CompleteExampleParses) {
  const std::string readme = ReadFile("scenes/README.md");
  const auto section = readme.find("## A complete example");
  ASSERT_NE(section, std::string::npos);
  const auto begin = readme.find("```yaml\n", section);
  ASSERT_NE(begin, std::string::npos);
  const auto end = readme.find("```", begin + 8);
  const std::string example = readme.substr(begin + 8, end - begin - 8);
  const Scene scene = ParseScene(example, "scenes/README.md", "scenes");
  EXPECT_EQ(scene.objects.size(), 1u + 4u + 3u);  // floor, room walls, objects
  EXPECT_EQ(scene.objects.back().shape, Shape::kMesh);
  EXPECT_EQ(scene.lights.size(), 3u);
}

}  // namespace
}  // namespace glassbot::scenes
