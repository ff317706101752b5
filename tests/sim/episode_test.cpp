// Episodes without a camera (detector none) on tiny code-built scenes: ending at the goal, at the
// first collision or at the time limit; determinism; the files a run writes.
#include "glassbot/sim/episode.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <sstream>
#include <vector>

#include "../scenes/temp_dir.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "test_scenes.hpp"

namespace glassbot::sim {
namespace {

using testing::AddBox;
using testing::EmptyScene;

scenes::Scene GoalAhead() {
  scenes::Scene scene = EmptyScene();
  scene.goal.position = {2.0, 0.5};
  scene.time_limit_s = 20.0;
  return scene;
}

TEST(EpisodeTest, NoDetectorReachesAFreeGoal) {
  const EpisodeResult r = RunEpisode(GoalAhead(), Agent{"none"}, 1);
  EXPECT_EQ(r.summary.outcome, Outcome::kGoal) << r.summary.message;
  EXPECT_TRUE(r.summary.collisions.empty());
  EXPECT_GT(r.summary.path_length_m, 1.7);
  EXPECT_LT(r.summary.path_length_m, 2.5);
  // 10 Hz camera: one trajectory row per frame
  EXPECT_EQ(static_cast<int>(r.trajectory.size()), r.summary.frames);
  EXPECT_NEAR(r.summary.frames, r.summary.time_s * 10.0, 1.5);
  EXPECT_EQ(r.summary.detector, "none");
  EXPECT_EQ(r.summary.controller, "turn");
  EXPECT_EQ(r.summary.anomalies.Total(), 0);
}

TEST(EpisodeTest, NoDetectorHitsTheBoxInItsWayAndTheReportNamesIt) {
  scenes::Scene scene = GoalAhead();
  scene.goal.position = {4.0, 0.0};
  AddBox(scene, "crate", 2.0, 0.0, {0.3, 0.8, 0.6});
  const EpisodeResult r = RunEpisode(scene, Agent{"none"}, 1);
  EXPECT_EQ(r.summary.outcome, Outcome::kCollision);
  ASSERT_EQ(r.summary.collisions.size(), 1u);
  EXPECT_EQ(r.summary.collisions[0].obstacle, "crate");
  EXPECT_NE(r.summary.message.find("crate"), std::string::npos);
  ASSERT_EQ(r.summary.min_clearance.size(), 1u);
  EXPECT_EQ(r.summary.min_clearance[0].obstacle, "crate");
  EXPECT_LT(r.summary.min_clearance[0].min_clearance_m, 0.01);
  // the episode stopped at the collision, long before the time limit
  EXPECT_LT(r.summary.time_s, 6.0);
}

TEST(EpisodeTest, ContinueAfterCollisionRunsToTheLimit) {
  scenes::Scene scene = GoalAhead();
  scene.goal.position = {4.0, 0.0};
  AddBox(scene, "crate", 2.0, 0.0, {0.3, 0.8, 0.6});
  EpisodeOptions options;
  options.continue_after_collision = true;
  options.max_time_s = 8.0;
  const EpisodeResult r = RunEpisode(scene, Agent{"none"}, 1, options);
  EXPECT_EQ(r.summary.outcome, Outcome::kTimeout);
  EXPECT_FALSE(r.summary.collisions.empty());
  EXPECT_NEAR(r.summary.time_s, 8.0, 1e-6);
}

TEST(EpisodeTest, TimeLimitEndsAnUnreachableGoal) {
  scenes::Scene scene = GoalAhead();
  scene.goal.position = {30.0, 0.0};
  EpisodeOptions options;
  options.max_time_s = 3.0;
  const EpisodeResult r = RunEpisode(scene, Agent{"none"}, 1, options);
  EXPECT_EQ(r.summary.outcome, Outcome::kTimeout);
  EXPECT_NEAR(r.summary.time_s, 3.0, 1e-6);
  EXPECT_NEAR(r.trajectory.back().x, 1.4, 0.2);  // ~0.5 m/s after the start-up
}

TEST(EpisodeTest, LatencyDelaysTheStart) {
  EpisodeOptions late;
  late.latency_s = 0.5;
  late.max_time_s = 1.0;
  EpisodeOptions prompt = late;
  prompt.latency_s = 0.0;
  scenes::Scene scene = GoalAhead();
  const EpisodeResult a = RunEpisode(scene, Agent{"none"}, 1, prompt);
  const EpisodeResult b = RunEpisode(scene, Agent{"none"}, 1, late);
  EXPECT_NEAR(b.trajectory[4].x, 0.0, 0.01);  // t = 0.4 s: no command has arrived yet
  EXPECT_GT(a.trajectory[4].x, 0.1);
  EXPECT_LT(b.summary.path_length_m, a.summary.path_length_m - 0.15);
}

TEST(EpisodeTest, SameSeedGivesAnIdenticalTrajectory) {
  scenes::Scene scene = GoalAhead();
  AddBox(scene, "carton", 1.2, 0.3, {0.3, 0.3, 0.3}, scenes::Physics::kDynamic);
  scene.robot.range_sensor.enabled = true;
  EpisodeOptions options;
  options.world.odometry_noise = 0.02;
  options.continue_after_collision = true;
  options.max_time_s = 6.0;
  // the planner keeps what its laser saw in the odometry frame, so the odometry's noise moves
  // the carton in its grid (the goal comes to a controller localised, in the odometry frame:
  // the noise does not move it)
  const Agent agent{"none", "planner"};
  const std::string a = TrajectoryToCsv(RunEpisode(scene, agent, 5, options).trajectory);
  const std::string b = TrajectoryToCsv(RunEpisode(scene, agent, 5, options).trajectory);
  const std::string c = TrajectoryToCsv(RunEpisode(scene, agent, 6, options).trajectory);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);  // the seed drives the odometry noise
}

// The trajectory keeps the pose the controller believed beside the true one: the same without
// odometry noise, drifting from it with the noise (and growing with the distance driven).
TEST(EpisodeTest, TheTrajectoryKeepsTheOdometryBesideTheTruePose) {
  const scenes::Scene scene = GoalAhead();
  EpisodeOptions options;
  options.max_time_s = 4.0;
  const auto drift = [&](double noise) {
    options.world.odometry_noise = noise;
    const EpisodeResult result = RunEpisode(scene, Agent{"none"}, 7, options);
    EXPECT_GT(result.trajectory.size(), 30u);
    double worst = 0.0;
    for (const TrajectoryRow& r : result.trajectory)
      worst = std::max(worst, std::hypot(r.odom_x - r.x, r.odom_y - r.y));
    return worst;
  };
  const double exact = drift(0.0), noisy = drift(0.5);
  EXPECT_LT(exact, 0.02);  // the wheels' rim contacts slip a little (world.cpp)
  EXPECT_GT(noisy, 2 * exact) << "exact " << exact;
}

TEST(EpisodeTest, ARunnerReusedAcrossScenesGivesWhatFreshRunsGive) {
  scenes::Scene near_box = GoalAhead(), far_box = GoalAhead();
  AddBox(near_box, "crate", 1.0, 0.3, {0.3, 0.3, 0.4});
  AddBox(far_box, "crate", 1.6, 0.6, {0.3, 0.3, 0.4});
  EpisodeOptions options;
  options.width = 48;
  options.height = 36;
  options.max_time_s = 2.0;
  EpisodeRunner runner;
  for (const scenes::Scene* scene : {&near_box, &far_box, &near_box})
    for (const Agent& kind : {Agent{"truth"}, Agent{"none"}}) {
      const EpisodeResult reused = runner.Run(*scene, kind, 3, options);
      const EpisodeResult fresh = RunEpisode(*scene, kind, 3, options);
      EXPECT_EQ(TrajectoryToCsv(reused.trajectory), TrajectoryToCsv(fresh.trajectory));
      EXPECT_EQ(reused.summary.outcome, fresh.summary.outcome);
      EXPECT_GE(runner.last_setup_ms(), 0.0);
    }
}

TEST(EpisodeTest, ARunnerReusedAcrossRenderOptionsShowsEachEpisodesSensorModel) {
  // the frames a callback sees come from the runner's one renderer: each episode must get its
  // own sensor model, not the previous episode's nor the defaults
  scenes::Scene scene = GoalAhead();
  AddBox(scene, "crate", 1.0, 0.3, {0.3, 0.3, 0.4});
  EpisodeOptions clean;
  clean.width = 48;
  clean.height = 36;
  clean.max_time_s = 0.3;
  EpisodeOptions noisy = clean;
  noisy.render = render::Options::Webcam();
  const auto frames_of = [](auto&& run) {
    std::vector<cv::Mat> frames;
    run([&](const FrameView& view) { frames.push_back(view.bgr->clone()); });
    return frames;
  };
  EpisodeRunner runner;
  for (const EpisodeOptions* options : {&noisy, &clean, &noisy}) {
    const auto reused = frames_of(
        [&](const FrameCallback& f) { runner.Run(scene, Agent{"none"}, 3, *options, f); });
    const auto fresh = frames_of(
        [&](const FrameCallback& f) { RunEpisode(scene, Agent{"none"}, 3, *options, f); });
    ASSERT_EQ(reused.size(), fresh.size());
    ASSERT_FALSE(reused.empty());
    for (std::size_t i = 0; i < fresh.size(); ++i)
      EXPECT_EQ(cv::norm(reused[i], fresh[i], cv::NORM_INF), 0.0) << "frame " << i;
  }
  // and the sensor model does show: noisy frames differ from clean ones
  const auto a =
      frames_of([&](const FrameCallback& f) { RunEpisode(scene, Agent{"none"}, 3, clean, f); });
  const auto b =
      frames_of([&](const FrameCallback& f) { RunEpisode(scene, Agent{"none"}, 3, noisy, f); });
  EXPECT_GT(cv::norm(a.front(), b.front(), cv::NORM_INF), 0.0);
}

TEST(EpisodeTest, WritesSummaryAndTrajectoryFiles) {
  const scenes::testing::TempDir temp;
  const std::filesystem::path dir = temp.path() / "episode";
  scenes::Scene scene = GoalAhead();
  AddBox(scene, "crate", 1.0, 2.0, {0.3, 0.3, 0.3});
  WriteEpisode(dir.string(), RunEpisode(scene, Agent{"none"}, 3));
  const std::string csv = ReadFile(dir / "trajectory.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "t,x,y,yaw,v,omega,state,highlighted,odom_x,odom_y,odom_yaw");
  EXPECT_NE(csv.find(",cruise,0,"), std::string::npos);
  const std::string json = ReadFile(dir / "summary.json");
  for (const char* key :
       {"\"scene\"", "\"controller\"", "\"seed\"", "\"outcome\"", "\"time_s\"", "\"path_length_m\"",
        "\"collisions\"", "\"min_clearance_m\"", "\"crate\"", "\"frames\"", "\"timing_ms\"",
        "\"physics\"", "\"render\"", "\"detect\"", "\"control\"", "\"real_time_factor\""})
    EXPECT_NE(json.find(key), std::string::npos) << key;
  EXPECT_NE(json.find("\"goal\""), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(EpisodeTest, BadOptionsThrowNamingTheField) {
  EpisodeOptions options;
  options.latency_s = -1;
  try {
    RunEpisode(GoalAhead(), Agent{"none"}, 1, options);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("latency_s"), std::string::npos);
  }
  options = {};
  options.controller.turn_rate = 0;
  EXPECT_THROW(RunEpisode(GoalAhead(), Agent{"none"}, 1, options), Error);
}

TEST(EpisodeTest, OutcomeNamesRoundTrip) {
  for (Outcome o : {Outcome::kGoal, Outcome::kCollision, Outcome::kTimeout})
    EXPECT_EQ(OutcomeFromString(ToString(o)), o);
  EXPECT_THROW(OutcomeFromString("crash"), Error);
}

}  // namespace
}  // namespace glassbot::sim
