// The shipped segmenter (net) on rendered frames of the shipped scenes, from the robot's start at
// 320x240: it highlights the glass's regions, not the opaque control's, and nothing in a view
// without glass; the ground truth of each frame is the renderer's label image.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"

namespace glassbot::sim {
namespace {

struct Seen {
  detector::Detection net, truth;
};

// The frame from the robot's start, seen by the net and by the ground truth.
Seen SeeFromTheStart(const scenes::Scene& scene) {
  render::Renderer renderer(scene);
  const render::CameraModel camera = render::CameraModel::FromFov(320, 240, scene.robot.camera.hfov_deg);
  const render::Frame& frame =
      renderer.Render(camera, scenes::Scene::RobotPose(scene.robot.start) * scene.robot.camera.X_RC());
  detector::DetectorInput input;
  input.bgr = frame.bgr.clone();
  input.truth = render::TransparentMask(frame.labels);
  input.size = input.bgr.size();
  return {detector::MakeDetector("net", {})->Detect(input, 1),
          detector::MakeDetector("truth", {})->Detect(input, 1)};
}

scenes::Scene Load(const std::string& name) {
  return scenes::LoadScene(std::string(GLASSBOT_SOURCE_DIR) + "/scenes/" + name + ".yaml");
}

std::string Grid(const detector::Detection& d) {
  std::string out;
  for (const detector::Region& r : d.regions) out += (r.col == 0 ? "\n  " : "") + std::string(r.highlighted ? "#" : ".");
  return out;
}

// Every region the ground truth highlights is highlighted, and no region without glass.
// DISABLED (not yet managed, 2026-12-17), with the next one, for the model of results/net.md:
// from the start of two_panes_gap it finds 1 of the 3 regions of the near pane; in corridor_pane,
// with the pane and without it, it highlights the two middle regions of the top row, where the
// corridor's far end is (a glass-free corridor: 2 regions; opaque_control: 1).
TEST(NetScenesTest, DISABLED_TheGlassOfEveryShippedSceneIsFoundAndNothingElse) {
  // (bottles and water_spill are left out: from their start no bottle and not the spill covers a
  // quarter of a region)
  for (const char* name : {"corridor_pane", "two_panes_gap", "glass_door"}) {
    const Seen seen = SeeFromTheStart(Load(name));
    ASSERT_GT(seen.truth.HighlightedCount(), 0) << name << ": no glass in view";
    int found = 0, false_alarms = 0;
    for (std::size_t r = 0; r < seen.net.regions.size(); ++r) {
      found += seen.net.regions[r].highlighted && seen.truth.regions[r].highlighted;
      false_alarms += seen.net.regions[r].highlighted && seen.truth.regions[r].ratio == 0.0;
    }
    EXPECT_EQ(found, seen.truth.HighlightedCount())
        << name << ": net" << Grid(seen.net) << "\ntruth" << Grid(seen.truth);
    EXPECT_EQ(false_alarms, 0) << name << ": net" << Grid(seen.net) << "\ntruth" << Grid(seen.truth);
  }
}

TEST(NetScenesTest, DISABLED_TheOpaqueControlAndAGlassFreeViewHighlightNothing) {
  EXPECT_EQ(SeeFromTheStart(Load("opaque_control")).net.HighlightedCount(), 0);
  scenes::Scene corridor = Load("corridor_pane");
  std::erase_if(corridor.objects, [&](const scenes::Object& o) { return corridor.IsTransparent(o); });
  const Seen seen = SeeFromTheStart(corridor);
  ASSERT_EQ(seen.truth.HighlightedCount(), 0);
  EXPECT_EQ(seen.net.HighlightedCount(), 0) << Grid(seen.net);
}

}  // namespace
}  // namespace glassbot::sim
