// Sweep files, sampling, sharding and merging, the report: what a user of `glassbot sweep`
// relies on. Episodes are short and small (tests/data/sweeps/tiny_grid.yaml: 3 s at 64x48).
#include "glassbot/sim/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <sstream>

#include "../cli/sweep_records.hpp"
#include "../scenes/temp_dir.hpp"
#include "glassbot/detector/reward_model.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/sim/sweep_report.hpp"
#include "glassbot/sim/sweep_run.hpp"

namespace glassbot::sim {
namespace {

using scenes::testing::TempDir;
using ::testing::HasSubstr;
using json = nlohmann::json;
using glassbot::testing::SweepEpisodes;

const char* const kTinyGrid = "tests/data/sweeps/tiny_grid.yaml";

// A sweep over the corridor scene, written inline; `body` follows the scene, the detectors and
// the controller (turn).
Sweep Parse(const std::string& body, const std::string& detectors = "[truth, none]") {
  return ParseSweep("scene: scenes/corridor_pane.yaml\ndetectors: " + detectors +
                        "\ncontrollers: [turn]\n" + body,
                    "test.yaml", ".");
}

std::string ParseError(const std::string& text) {
  try {
    ParseSweep(text, "bad.yaml", ".");
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return "";
}

const scenes::Object& Named(const scenes::Scene& scene, const std::string& name) {
  for (const scenes::Object& o : scene.objects)
    if (o.name == name) return o;
  throw std::runtime_error("no object " + name);
}

SweepRunOptions Quiet() {
  SweepRunOptions options;
  options.progress = false;
  return options;
}

TEST(SweepTest, AGridRunsEveryCombinationOnceForEachDetector) {
  const Sweep sweep = Parse(R"(sampling: {method: grid, repeats: 2}
parameters:
  - {name: dx, object: glass_pane, field: x, range: [-1, 1], steps: 3}
  - {name: yaw, object: glass_pane, field: yaw_deg, values: [0, 15, 30, 45]}
)");
  ASSERT_EQ(sweep.samples, 3 * 4 * 2);
  ASSERT_EQ(sweep.EpisodeCount(), 3 * 4 * 2 * 2);
  std::map<std::pair<double, double>, int> seen;
  std::set<std::uint64_t> seeds;
  for (int id = 0; id < sweep.EpisodeCount(); ++id) {
    const SweepEpisode e = MakeSweepEpisode(sweep, id);
    EXPECT_EQ(e.id, id);
    EXPECT_EQ(e.sample, id / 2);
    EXPECT_EQ(e.agent.detector, id % 2 == 0 ? "truth" : "none");
    EXPECT_EQ(e.agent.controller, "turn");
    ++seen[{e.parameters[0].number, e.parameters[1].number}];
    seeds.insert(e.seed);
  }
  EXPECT_EQ(seen.size(), 12u);
  for (const auto& [values, count] : seen) {
    EXPECT_EQ(count, 2 * 2) << values.first << ", " << values.second;  // repeats x detectors
    EXPECT_THAT((std::vector<double>{-1, 0, 1}), ::testing::Contains(values.first));
  }
  EXPECT_EQ(seeds.size(), 24u);  // one seed per sample, shared by its detectors
  EXPECT_THROW(MakeSweepEpisode(sweep, sweep.EpisodeCount()), Error);
  EXPECT_THROW(MakeSweepEpisode(sweep, -1), Error);
}

TEST(SweepTest, ALatinHypercubePutsOneSampleInEveryStratumOfEveryParameter) {
  const int n = 40;
  const Sweep sweep = Parse("sampling: {method: latin_hypercube, samples: " + std::to_string(n) +
                            R"(, seed: 9}
parameters:
  - {name: dx, object: glass_pane, field: x, range: [-2.8, -0.8]}
  - {name: dy, object: glass_pane, field: y, range: [-0.3, 1.0]}
  - {name: glass, material: clear_glass, variants: [{label: a, opacity: 0.1}, {label: b, opacity: 0.5}]}
)");
  ASSERT_EQ(sweep.EpisodeCount(), 2 * n);
  std::vector<std::set<int>> strata(2);
  std::map<std::string, int> labels;
  for (int sample = 0; sample < n; ++sample) {
    const SweepEpisode e = MakeSweepEpisode(sweep, 2 * sample);
    const double dx = e.parameters[0].number, dy = e.parameters[1].number;
    ASSERT_GE(dx, -2.8);
    ASSERT_LT(dx, -0.8);
    ASSERT_GE(dy, -0.3);
    ASSERT_LT(dy, 1.0);
    strata[0].insert(static_cast<int>(std::floor((dx + 2.8) / 2.0 * n)));
    strata[1].insert(static_cast<int>(std::floor((dy + 0.3) / 1.3 * n)));
    ++labels[e.parameters[2].label];
  }
  EXPECT_EQ(strata[0].size(), static_cast<std::size_t>(n));
  EXPECT_EQ(strata[1].size(), static_cast<std::size_t>(n));
  EXPECT_EQ(labels["a"], n / 2);
  EXPECT_EQ(labels["b"], n / 2);

  // a pure function of (sweep, id); another seed samples elsewhere
  const SweepEpisode again =
      MakeSweepEpisode(Parse(R"(sampling: {method: latin_hypercube, samples: 40, seed: 9}
parameters:
  - {name: dx, object: glass_pane, field: x, range: [-2.8, -0.8]}
  - {name: dy, object: glass_pane, field: y, range: [-0.3, 1.0]}
  - {name: glass, material: clear_glass, variants: [{label: a, opacity: 0.1}, {label: b, opacity: 0.5}]}
)"),
                       17);
  EXPECT_EQ(again.parameters[0].number, MakeSweepEpisode(sweep, 17).parameters[0].number);
  const Sweep other = Parse(R"(sampling: {method: latin_hypercube, samples: 40, seed: 10}
parameters:
  - {name: dx, object: glass_pane, field: x, range: [-2.8, -0.8]}
)");
  EXPECT_NE(MakeSweepEpisode(other, 17).parameters[0].number, again.parameters[0].number);
}

TEST(SweepTest, EveryShippedSweepFileLoads) {
  // what results/sweeps.md was made with; a renamed object or material in a base scene shows here
  const std::map<std::string, int> expected_episodes = {
      {"camera_mount.yaml", 5 * 3 * 2 * 3 * 3 * 2},
      {"corridor_pane.yaml", 150 * 4 * 2},
      {"two_panes_gap.yaml", 150 * 4 * 2}};
  std::map<std::string, int> found;
  for (const auto& entry : std::filesystem::directory_iterator("scenes/sweeps"))
    if (entry.path().extension() == ".yaml")
      found[entry.path().filename().string()] = LoadSweep(entry.path().string()).EpisodeCount();
  EXPECT_EQ(found, expected_episodes);
  const Sweep mount = LoadSweep("scenes/sweeps/camera_mount.yaml");
  EXPECT_EQ(mount.heatmap, (std::vector<std::string>{"pitch", "mount_height"}));
  // the grid's first sample: the level camera at the lowest mount
  const SweepEpisode first = MakeSweepEpisode(mount, 0);
  EXPECT_DOUBLE_EQ(first.scene.robot.camera.mount_pitch_deg, 0.0);
  EXPECT_DOUBLE_EQ(first.scene.robot.camera.mount_height, 0.35);
}

TEST(SweepTest, TheSampledParametersChangeTheScene) {
  const Sweep sweep = Parse(R"(sampling: {method: grid}
episode: {goal: [5, 0.5]}
parameters:
  - {name: dx, object: glass_pane, field: x, values: [-1.5]}
  - {name: yaw, object: glass_pane, field: yaw_deg, values: [30]}
  - {name: tall, object: glass_pane, field: size_z, values: [2.0]}
  - {name: glass, material: clear_glass, variants: [{label: frosted, opacity: 0.4, tint: [0.5, 0.6, 0.7]}]}
  - {name: start_y, robot: start, field: y, values: [0.2]}
  - {name: pitch, robot: camera, field: pitch, values: [5]}
  - {name: mast, robot: camera, field: mount_height, values: [0.8]}
)");
  const SweepEpisode e = MakeSweepEpisode(sweep, 0);
  const scenes::Object& base = Named(sweep.base, "glass_pane");
  const scenes::Object& pane = Named(e.scene, "glass_pane");
  EXPECT_NEAR(pane.pose.xyz.x(), base.pose.xyz.x() - 1.5, 1e-12);
  EXPECT_NEAR(pane.pose.yaw, base.pose.yaw + M_PI / 6, 1e-12);
  EXPECT_DOUBLE_EQ(pane.size.z(), 2.0);
  // the pane still stands on the floor, and its mesh has the new height
  EXPECT_NEAR(pane.pose.xyz.z() - pane.size.z() / 2, base.pose.xyz.z() - base.size.z() / 2, 1e-12);
  float top = -1e9f;
  for (const auto& p : pane.mesh->positions) top = std::max(top, p.z());
  EXPECT_NEAR(top, 1.0f, 1e-5f);
  const scenes::Material& glass = e.scene.materials[pane.material];
  EXPECT_FLOAT_EQ(glass.glass.opacity, 0.4f);
  EXPECT_FLOAT_EQ(glass.glass.tint.x(), 0.5f);
  EXPECT_FLOAT_EQ(glass.glass.ior, sweep.base.materials[pane.material].glass.ior);  // unset: kept
  EXPECT_DOUBLE_EQ(e.scene.robot.start.y, sweep.base.robot.start.y + 0.2);
  // camera fields are set, not offset; the one not swept keeps the scene's value
  EXPECT_DOUBLE_EQ(e.scene.robot.camera.mount_pitch_deg, 5.0);
  EXPECT_DOUBLE_EQ(e.scene.robot.camera.mount_height, 0.8);
  EXPECT_DOUBLE_EQ(e.scene.robot.camera.hfov_deg, sweep.base.robot.camera.hfov_deg);
  EXPECT_EQ(e.scene.goal.position, Eigen::Vector2d(5, 0.5));
  EXPECT_EQ(e.parameters[3].label, "frosted");
  // the floor channel the pane stands in moved and turned with it
  const scenes::Object& channel = Named(e.scene, "glass_pane/floor_channel");
  EXPECT_NEAR(channel.pose.yaw, pane.pose.yaw, 1e-12);
  EXPECT_TRUE(channel.pose.xyz.head<2>().isApprox(pane.pose.xyz.head<2>(), 1e-9));
  EXPECT_NEAR(channel.pose.xyz.z(), Named(sweep.base, "glass_pane/floor_channel").pose.xyz.z(),
              1e-9);
  // the base scene is untouched
  EXPECT_DOUBLE_EQ(Named(sweep.base, "glass_pane").size.z(), base.size.z());
}

TEST(SweepTest, EpisodeOptionsSetTheControllersAndTheDetectorOfEveryEpisode) {
  const Sweep sweep = Parse(R"(sampling: {method: grid}
episode: {controller: {drive_on_m: 0.3, clear_frames: 5}, planner: {max_speed: 0.4, speed_samples: 8},
          detector: {k: 16}}
parameters: []
)");
  EXPECT_DOUBLE_EQ(sweep.episode.planner.max_speed, 0.4);
  EXPECT_EQ(sweep.episode.planner.speed_samples, 8);
  EXPECT_DOUBLE_EQ(sweep.episode.planner.horizon_s, controller::PlannerOptions{}.horizon_s);
  EXPECT_DOUBLE_EQ(sweep.episode.controller.drive_on_m, 0.3);
  EXPECT_EQ(sweep.episode.controller.clear_frames, 5);
  EXPECT_DOUBLE_EQ(sweep.episode.controller.turn_rate, controller::TurnOptions{}.turn_rate);  // unset: kept
  EXPECT_EQ(sweep.episode.detector.k, 16);
  // no noise unless asked for
  EXPECT_EQ(sweep.episode.world.odometry_noise, 0.0);
  EXPECT_EQ(sweep.episode.render.noise_sigma, 0.0);
}

TEST(SweepTest, EpisodeNoiseSetsTheOdometryAndTheCameraSensorOfEveryEpisode) {
  const Sweep sweep = Parse(R"(sampling: {method: grid}
episode: {odometry_noise: 0.05, sensor: webcam, render: {noise_sigma: 4}}
parameters: []
)");
  EXPECT_DOUBLE_EQ(sweep.episode.world.odometry_noise, 0.05);
  // the render map's fields override the sensor's preset, the rest of the preset stays
  EXPECT_DOUBLE_EQ(sweep.episode.render.noise_sigma, 4.0);
  EXPECT_DOUBLE_EQ(sweep.episode.render.vignetting, render::Options::Webcam().vignetting);
  EXPECT_DOUBLE_EQ(sweep.episode.render.blur_sigma_px, render::Options::Webcam().blur_sigma_px);
}

TEST(SweepTest, GlassInPathTellsWhetherTheStraightLaneMeetsThePane) {
  // the corridor pane spans y in [-0.95, 0.25] across the lane y = 0; moved by +1.3 it spans
  // [0.35, 1.55], clear of the lane (robot half width 0.2)
  const Sweep sweep = Parse(R"(sampling: {method: grid}
parameters:
  - {name: dy, object: glass_pane, field: y, values: [0, 1.3]}
)");
  EXPECT_TRUE(MakeSweepEpisode(sweep, 0).glass_in_path);
  EXPECT_FALSE(MakeSweepEpisode(sweep, 2).glass_in_path);
}

TEST(SweepTest, BadSweepFilesNameTheFileLineKeyAndValue) {
  const std::string head =
      "scene: scenes/corridor_pane.yaml\ndetectors: [truth]\ncontrollers: [turn]\n";
  const std::string grid = head + "sampling: {method: grid}\n";
  const std::string params = grid + "parameters:\n  - ";  // the first parameter is on line 6
  const struct {
    std::string text, expected;
  } kCases[] = {
      {params + "{name: a, object: glass_pain, field: x, values: [1]}\n",
       "bad.yaml:6:23: parameters[0].object: no object 'glass_pain' in scenes/corridor_pane.yaml "
       "(did you mean 'glass_pane'?)"},
      {params + "{name: a, object: glass_pane/floor_channel, field: x, values: [1]}\n",
       "parameters[0].object: 'glass_pane/floor_channel' is a fitting of 'glass_pane': sweep "
       "'glass_pane' and its fittings follow it"},
      {grid + "paramters: []\n",
       "bad.yaml:5:1: paramters: unknown key 'paramters'; did you mean 'parameters'?"},
      {params + "{name: a, object: glass_pane, field: x, range: [1, -1], steps: 2}\n",
       "parameters[0].range: low must not exceed high"},
      {params + "{name: a, object: glass_pane, field: x, range: [0, 1]}\n",
       "missing required key 'steps'"},
      {head + "sampling: {method: latin_hypercube, samples: 4}\nparameters:\n"
              "  - {name: a, object: glass_pane, field: x, range: [0, 1], steps: 3}\n",
       "'steps' does not apply here"},
      {params + "{name: a, material: clear_glass, field: opacity, values: [1.5]}\n",
       "parameters[0].values[0]: must be in [0, 1], got '1.5'"},
      {params + "{name: a, material: wall_brick, field: opacity, values: [0.5]}\n", "is opaque"},
      {params + "{name: a, object: glass_pane, field: width, values: [1]}\n",
       "expected one of x, y, yaw_deg, size_x, size_y, size_z"},
      {params + "{name: a, object: poster_end, field: size_z, values: [0]}\n", "must be in (0, "},
      {params + "{name: a, object: glass_pane, field: x, values: [1]}\n"
                "  - {name: a, object: glass_pane, field: y, values: [1]}\n",
       "parameter name 'a' given twice"},
      {params + "{name: outcome, robot: start, field: x, values: [1]}\n",
       "is a column of every episode"},
      {params + "{name: a, robot: camera, field: pitch, values: [90]}\n",
       "parameters[0].values[0]: must be in (-90, 90), got '90'"},
      {params + "{name: a, robot: camera, field: yaw_deg, values: [1]}\n",
       "expected one of mount_height, pitch, hfov"},
      {params + "{name: a, robot: mast, field: pitch, values: [1]}\n",
       "expected one of start, camera"},
      {params + "{name: a, object: glass_pane, field: x, values: [1]}\nheatmap: [b]\n",
       "heatmap[0]: is not a parameter of this sweep, got 'b'"},
      {params + "{name: g, material: clear_glass, variants: [{label: c}]}\nheatmap: [g]\n",
       "has variants, not numbers"},
      {"scene: scenes/corridor_pane.yaml\ndetectors: [crbb]\ncontrollers: [turn]\n"
       "sampling: {method: grid}\nparameters: []\n",
       "bad.yaml:2:13: detectors[0]: detector: 'crbb' is not one of crba, net, onnx:FILE, truth, none"},
      {"scene: scenes/corridor_pane.yaml\ndetectors: [truth, truth]\ncontrollers: [turn]\n"
       "sampling: {method: grid}\nparameters: []\n",
       "detector given twice"},
      {"scene: scenes/corridor_pane.yaml\ndetectors: []\ncontrollers: [turn]\n"
       "sampling: {method: grid}\nparameters: []\n",
       "expected at least one detector"},
      {"scene: scenes/corridor_pane.yaml\ndetectors: [truth]\ncontrollers: [planer]\n"
       "sampling: {method: grid}\nparameters: []\n",
       "controller: 'planer' is not one of turn, planner"},
      // a sweep file from before detectors and controllers were named apart
      {"scene: scenes/corridor_pane.yaml\ncontrollers: [crba, oracle]\n"
       "sampling: {method: grid}\nparameters: []\n",
       "controllers[0]: controller: 'crba' is a detector now: write detector crba and controller "
       "turn"},
      {"scene: scenes/corridor_pane.yaml\ncontrollers: [oracle]\nsampling: {method: grid}\n"
       "parameters: []\n",
       "'oracle' is a detector now: write detector truth"},
      {"scene: scenes/corridor_pane.yaml\ncontrollers: [turn]\nsampling: {method: grid}\n"
       "parameters: []\n",
       "missing required key 'detectors'"},
      {"scene: scenes/nowhere.yaml\ndetectors: [truth]\ncontrollers: [turn]\nparameters: []\n",
       "bad.yaml:1:8: scene: cannot read the scene"},
      {head + "sampling: {method: grid\n", "malformed YAML"},
      {grid + "episode: {max_time: -3}\nparameters: []\n",
       "episode.max_time: must be > 0, got '-3'"},
      {grid + "episode:\n  controller: {drive_on: 1}\nparameters: []\n",
       "bad.yaml:6:16: episode.controller.drive_on: unknown key 'drive_on'; did you mean "
       "'drive_on_m'?"},
      {grid + "episode: {controller: {clear_frames: 2.5}}\nparameters: []\n",
       "episode.controller.clear_frames: controller option clear_frames = '2.5' is not an integer"},
      {grid + "episode: {controller: {turn_rate: -1}}\nparameters: []\n",
       "controller option turn_rate = -1 must be > 0"},
      {grid + "episode: {detector: {k: 0}}\nparameters: []\n", "detector option k = 0 violates"},
      {grid + "episode: {planner: {max_speed: 0}}\nparameters: []\n",
       "planner option max_speed = 0 must be > 0"},
      {grid + "episode: {odometry_noise: 0.6}\nparameters: []\n",
       "episode.odometry_noise: must be in [0, 0.5], got '0.6'"},
      {grid + "episode: {sensor: fisheye}\nparameters: []\n",
       "episode.sensor: expected one of clean, webcam"},
      {grid + "episode: {render: {noise_sigma: 90}}\nparameters: []\n",
       "render options: noise_sigma = 90 must be in [0, 50]"},
      {grid + "episode: {render: {nois: 1}}\nparameters: []\n",
       "bad.yaml:5:20: episode.render.nois: unknown key 'nois'; expected one of: near_m"},
      {grid + "episode: {planner: {max_sped: 1}}\nparameters: []\n",
       "episode.planner.max_sped: unknown key 'max_sped'; did you mean 'max_speed'?"},
  };
  for (const auto& c : kCases) EXPECT_THAT(ParseError(c.text), HasSubstr(c.expected)) << c.text;
}

TEST(SweepTest, ShardsRunApartAndMergedEqualTheUnshardedSweepEpisodeForEpisode) {
  const TempDir dir;
  const Sweep sweep = LoadSweep(kTinyGrid);
  SweepRunOptions options = Quiet();
  const SweepRunSummary whole = RunSweep(sweep, (dir.path() / "whole").string(), options);
  EXPECT_EQ(whole.ran, sweep.EpisodeCount());
  EXPECT_EQ(whole.errors, 0);
  std::vector<std::string> shards;
  for (int i = 0; i < 3; ++i) {
    options.shard_index = i;
    options.shard_count = 3;
    shards.push_back((dir.path() / ("shard-" + std::to_string(i))).string());
    const SweepRunSummary s = RunSweep(sweep, shards.back(), options);
    EXPECT_EQ(s.ran, 4);
    for (const auto& [id, record] : SweepEpisodes(shards.back())) EXPECT_EQ(id % 3, i);
  }
  // merging only two shards finds the third missing
  try {
    MergeSweeps({shards[0], shards[1]}, (dir.path() / "partial").string());
    ADD_FAILURE() << "merge of two of three shards succeeded";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("4 of 12 episodes are missing (ids 2 5 8 11)"));
  }
  EXPECT_THROW(
      MergeSweeps({shards[0], shards[0], shards[1], shards[2]}, (dir.path() / "doubled").string()),
      Error);
  EXPECT_EQ(MergeSweeps(shards, (dir.path() / "merged").string()), 12);
  EXPECT_EQ(SweepEpisodes((dir.path() / "merged").string()),
            SweepEpisodes((dir.path() / "whole").string()));
}

TEST(SweepTest, ParallelJobsAndResumeGiveTheSameEpisodesExactlyOnce) {
  const TempDir dir;
  const Sweep sweep = LoadSweep(kTinyGrid);
  SweepRunOptions options = Quiet();
  RunSweep(sweep, (dir.path() / "serial").string(), options);

  // a run cut short: a few lines and a torn one, as a kill in the middle of a write leaves
  options.jobs = 2;
  const std::filesystem::path cut = dir.path() / "cut";
  options.shard_count = 1;
  RunSweep(sweep, cut.string(), options);
  {
    std::string text = ReadFile(cut / "episodes.jsonl");
    std::size_t keep = 0;
    for (int i = 0; i < 5; ++i) keep = text.find('\n', keep) + 1;
    const std::string torn = text.substr(keep, 40);  // half of the next line
    WriteFileAtomically(cut / "episodes.jsonl", text.substr(0, keep) + torn);
  }
  try {
    RunSweep(sweep, cut.string(), options);
    ADD_FAILURE() << "a second run without --resume went on";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("pass --resume"));
  }
  options.resume = true;
  const SweepRunSummary resumed = RunSweep(sweep, cut.string(), options);
  EXPECT_EQ(resumed.skipped, 5);
  EXPECT_EQ(resumed.ran, 7);
  EXPECT_EQ(SweepEpisodes(cut.string()), SweepEpisodes((dir.path() / "serial").string()));
  // resuming a finished sweep runs nothing
  EXPECT_EQ(RunSweep(sweep, cut.string(), options).ran, 0);
  // a directory of another shard is refused
  options.shard_count = 2;
  EXPECT_THROW(RunSweep(sweep, cut.string(), options), Error);
}

// Two placements of the pane, half-second episodes at 32x24: the cheapest sweep with crba.
const char* const kTwoTinyPlacements = R"(sampling: {method: grid}
episode: {max_time: 0.5, width: 32, height: 24}
parameters:
  - {name: dx, object: glass_pane, field: x, values: [0, 1]}
)";

// A retrained reward model makes crba another detector: its sweep is neither resumed nor merged
// with episodes of the old model.
TEST(SweepTest, ASweepIsNotResumedOrMergedAcrossARetrainedModel) {
  const TempDir dir;
  const std::filesystem::path model = dir.path() / "model.json";
  std::filesystem::copy_file(detector::DefaultModelPath(), model);
  Sweep sweep = Parse(kTwoTinyPlacements, "[crba]");
  sweep.episode.model_path = model.string();
  SweepRunOptions options = Quiet();
  options.shard_count = 2;
  const std::string a = (dir.path() / "a").string(), b = (dir.path() / "b").string();
  RunSweep(sweep, a, options);
  EXPECT_EQ(json::parse(ReadFile(
                (std::filesystem::path(a) / "sweep.json").string()))["model"]["crba"]["path"],
            model.string());

  detector::RewardModel retrained = detector::RewardModel::Load(model.string());
  retrained.ensemble.threshold = 0.9;
  retrained.Save(model.string());
  options.resume = true;
  try {
    RunSweep(sweep, a, options);
    ADD_FAILURE() << "resumed across a retrain";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("retrained?"));
  }
  options.resume = false;
  options.shard_index = 1;
  RunSweep(sweep, b, options);
  try {
    MergeSweeps({a, b}, (dir.path() / "merged").string());
    ADD_FAILURE() << "merged shards of two models";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("was swept with the models"));
  }
}

TEST(SweepTest, AnEpisodeThatThrowsIsRecordedAsAnErrorAndTheSweepGoesOn) {
  const TempDir dir;
  Sweep sweep = Parse(kTwoTinyPlacements, "[crba, none]");
  // crba cannot load its reward model: its episodes throw, none's run
  sweep.episode.model_path = (dir.path() / "missing_model.json").string();
  const SweepRunSummary s = RunSweep(sweep, (dir.path() / "out").string(), Quiet());
  EXPECT_EQ(s.ran, 4);
  EXPECT_EQ(s.errors, 2);
  for (const auto& [id, record] : SweepEpisodes((dir.path() / "out").string())) {
    if (record["detector"] == "crba") {
      EXPECT_EQ(record["outcome"], "error");
      EXPECT_THAT(record["message"].get<std::string>(), HasSubstr("missing_model.json"));
      EXPECT_TRUE(record["params"].contains("dx"));
    } else {
      EXPECT_EQ(record["outcome"], "timeout");
    }
  }
}

// `--detector` and `--controller` replace the file's lists: another sweep, with its own
// fingerprint, whose replay commands repeat the flags.
TEST(SweepTest, DetectorAndControllerFlagsReplaceTheFilesLists) {
  Sweep sweep = LoadSweep(kTinyGrid);
  const std::string fingerprint = sweep.fingerprint;
  OverrideAgents(sweep, {"none"}, {});
  EXPECT_EQ(sweep.detectors, (std::vector<std::string>{"none"}));
  EXPECT_EQ(sweep.controllers, (std::vector<std::string>{"turn"}));
  EXPECT_EQ(sweep.EpisodeCount(), 6);
  EXPECT_EQ(sweep.agent_flags, "--detector none");
  EXPECT_NE(sweep.fingerprint, fingerprint);
  EXPECT_EQ(MakeSweepEpisode(sweep, 5).agent.detector, "none");

  const TempDir dir;
  const std::string out = (dir.path() / "s").string();
  RunSweep(sweep, out, Quiet());
  for (const auto& [id, record] : SweepEpisodes(out)) {
    EXPECT_EQ(record["detector"], "none");
    EXPECT_EQ(record["controller"], "turn");
  }
  EXPECT_THAT(
      ReadFile(WriteSweepReport(out).report_md),
      HasSubstr("glassbot run --sweep " + std::string(kTinyGrid) + " --detector none --episode "));

  const auto error = [](const std::vector<std::string>& detectors,
                        const std::vector<std::string>& controllers) {
    Sweep s = LoadSweep(kTinyGrid);
    try {
      OverrideAgents(s, detectors, controllers);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error({"blind"}, {}),
              HasSubstr("--detector blind: detector: 'blind' is now called none"));
  EXPECT_THAT(error({"none", "none"}, {}), HasSubstr("--detector none: given twice"));
  EXPECT_THAT(error({}, {"crba"}),
              HasSubstr("--controller crba: controller: 'crba' is a detector now"));
}

TEST(SweepTest, WilsonIntervalsMatchTheTextbook) {
  const Interval none = WilsonInterval(0, 10);
  EXPECT_NEAR(none.lo, 0.0, 1e-12);
  EXPECT_NEAR(none.hi, 0.2775, 1e-4);
  const Interval half = WilsonInterval(5, 10);
  EXPECT_NEAR(half.lo, 0.2366, 1e-4);
  EXPECT_NEAR(half.hi, 0.7634, 1e-4);
  const Interval all = WilsonInterval(20, 20);
  EXPECT_NEAR(all.lo, 0.8389, 1e-4);
  EXPECT_NEAR(all.hi, 1.0, 1e-12);
  EXPECT_EQ(WilsonInterval(0, 0).hi, 1.0);
}

TEST(SweepTest, TheReportHasATidyCsvRateTablesHeatmapsAndReplayCommands) {
  const TempDir dir;
  const Sweep sweep = LoadSweep(kTinyGrid);
  const std::string out = (dir.path() / "s").string();
  RunSweep(sweep, out, Quiet());
  const SweepReportFiles files = WriteSweepReport(out);
  const std::string csv = ReadFile(files.summary_csv);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + sweep.EpisodeCount());
  EXPECT_THAT(csv,
              HasSubstr("id,sample,scene,detector,controller,seed,pane_x,pane_yaw,glass_in_path,"
                        "outcome"));
  const std::string md = ReadFile(files.report_md);
  EXPECT_THAT(md, HasSubstr("| none | turn | corridor_pane | 6 |"));
  EXPECT_THAT(md, HasSubstr("| truth | turn | corridor_pane | 6 |"));
  EXPECT_THAT(md, HasSubstr("glassbot run --sweep " + std::string(kTinyGrid) + " --episode "));
  ASSERT_EQ(files.heatmaps.size(), 2u);  // one per detector and controller, over pane_x
  EXPECT_THAT(files.heatmaps[0], HasSubstr("heatmap_truth_turn.png"));
  const cv::Mat heatmap = cv::imread(files.heatmaps[0]);
  EXPECT_FALSE(heatmap.empty());
  EXPECT_THROW(WriteSweepReport((dir.path() / "nothing").string()), Error);
}

TEST(SweepTest, TheHeatmapKeyChoosesTheAxesOfTheReportsHeatMaps) {
  // by default the tiny grid's map is one row over pane_x, its only placement parameter; named,
  // the axes are pane_yaw (2 levels across) and pane_x (3 levels up)
  const TempDir dir;
  const Sweep sweep = Parse(R"(sampling: {method: grid, seed: 3}
episode: {max_time: 1, width: 64, height: 48, goal: [4.0, 0.0]}
parameters:
  - {name: pane_x, object: glass_pane, field: x, range: [-2.6, -2.2], steps: 3}
  - {name: pane_yaw, object: glass_pane, field: yaw_deg, values: [0, 20]}
heatmap: [pane_yaw, pane_x]
)",
                            "[none]");
  EXPECT_EQ(sweep.heatmap, (std::vector<std::string>{"pane_yaw", "pane_x"}));
  const std::string out = (dir.path() / "s").string();
  RunSweep(sweep, out, Quiet());
  const SweepReportFiles files = WriteSweepReport(out);
  EXPECT_THAT(ReadFile(files.report_md), HasSubstr("## Collision rate over pane_yaw and pane_x"));
  ASSERT_EQ(files.heatmaps.size(), 1u);
  const cv::Mat named = cv::imread(files.heatmaps[0]);

  const std::string default_out = (dir.path() / "d").string();
  RunSweep(LoadSweep(kTinyGrid), default_out, Quiet());
  const cv::Mat by_placement = cv::imread(WriteSweepReport(default_out).heatmaps[0]);
  // cells are 64 px: 2 x 3 cells against 3 x 1
  EXPECT_EQ(named.cols - by_placement.cols, -64);
  EXPECT_EQ(named.rows - by_placement.rows, 2 * 64);
}

}  // namespace
}  // namespace glassbot::sim
