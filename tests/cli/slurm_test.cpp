// Slurm for real: a single-node cluster on this machine (scripts/slurm/local-cluster), the
// small test sweep submitted as a job array of scripts/slurm/sweep.sbatch, merged, and
// compared episode for episode with the same sweep run locally.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"
#include "sweep_records.hpp"

namespace glassbot {
namespace {

using json = nlohmann::json;
using testing::CliResult;
using testing::RunGlassbot;
using testing::RunShell;
using testing::SweepEpisodes;

bool HaveTool(const std::string& tool) {
  return RunShell("command -v " + tool + " > /dev/null").exit_code == 0;
}

class SlurmTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "Slurm test skipped: a local slurmd and munged need root";
    for (const char* tool : {"munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue"})
      if (!HaveTool(tool))
        GTEST_SKIP() << "Slurm test skipped: " << tool
                     << " is not installed (scripts/setup installs slurm-wlm and munge)";
    dir_ =
        std::filesystem::temp_directory_path() / ("glassbot_slurm_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    const CliResult start = RunShell("scripts/slurm/local-cluster start " + dir_.string());
    ASSERT_EQ(start.exit_code, 0) << "the local Slurm cluster did not start:\n" << start.output;
    started_ = true;
    env_ = "SLURM_CONF=" + (dir_ / "slurm.conf").string() + " ";
  }
  void TearDown() override {
    if (started_) RunShell("scripts/slurm/local-cluster stop " + dir_.string());
    std::error_code ignored;
    if (!dir_.empty()) std::filesystem::remove_all(dir_, ignored);
  }

  std::filesystem::path dir_;
  std::string env_;
  bool started_ = false;
};

TEST_F(SlurmTest, AJobArrayOfShardsMergesIntoTheLocalSweep) {
  const std::string out = (dir_ / "out").string();
  const CliResult submit = RunShell(
      env_ + "GLASSBOT=" + GLASSBOT_CLI + " sbatch --parsable --array=0-2 --cpus-per-task=1 -o " +
      (dir_ / "slurm-%a.out").string() + " scripts/slurm/sweep.sbatch " + testing::kTinySweep +
      " " + out + " --quiet");
  ASSERT_EQ(submit.exit_code, 0) << submit.output;
  const std::string job = submit.output.substr(0, submit.output.find_first_of(";\n"));

  // wait for the array to leave the queue (polled faster than sbatch --wait does)
  bool finished = false;
  for (int i = 0; i < 600 && !finished; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    finished = RunShell(env_ + "squeue -h -j " + job).output.empty();
  }
  ASSERT_TRUE(finished) << "the job array did not finish in 60 s";
  const CliResult states = RunShell(env_ + "scontrol show job " + job);
  EXPECT_EQ(states.output.find("JobState=FAILED"), std::string::npos) << states.output;
  for (int i = 0; i < 3; ++i)
    EXPECT_THAT(ReadFile((dir_ / ("slurm-" + std::to_string(i) + ".out")).string()),
                ::testing::HasSubstr("task " + std::to_string(i) + "/3"));

  const CliResult merge = RunGlassbot("sweep merge " + out + "/shard-0 " + out + "/shard-1 " + out +
                                      "/shard-2 --out " + out + "/merged");
  ASSERT_EQ(merge.exit_code, 0) << merge.output;
  const CliResult local = RunGlassbot("sweep " + testing::kTinySweep + " --out " +
                                      (dir_ / "local").string() + " --quiet");
  ASSERT_EQ(local.exit_code, 0) << local.output;
  const auto merged = SweepEpisodes(out + "/merged");
  EXPECT_EQ(merged.size(), 12u);
  EXPECT_EQ(merged, SweepEpisodes((dir_ / "local").string()));
}

}  // namespace
}  // namespace glassbot
