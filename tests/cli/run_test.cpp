// `glassbot run` as a user meets it: one line with the outcome, the files, exit codes.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <utility>

#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot {
namespace {

using testing::RunGlassbot;

// A crate in the robot's way and a goal behind it.
constexpr char kCrateScene[] = R"(
materials:
  - {name: grey, color: [0.5, 0.5, 0.5]}
floor: {material: grey, size: [10, 10]}
objects:
  - {name: crate, shape: box, size: [0.3, 0.8, 0.6], pose: {xyz: [2, 0, 0.3]}, material: grey}
goal: {position: [4, 0], radius: 0.3}
time_limit: 20
)";

class RunCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    // per process too: two suites running at once (CI beside a developer's run) would
    // otherwise remove each other's files
    dir_ = std::filesystem::temp_directory_path() /
           ("glassbot_run_test_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    WriteFileAtomically(dir_ / "crate.yaml", kCrateScene);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

TEST_F(RunCommandTest, ARunWithoutDetectorPrintsTheOutcomeAndWritesTheFiles) {
  auto r =
      RunGlassbot("run " + Path("crate.yaml") + " --detector none --seed 3 --out " + Path("out"));
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("collision: crate none/turn seed 3", 0), 0u) << r.output;
  EXPECT_NE(r.output.find("hit crate"), std::string::npos) << r.output;
  const std::string summary = ReadFile(dir_ / "out" / "summary.json");
  EXPECT_NE(summary.find("\"outcome\": \"collision\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"obstacle\": \"crate\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"detector\": \"none\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"controller\": \"turn\""), std::string::npos) << summary;
  EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / "trajectory.csv"));
}

TEST_F(RunCommandTest, SameSeedWritesTheSameTrajectory) {
  const std::string base = "run " + Path("crate.yaml") + " --detector none --max-time 3 ";
  ASSERT_EQ(RunGlassbot(base + "--out " + Path("a")).exit_code, 0);
  ASSERT_EQ(RunGlassbot(base + "--out " + Path("b")).exit_code, 0);
  EXPECT_EQ(ReadFile(dir_ / "a" / "trajectory.csv"), ReadFile(dir_ / "b" / "trajectory.csv"));
}

// Without noise every seed drives alike (none, truth and net draw nothing); the odometry's noise
// and the camera's sensor model make the seed matter, and the same seed still repeats itself.
TEST_F(RunCommandTest, NoiseMakesTheSeedMatterAndTheSameSeedRepeats) {
  WriteFileAtomically(dir_ / "laser.yaml", std::string(kCrateScene) + "robot: {range_sensor: {}}\n");
  const std::string base =
      "run " + Path("laser.yaml") + " --detector truth --controller planner --max-time 3 ";
  const auto trajectory = [&](const std::string& flags, const std::string& out) {
    const auto r = RunGlassbot(base + flags + " --out " + Path(out));
    EXPECT_EQ(r.exit_code, 0) << flags << "\n" << r.output;
    return ReadFile(dir_ / out / "trajectory.csv");
  };
  EXPECT_EQ(trajectory("--seed 1", "exact1"), trajectory("--seed 2", "exact2"));
  const std::string noisy1 = trajectory("--odometry-noise 0.05 --seed 1", "noisy1");
  EXPECT_NE(noisy1, trajectory("--odometry-noise 0.05 --seed 2", "noisy2"));
  EXPECT_EQ(noisy1, trajectory("--odometry-noise 0.05 --seed 1", "noisy1_again"));
  EXPECT_NE(noisy1, ReadFile(dir_ / "exact1" / "trajectory.csv"));
  // the webcam's noise is in the frames the detector gets, seeded by --seed
  const std::string frames = "run " + Path("crate.yaml") + " --detector none --max-time 0.3 --frames ";
  for (const char* seed : {"1", "2"}) {
    const auto r = RunGlassbot(frames + "--sensor webcam --seed " + seed + " --out " +
                               Path(std::string("webcam") + seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  ASSERT_EQ(RunGlassbot(frames + "--out " + Path("clean")).exit_code, 0);
  const auto frame = [&](const char* run) {
    return ReadFile(dir_ / run / "frames" / "images" / "000001.png");
  };
  EXPECT_NE(frame("webcam1"), frame("webcam2"));
  EXPECT_NE(frame("webcam1"), frame("clean"));
  // a render option over the sensor's preset: without its noise, the webcam's seed matters not
  for (const char* seed : {"1", "2"}) {
    const auto r = RunGlassbot(frames + "--sensor webcam --render-option noise_sigma=0 --seed " +
                               seed + " --out " + Path(std::string("quiet") + seed));
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  EXPECT_EQ(frame("quiet1"), frame("quiet2"));
  EXPECT_NE(frame("quiet1"), frame("clean"));  // still blurred and vignetted
}

TEST_F(RunCommandTest, ControllerOptionsChangeTheManeuver) {
  const std::string base = "run " + Path("crate.yaml") + " --detector none --max-time 2 ";
  ASSERT_EQ(RunGlassbot(base + "--out " + Path("default")).exit_code, 0);
  const auto r = RunGlassbot(base + "--controller-option cruise_speed=0.2 --controller-option slow_speed=0.1 --out " +
                             Path("slow"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto path = [&](const char* run) {
    const std::string summary = ReadFile(dir_ / run / "summary.json");
    return std::stod(summary.substr(summary.find("\"path_length_m\": ") + 17));
  };
  EXPECT_GT(path("default"), 0.8);  // 0.5 m/s for 2 s, less the start
  EXPECT_LT(path("slow"), 0.45);    // 0.2 m/s
}

// The planner goes round the crate its laser sees (without a laser it hits it), and its options
// change how: a lower top speed takes longer to the goal.
TEST_F(RunCommandTest, ThePlannerGoesRoundWhatItSeesAndItsOptionsChangeHow) {
  WriteFileAtomically(dir_ / "laser.yaml", std::string(kCrateScene) + "robot: {range_sensor: {}}\n");
  auto r = RunGlassbot("run " + Path("crate.yaml") + " --detector none --controller planner --out " +
                       Path("blind"));
  EXPECT_EQ(r.output.rfind("collision: crate none/planner seed 1", 0), 0u) << r.output;
  const std::string base = "run " + Path("laser.yaml") + " --detector none --controller planner ";
  r = RunGlassbot(base + "--out " + Path("default"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.rfind("goal: laser none/planner seed 1", 0), 0u) << r.output;
  r = RunGlassbot(base + "--planner-option max_speed=0.25 --out " + Path("slow"));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  const auto time = [&](const char* run) {
    const std::string summary = ReadFile(dir_ / run / "summary.json");
    EXPECT_NE(summary.find("\"controller\": \"planner\""), std::string::npos) << summary;
    return std::stod(summary.substr(summary.find("\"time_s\": ") + 10));
  };
  EXPECT_GT(time("slow"), 1.5 * time("default"));
  // the planner's modes are trajectory.csv's states
  EXPECT_NE(ReadFile(dir_ / "default" / "trajectory.csv").find(",plan,"), std::string::npos);
}

TEST_F(RunCommandTest, BadInputExitsWithTwoAndWritesNothing) {
  for (const std::string& args :
       {"run " + Path("missing.yaml"), "run " + Path("crate.yaml") + " --controller lidar",
        "run " + Path("crate.yaml") + " --controller blind",
        "run " + Path("crate.yaml") + " --detector lidar",
        "run " + Path("crate.yaml") + " --detector none --detector truth",
        "run " + Path("crate.yaml") + " --detector none --model " + Path("crate.yaml"),
        "run " + Path("crate.yaml") + " --controller-option drive_on=1",
        "run " + Path("crate.yaml") + " --controller-option cruise_speed=0.1",  // < slow_speed
        "run " + Path("crate.yaml") + " --controller planner --planner-option max_speed=0",
        "run " + Path("crate.yaml") + " --controller planner --planner-option speed_samples=1.5",
        "run " + Path("crate.yaml") + " --option k=0",
        "run " + Path("crate.yaml") + " --max-time -1",
        "run " + Path("crate.yaml") + " --sensor fisheye",
        "run " + Path("crate.yaml") + " --odometry-noise 0.6",
        "run " + Path("crate.yaml") + " --odometry-noise -0.1",
        "run " + Path("crate.yaml") + " --render-option noise_sigma=90",
        "run " + Path("crate.yaml") + " --render-option nois=1",
        "run " + Path("crate.yaml") + " --threads 0", "run " + Path("crate.yaml") + " --seed x"}) {
    auto r = RunGlassbot(args + " --out " + Path("bad"));
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "bad")) << args;
  }
  auto r = RunGlassbot("run " + Path("missing.yaml") + " --out " + Path("bad"));
  EXPECT_NE(r.output.find("missing.yaml"), std::string::npos) << r.output;
  r = RunGlassbot("run " + Path("crate.yaml") + " --controller lidar --out " + Path("bad"));
  EXPECT_NE(r.output.find("lidar"), std::string::npos) << r.output;
  r = RunGlassbot("run " + Path("crate.yaml") + " --sensor fisheye --out " + Path("bad"));
  EXPECT_NE(r.output.find("--sensor: fisheye not in {clean,webcam}"), std::string::npos) << r.output;
  r = RunGlassbot("run " + Path("crate.yaml") + " --odometry-noise 0.6 --out " + Path("bad"));
  EXPECT_NE(r.output.find("--odometry-noise: Value 0.6 not in range"), std::string::npos) << r.output;
  // the controller kinds of old: each says which detector it became
  for (const auto& [old, now] :
       {std::pair{"crba", "crba"}, {"oracle", "truth"}, {"blind", "none"}}) {
    r = RunGlassbot("run " + Path("crate.yaml") + " --controller " + old + " --out " + Path("bad"));
    EXPECT_NE(r.output.find(std::string("is a detector now: write detector ") + now +
                            " and controller turn"),
              std::string::npos)
        << r.output;
  }
  r = RunGlassbot("run " + Path("crate.yaml") + " --detector lidar --out " + Path("bad"));
  EXPECT_NE(r.output.find("--detector lidar: detector: 'lidar' is not one of crba"),
            std::string::npos)
      << r.output;
  r = RunGlassbot("run " + Path("crate.yaml") + " --controller-option drive_on=1 --out " + Path("bad"));
  EXPECT_NE(r.output.find("controller option 'drive_on' is unknown"), std::string::npos) << r.output;
  r = RunGlassbot("run " + Path("crate.yaml") + " --planner-option max_sped=1 --out " + Path("bad"));
  EXPECT_NE(r.output.find("planner option 'max_sped' is unknown"), std::string::npos) << r.output;
  r = RunGlassbot("run " + Path("crate.yaml") + " --planner-option safety_margin_m=-1 --out " +
                  Path("bad"));
  EXPECT_NE(r.output.find("planner option safety_margin_m = -1 must be >= 0"), std::string::npos)
      << r.output;
}

}  // namespace
}  // namespace glassbot
