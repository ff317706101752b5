// Fittings on a pane: the scene keys become named structure objects where the glazing trade puts
// them, none cuts into the glass except to enclose it, they follow the pane, and every mistake is
// an Error naming the file, line, key path and value.
#include "glassbot/scenes/fittings.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <map>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/scenes/loader.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "mesh_checks.hpp"

namespace glassbot::scenes {
namespace {

using ::testing::AllOf;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

// A door 0.9 x 2.0 m, 10 mm thick, its foot 5 cm above the floor; `fittings` are keys of the pane
// (one per line, indented by four spaces).
std::string DoorScene(const std::string& fittings, const std::string& pose = "xyz: [3, 0, 1.05]") {
  return R"(materials:
  - {name: steel, color: [0.6, 0.6, 0.6]}
  - {name: glass, type: glass}
objects:
  - name: door
    shape: pane
    width: 0.9
    height: 2.0
    thickness: 0.01
    pose: {)" + pose + R"(}
    material: glass
)" + fittings;
}

std::string FittingsErrorOf(const std::string& text) {
  try {
    ParseScene(text, "test.yaml");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  return "no error";
}

// world bounds of the generated objects by name
std::map<std::string, Eigen::AlignedBox3d> Boxes(const Scene& scene) {
  std::map<std::string, Eigen::AlignedBox3d> boxes;
  for (const Object& o : scene.objects) {
    Eigen::AlignedBox3d box;
    const Eigen::Isometry3d X_WO = o.pose.ToIsometry();
    for (const auto& p : o.mesh->positions) box.extend(X_WO * p.cast<double>());
    boxes[o.name] = box;
  }
  return boxes;
}

std::vector<std::string> Names(const Scene& scene) {
  std::vector<std::string> names;
  for (const Object& o : scene.objects) names.push_back(o.name);
  return names;
}

void ExpectBox(const Eigen::AlignedBox3d& box, const Eigen::Vector3d& min,
               const Eigen::Vector3d& max, const std::string& what) {
  // mesh positions are floats
  EXPECT_LT((box.min() - min).norm(), 1e-6)
      << what << " min " << box.min().transpose() << " != " << min.transpose();
  EXPECT_LT((box.max() - max).norm(), 1e-6)
      << what << " max " << box.max().transpose() << " != " << max.transpose();
}

TEST(FittingsTest, ADoorFrameStandsOnTheFloorAroundTheGlassAndTouchesNone) {
  const Scene scene = ParseScene(
      DoorScene("    frame: {face_width: 0.06, depth: 0.12, sides: [head, jambs], to_floor: true, "
                "material: steel}\n"),
      "test.yaml");
  EXPECT_THAT(Names(scene), ElementsAre("door", "door/frame_head", "door/frame_jamb_left",
                                        "door/frame_jamb_right"));
  const auto boxes = Boxes(scene);
  // the glass: x [2.995, 3.005], y [-0.45, 0.45], z [0.05, 2.05]
  ExpectBox(boxes.at("door/frame_jamb_left"), {2.94, 0.45, 0.0}, {3.06, 0.51, 2.05}, "left jamb");
  ExpectBox(boxes.at("door/frame_jamb_right"), {2.94, -0.51, 0.0}, {3.06, -0.45, 2.05},
            "right jamb");
  ExpectBox(boxes.at("door/frame_head"), {2.94, -0.51, 2.05}, {3.06, 0.51, 2.11}, "head");
  for (std::size_t i = 1; i < scene.objects.size(); ++i) {
    const Object& o = scene.objects[i];
    EXPECT_EQ(o.role, Role::kStructure) << o.name;
    EXPECT_EQ(o.physics, Physics::kStatic) << o.name;
    EXPECT_EQ(o.fitting, Fitting::kFrame) << o.name;
    EXPECT_EQ(o.fitted_to, "door") << o.name;
    EXPECT_FALSE(scene.IsTransparent(o)) << o.name;
    EXPECT_TRUE(testing::ClosedAndOriented(*o.mesh)) << o.name;
  }
  EXPECT_FALSE(scene.objects[0].fittings.frame->sill);
}

// Every part either stays outside the glass or spans its whole thickness (so it hides the glass
// behind it and never sits inside it, where the mask would be ambiguous).
TEST(FittingsTest, EveryPartIsOutsideTheGlassOrEnclosesItsThickness) {
  const Scene scene = ParseScene(
      DoorScene("    frame: {material: steel}\n"
                "    mullions: {count: 2, material: steel}\n"
                "    transoms: {count: 1, face_width: 0.03, depth: 0.04, material: steel}\n"
                "    handle: {type: pull_bar, height: 1.0, material: steel}\n"),
      "test.yaml");
  const Object& door = scene.objects[0];
  const Eigen::AlignedBox3d glass(-door.size / 2, door.size / 2);
  const Eigen::Isometry3d X_GW = door.pose.ToIsometry().inverse();
  int parts = 0;
  for (const Object& o : scene.objects) {
    if (o.fitted_to != "door") continue;
    ++parts;
    Eigen::AlignedBox3d box;  // in the pane's frame
    for (const auto& p : o.mesh->positions)
      box.extend(X_GW * (o.pose.ToIsometry() * p.cast<double>()));
    const Eigen::AlignedBox3d overlap = box.intersection(glass);
    const bool outside = overlap.isEmpty() || overlap.volume() < 1e-12;
    const bool encloses = box.min().x() < glass.min().x() && box.max().x() > glass.max().x();
    EXPECT_TRUE(outside || encloses) << o.name;
  }
  // 4 frame members, 2 mullions, 3 transom pieces, 2 grips and 2 posts
  EXPECT_EQ(parts, 13);
  const auto boxes = Boxes(scene);
  // mullions at a third and two thirds of the width, the full height of the glass
  EXPECT_NEAR(boxes.at("door/mullion_0").center().y(), -0.15, 1e-6);
  EXPECT_NEAR(boxes.at("door/mullion_1").center().y(), 0.15, 1e-6);
  EXPECT_NEAR(boxes.at("door/mullion_0").sizes().z(), 2.0, 1e-6);
  // the transom, cut between the mullions, at mid-height
  EXPECT_NEAR(boxes.at("door/transom_0_0").min().y(), -0.45, 1e-6);
  EXPECT_NEAR(boxes.at("door/transom_0_0").max().y(), -0.17, 1e-6);
  EXPECT_NEAR(boxes.at("door/transom_0_1").min().y(), -0.13, 1e-6);
  EXPECT_NEAR(boxes.at("door/transom_0_2").max().y(), 0.45, 1e-6);
  EXPECT_NEAR(boxes.at("door/transom_0_1").center().z(), 1.05, 1e-6);
  // the grips 0.1 m in from the left edge, 1 m above the floor, 65 mm off both faces
  EXPECT_NEAR(boxes.at("door/handle_front").center().y(), 0.35, 1e-3);
  EXPECT_NEAR(boxes.at("door/handle_front").center().z(), 1.0, 1e-6);
  EXPECT_NEAR(boxes.at("door/handle_front").min().x(), 3.0 - 0.005 - 0.065, 1e-6);
  EXPECT_NEAR(boxes.at("door/handle_back").max().x(), 3.0 + 0.005 + 0.065, 1e-6);
}

TEST(FittingsTest, ChannelClampsAndFeetStandAtThePanesFoot) {
  const Scene channel =
      ParseScene(DoorScene("    floor_channel: {height: 0.06, depth: 0.05, material: steel}\n"),
                 "test.yaml");
  // it stands on the floor and reaches 6 cm up the glass from its foot (0.05 m up)
  ExpectBox(Boxes(channel).at("door/floor_channel"), {2.975, -0.45, 0.0}, {3.025, 0.45, 0.11},
            "channel");
  EXPECT_EQ(channel.objects[1].fitting, Fitting::kFloorChannel);

  const Scene feet = ParseScene(
      DoorScene("    clamps: {count: 3, edges: [bottom, top], length: 0.05, depth: 0.3, height: 0.04, "
                "inset: 0.1, material: steel}\n"),
      "test.yaml");
  EXPECT_THAT(Names(feet),
              ElementsAre("door", "door/clamp_bottom_0", "door/clamp_bottom_1", "door/clamp_bottom_2",
                          "door/clamp_top_0", "door/clamp_top_1", "door/clamp_top_2"));
  const auto boxes = Boxes(feet);
  ExpectBox(boxes.at("door/clamp_bottom_0"), {2.85, -0.375, 0.05}, {3.15, -0.325, 0.09}, "foot");
  EXPECT_NEAR(boxes.at("door/clamp_bottom_1").center().y(), 0.0, 1e-6);
  EXPECT_NEAR(boxes.at("door/clamp_top_2").center().y(), 0.35, 1e-6);
  EXPECT_NEAR(boxes.at("door/clamp_top_2").max().z(), 2.05, 1e-6);
}

TEST(FittingsTest, KnobsAndPushPlatesSitOnTheirFaces) {
  const Scene knob = ParseScene(
      DoorScene("    handle: {type: knob, height: 1.0, offset: -0.3, faces: front, material: steel}\n"),
      "test.yaml");
  EXPECT_THAT(Names(knob), ElementsAre("door", "door/handle_front", "door/handle_spindle"));
  const auto k = Boxes(knob);
  EXPECT_EQ(knob.objects[1].shape, Shape::kSphere);
  EXPECT_NEAR(k.at("door/handle_front").min().x(), 3.0 - 0.005 - 0.07, 1e-3);
  EXPECT_NEAR(k.at("door/handle_front").center().y(), -0.3, 1e-6);
  // one face: the spindle ends in the middle of the glass
  EXPECT_NEAR(k.at("door/handle_spindle").max().x(), 3.0, 1e-6);

  const Scene plate = ParseScene(
      DoorScene("    handle: {type: push_plate, height: 1.2, faces: back, material: steel}\n"),
      "test.yaml");
  EXPECT_THAT(Names(plate), ElementsAre("door", "door/handle_back"));
  // 1 mm of tape between the plate and the glass
  ExpectBox(Boxes(plate).at("door/handle_back"), {3.006, 0.3, 1.05}, {3.009, 0.4, 1.35}, "plate");
}

TEST(FittingsTest, FittingsTurnWithThePaneAndFollowItWhenRefitted) {
  Scene scene = ParseScene(
      DoorScene("    frame: {material: steel}\n    handle: {material: steel}\n",
                "xyz: [3, 1, 1.1], yaw: 30"),
      "test.yaml");
  Object& door = scene.objects[0];
  const auto local = [&](const Object& o) {
    return Eigen::Vector3d(door.pose.ToIsometry().inverse() * o.pose.xyz);
  };
  std::map<std::string, Eigen::Vector3d> before;
  for (const Object& o : scene.objects)
    if (!o.fitted_to.empty()) {
      EXPECT_DOUBLE_EQ(o.pose.yaw, door.pose.yaw) << o.name;
      before[o.name] = local(o);
    }
  // the jamb stands beside the glass in the pane's own frame
  EXPECT_NEAR(before.at("door/frame_jamb_left").y(), 0.45 + 0.025, 1e-6);

  const std::size_t count = scene.objects.size();
  door.pose.xyz += Eigen::Vector3d(0.5, -0.2, 0.0);
  door.pose.yaw -= 0.4;
  RefitFittings(scene);
  ASSERT_EQ(scene.objects.size(), count);
  for (const Object& o : scene.objects)
    if (!o.fitted_to.empty()) {
      EXPECT_DOUBLE_EQ(o.pose.yaw, door.pose.yaw) << o.name;
      EXPECT_TRUE(local(o).isApprox(before.at(o.name), 1e-6)) << o.name;
    }
  // a pane grown taller keeps its frame around it
  door.size.z() = 2.1;
  door.pose.xyz.z() += 0.05;
  door.mesh = std::make_shared<const Mesh>(MakeBox(door.size));
  RefitFittings(scene);
  EXPECT_NEAR(Boxes(scene).at("door/frame_head").min().z(), 1.1 + 0.05 + 1.05, 1e-6);
}

TEST(FittingsTest, MakeFittingsNamesThePaneAndTheKeyOfAProblem) {
  Object pane;
  pane.name = "screen";
  pane.shape = Shape::kPane;
  pane.size = {0.01, 1.0, 1.0};
  pane.pose.xyz = {0, 0, 0.5};
  pane.fittings.handle = HandleSpec{};
  pane.fittings.handle->height = 1.2;
  EXPECT_THAT(
      [&] {
        try {
          MakeFittings(pane);
        } catch (const Error& e) {
          return std::string(e.what());
        }
        return std::string("no error");
      }(),
      AllOf(HasSubstr("screen: handle.height"), HasSubstr("beyond the glass (0 to 1 m)")));
  pane.fittings.handle->height = 0.5;
  EXPECT_EQ(MakeFittings(pane).size(), 4u);  // grips on both faces and their posts
}

// the example of scenes/README.md's Fittings section loads, so the documentation cannot rot
TEST(FittingsTest, TheReadmeExampleLoads) {
  const std::string readme = ReadFile("scenes/README.md");
  const auto section = readme.find("## Fittings");
  ASSERT_NE(section, std::string::npos);
  const auto begin = readme.find("```yaml\n", section) + 8;
  const auto end = readme.find("```", begin);
  ASSERT_LT(begin, end);
  std::string objects;
  std::istringstream lines(readme.substr(begin, end - begin));
  for (std::string line; std::getline(lines, line);) objects += "  " + line + "\n";
  const Scene scene = ParseScene(
      "materials: [{name: aluminium}, {name: door_glass, type: glass}]\nobjects:\n" + objects,
      "readme.yaml");
  EXPECT_THAT(Names(scene), ElementsAre("door", "door/frame_head", "door/frame_jamb_left",
                                        "door/frame_jamb_right", "door/handle_front",
                                        "door/handle_back", "door/handle_post_top",
                                        "door/handle_post_bottom"));
}

// --- bad input: the key path, line and value, as for every other key ---

TEST(FittingErrorsTest, UnknownKeysSuggestTheTradesName) {
  EXPECT_THAT(FittingsErrorOf(DoorScene("    frame: {face_widht: 0.05, material: steel}\n")),
              AllOf(HasSubstr("test.yaml:12:13: objects[0].frame.face_widht: unknown key"),
                    HasSubstr("did you mean 'face_width'?")));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    mulions: {material: steel}\n")),
              AllOf(HasSubstr("objects[0].mulions"), HasSubstr("did you mean 'mullions'?")));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    frame: {sides: [head, jam], material: steel}\n")),
              AllOf(HasSubstr("objects[0].frame.sides[1]: expected one of head, sill"),
                    HasSubstr("got 'jam'")));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    handle: {type: lever, material: steel}\n")),
              AllOf(HasSubstr("objects[0].handle.type"), HasSubstr("pull_bar, knob, push_plate")));
}

TEST(FittingErrorsTest, ValuesOutOfRangeAndMissingMaterialsAreRefused) {
  EXPECT_THAT(FittingsErrorOf(DoorScene("    frame: {depth: -0.1, material: steel}\n")),
              HasSubstr("objects[0].frame.depth: must be > 0, got '-0.1'"));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    mullions: {count: 0, material: steel}\n")),
              HasSubstr("objects[0].mullions.count: must be >= 1, got '0'"));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    clamps: {count: 2}\n")),
              HasSubstr("objects[0].clamps: missing required key 'material'"));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    clamps: {material: stell}\n")),
              AllOf(HasSubstr("objects[0].clamps.material: unknown material"),
                    HasSubstr("did you mean 'steel'?")));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    frame: {material: glass}\n")),
      AllOf(HasSubstr("objects[0].frame.material: fittings are opaque"), HasSubstr("got 'glass'")));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    frame: {sides: [head, head], material: steel}\n")),
              HasSubstr("objects[0].frame.sides[1]: member given twice, got 'head'"));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    clamps: {count: 1, inset: 0.1, material: steel}\n")),
              HasSubstr("objects[0].clamps.inset: 'inset' does not apply here"));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    handle: {type: knob, length: 0.1, material: steel}\n")),
      HasSubstr("objects[0].handle.length: 'length' does not apply here: a knob is round"));
}

TEST(FittingErrorsTest, FittingsThatTheirPaneCannotCarryAreRefusedAtTheirKey) {
  // the glass must end inside what holds it
  EXPECT_THAT(FittingsErrorOf(DoorScene("    floor_channel: {depth: 0.01, material: steel}\n")),
              AllOf(HasSubstr("test.yaml:12:"),
                    HasSubstr("objects[0].floor_channel.depth: must be "
                              "more than the pane's thickness (0.01 m)"),
                    HasSubstr("got '0.01'")));
  EXPECT_THAT(FittingsErrorOf(
                  DoorScene("    clamps: {count: 5, length: 0.2, inset: 0.15, material: steel}\n")),
              AllOf(HasSubstr("objects[0].clamps.inset: 5 clamps 0.2 m long do not fit along the "
                              "0.9 m bottom edge"),
                    HasSubstr("got '0.15'")));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    mullions: {count: 9, face_width: 0.1, material: steel}\n")),
      HasSubstr("objects[0].mullions.face_width: 9 mullions 0.1 m wide leave no glass"));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    handle: {height: 2.2, material: steel}\n")),
      HasSubstr("objects[0].handle.height: puts the handle (2.05 to 2.35 m above the floor) "
                "beyond the glass (0.05 to 2.05 m), got '2.2'"));
  // the sill of a pane 5 cm above the floor, at the default face width: named at its section
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    frame: {face_width: 0.08, material: steel}\n")),
      AllOf(HasSubstr("objects[0].frame: sides: the sill would reach 0.03 m below the floor"),
            HasSubstr("got the mapping")));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    frame: {sides: [sill, head], material: steel}\n"
                                "    floor_channel: {material: steel}\n")),
      HasSubstr("objects[0].floor_channel: a pane in a frame with a sill stands on its sill"));
  EXPECT_THAT(FittingsErrorOf(DoorScene("    frame: {sides: [head, jambs], material: steel}\n"
                                        "    clamps: {edges: [top], material: steel}\n")),
              HasSubstr("objects[0].clamps.edges: the top edge is in the frame"));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    frame: {to_floor: true, material: steel}\n")),
      HasSubstr("objects[0].frame.to_floor: the jambs cannot run to the floor past a sill"));
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    handle: {material: steel}\n", "xyz: [3, 0, 1.05], roll: 10")),
      HasSubstr("objects[0].handle: height: is a height above the floor: the pane must "
                "stand upright"));
}

TEST(FittingErrorsTest, OnlyStaticPanesCarryFittings) {
  EXPECT_THAT(
      FittingsErrorOf(DoorScene("    physics: dynamic\n    mass: 20\n"
                                "    frame: {material: steel}\n")),
      AllOf(HasSubstr("objects[0].frame: fittings hold static glass"), HasSubstr("dynamic")));
  EXPECT_THAT(FittingsErrorOf("materials: [{name: steel}, {name: glass, type: glass}]\n"
                              "objects:\n"
                              "  - {name: vitrine, shape: box, size: [1, 1, 1], material: glass,\n"
                              "     frame: {material: steel}}\n"),
              AllOf(HasSubstr("test.yaml:4:13: objects[0].frame: 'frame' does not apply here: "
                              "fittings hold panes (shape: pane), not a box")));
  // a generated name is taken like any other
  EXPECT_THAT(FittingsErrorOf(DoorScene("    frame: {material: steel}\n"
                                        "  - {name: door/frame_head, shape: box, size: [1, 1, 1], "
                                        "material: steel}\n")),
              HasSubstr("duplicate object name 'door/frame_head'"));
}

}  // namespace
}  // namespace glassbot::scenes
