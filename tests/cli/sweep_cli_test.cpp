// `glassbot sweep` as a user meets it: a sweep killed with SIGKILL and resumed has every
// episode once with the results of an uninterrupted one; bad sweep files fail before any
// episode (exit 2, no output); merge and report; `run --sweep --episode` replays an episode.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>

#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"
#include "sweep_records.hpp"

namespace glassbot {
namespace {

using ::testing::HasSubstr;
using json = nlohmann::json;
using testing::RunGlassbot;
using testing::SweepEpisodes;

class SweepCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() /
           ("glassbot_sweep_cli_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }

  std::filesystem::path dir_;
};

int CountLines(const std::string& path) {
  if (!std::filesystem::exists(path)) return 0;
  const std::string text = ReadFile(path);
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST_F(SweepCommandTest, AKilledSweepResumedHasEveryEpisodeOnceAndTheUninterruptedResults) {
  const auto whole =
      RunGlassbot("sweep " + testing::kTinySweep + " --out " + Path("whole") + " --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  const int total = CountLines(Path("whole") + "/episodes.jsonl");
  ASSERT_EQ(total, 12);

  // start the same sweep, SIGKILL it once a few episodes are written
  const std::string out = Path("killed");
  const pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::execl(GLASSBOT_CLI, GLASSBOT_CLI, "sweep", testing::kTinySweep.c_str(), "--out", out.c_str(),
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int seen = 0;
  for (int i = 0; i < 60000 && seen < 3; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    seen = CountLines(out + "/episodes.jsonl");
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the sweep finished before it could be killed";
  const int before = CountLines(out + "/episodes.jsonl");
  ASSERT_LT(before, total) << "the sweep finished before it could be killed";
  ASSERT_GE(before, 3);

  const auto resumed =
      RunGlassbot("sweep " + testing::kTinySweep + " --out " + out + " --resume --jobs 2");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr(std::to_string(before) + " already done"));
  EXPECT_EQ(SweepEpisodes(out), SweepEpisodes(Path("whole")));
}

// A disk that fills up mid-sweep (here a file-size limit, `ulimit -f`, which fails writes as a
// full disk does): one clear line and exit 2, with one job or two (a worker thread's failed
// write used to end the process in std::terminate, and SIGXFSZ killed it mid-line), and an
// episodes.jsonl of whole lines that --resume completes to the uninterrupted results.
TEST_F(SweepCommandTest, AFullDiskEndsTheSweepWithOneLineAndAnIntactFileThatResumes) {
  const auto whole =
      RunGlassbot("sweep " + testing::kTinySweep + " --out " + Path("whole") + " --quiet");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  for (const std::string jobs : {"1", "2"}) {
    const std::string out = Path("full_" + jobs);
    // 6 KB: sweep.json and a few episode lines fit
    const auto full =
        testing::RunShell("bash -c 'ulimit -f 6; exec " + std::string(GLASSBOT_CLI) + " sweep " +
                          testing::kTinySweep + " --out " + out + " --quiet --jobs " + jobs + "'");
    EXPECT_EQ(full.exit_code, 2) << full.output;
    EXPECT_THAT(full.output, HasSubstr("episodes.jsonl: cannot append an episode: File too large"));
    EXPECT_EQ(std::count(full.output.begin(), full.output.end(), '\n'), 1) << full.output;
    const std::string text = ReadFile(out + "/episodes.jsonl");
    ASSERT_FALSE(text.empty());
    EXPECT_EQ(text.back(), '\n') << "a torn last line";
    const int before = CountLines(out + "/episodes.jsonl");
    EXPECT_LT(before, 12);
    EXPECT_EQ(static_cast<int>(SweepEpisodes(out).size()), before);

    const auto resumed =
        RunGlassbot("sweep " + testing::kTinySweep + " --out " + out + " --resume --quiet");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    EXPECT_EQ(SweepEpisodes(out), SweepEpisodes(Path("whole")));
  }
}

TEST_F(SweepCommandTest, BadSweepFilesFailBeforeAnyEpisodeWithExitCodeTwo) {
  WriteFileAtomically(dir_ / "bad.yaml",
                      "scene: " + std::filesystem::absolute("scenes/corridor_pane.yaml").string() +
                          "\ndetectors: [truth]\ncontrollers: [turn]\nsampling: {method: grid}\n"
                          "parameters:\n"
                          "  - {name: a, object: glass_pane, field: yaw, values: [10]}\n");
  const auto r = RunGlassbot("sweep " + Path("bad.yaml") + " --out " + Path("out"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:6:"));
  EXPECT_THAT(r.output, HasSubstr("parameters[0].field: expected one of x, y, yaw_deg"));
  EXPECT_FALSE(std::filesystem::exists(Path("out")));

  const auto missing = RunGlassbot("sweep " + Path("nowhere.yaml") + " --out " + Path("out"));
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  EXPECT_THAT(missing.output, HasSubstr("nowhere.yaml"));
  const auto shard =
      RunGlassbot("sweep " + testing::kTinySweep + " --out " + Path("out") + " --shard 3/3");
  EXPECT_EQ(shard.exit_code, 2) << shard.output;
  EXPECT_THAT(shard.output, HasSubstr("--shard: '3/3' is not I/N"));
  const auto detector =
      RunGlassbot("sweep " + testing::kTinySweep + " --out " + Path("out") + " --detector oracle");
  EXPECT_EQ(detector.exit_code, 2) << detector.output;
  EXPECT_THAT(detector.output,
              HasSubstr("--detector oracle: detector: 'oracle' is now called truth"));
  const auto controller =
      RunGlassbot("sweep " + testing::kTinySweep + " --out " + Path("out") + " --controller blind");
  EXPECT_EQ(controller.exit_code, 2) << controller.output;
  EXPECT_THAT(controller.output, HasSubstr("'blind' is a detector now: write detector none"));
  EXPECT_FALSE(std::filesystem::exists(Path("out")));
}

TEST_F(SweepCommandTest, ShardsMergeAndReportAndTheReportedCommandReplaysAnEpisode) {
  for (int i = 0; i < 2; ++i) {
    const auto r = RunGlassbot("sweep " + testing::kTinySweep + " --out " +
                               Path("shard-" + std::to_string(i)) + " --shard " +
                               std::to_string(i) + "/2 --quiet");
    ASSERT_EQ(r.exit_code, 0) << r.output;
  }
  const auto partial = RunGlassbot("sweep merge " + Path("shard-0") + " --out " + Path("all"));
  EXPECT_EQ(partial.exit_code, 2) << partial.output;
  EXPECT_THAT(partial.output, HasSubstr("6 of 12 episodes are missing"));
  const auto merge = RunGlassbot("sweep merge " + Path("shard-0") + " " + Path("shard-1") +
                                 " --out " + Path("all"));
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  const auto report = RunGlassbot("sweep report " + Path("all"));
  ASSERT_EQ(report.exit_code, 0) << report.output;
  EXPECT_TRUE(std::filesystem::exists(Path("all") + "/summary.csv"));
  EXPECT_TRUE(std::filesystem::exists(Path("all") + "/heatmap_truth_turn.png"));
  const std::string md = ReadFile(Path("all") + "/report.md");
  const std::string command = "glassbot run --sweep " + testing::kTinySweep + " --episode ";
  ASSERT_THAT(md, HasSubstr(command));

  // replay the first worst episode with the command the report gives
  const std::size_t at = md.find(command) + command.size();
  const int id = std::stoi(md.substr(at));
  const auto replay = RunGlassbot("run --sweep " + testing::kTinySweep + " --episode " +
                                  std::to_string(id) + " --out " + Path("replay"));
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  json summary = json::parse(ReadFile(Path("replay") + "/summary.json"));
  const json recorded = SweepEpisodes(Path("all")).at(id);
  for (const char* key :
       {"outcome", "detector", "controller", "seed", "time_s", "path_length_m", "frames"})
    EXPECT_EQ(summary[key], recorded[key]) << key;
  const auto both =
      RunGlassbot("run scenes/corridor_pane.yaml --sweep " + testing::kTinySweep + " --episode 1");
  EXPECT_EQ(both.exit_code, 2) << both.output;
}

}  // namespace
}  // namespace glassbot
