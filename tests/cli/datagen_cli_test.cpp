// `glassbot datagen` as a user runs it: a run killed mid-way and resumed ends with exactly the
// files of an uninterrupted run; bad specs and flags exit 2 with one clear line and no output.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <string>

#include "../file_tree.hpp"
#include "cli_runner.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::testing {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class DatagenCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("glassbot_datagen_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    const std::string src = GLASSBOT_SOURCE_DIR;
    spec_ = (dir_ / "spec.yaml").string();
    WriteFileAtomically(spec_,
                        "image: {width: 128, height: 96}\n"
                        "bases: [" +
                            src +
                            "/scenes/datagen/layouts/office.yaml]\n"
                            "glass: {p_none: 0.1, shapes: [pane, box], distance: [1, 3]}\n"
                            "sensor: {noise: [0, 2]}\n");
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string Out(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
  std::string spec_;
};

// Starts glassbot with `args` and SIGKILLs it once it has reported `lines` progress lines.
// Returns false if it ended by itself first.
bool KillAfterProgress(const std::vector<std::string>& args, int lines) {
  int out[2];
  if (pipe(out) != 0) return false;
  const pid_t pid = fork();
  if (pid == 0) {
    dup2(out[1], STDOUT_FILENO);
    close(out[0]);
    std::vector<char*> argv{const_cast<char*>(GLASSBOT_CLI)};
    for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(GLASSBOT_CLI, argv.data());
    _exit(127);
  }
  close(out[1]);
  std::string seen;
  char buffer[256];
  int count = 0;
  bool killed = false;
  for (ssize_t n; (n = read(out[0], buffer, sizeof(buffer))) > 0;) {
    seen.append(buffer, static_cast<std::size_t>(n));
    for (std::size_t at = 0; (at = seen.find("images/s", at)) != std::string::npos; ++at) ++count;
    seen = seen.substr(seen.rfind('\n') == std::string::npos ? 0 : seen.rfind('\n'));
    if (count >= lines) {
      kill(pid, SIGKILL);
      killed = true;
      break;
    }
  }
  close(out[0]);
  int status = 0;
  waitpid(pid, &status, 0);
  return killed && WIFSIGNALED(status);
}

TEST_F(DatagenCliTest, AKilledRunResumedHoldsExactlyTheImagesOfAnUninterruptedOne) {
  const CliResult whole =
      RunGlassbot("datagen " + spec_ + " --out " + Out("whole") + " --count 14 --seed 3");
  ASSERT_EQ(whole.exit_code, 0) << whole.output;
  EXPECT_THAT(whole.output, HasSubstr("wrote 14 images"));
  ASSERT_TRUE(KillAfterProgress({"datagen", spec_, "--out", Out("cut"), "--count", "14", "--seed",
                                 "3", "--jobs", "2", "--progress-interval", "0"},
                                4))
      << "the run ended before it could be killed";
  const CliResult resumed = RunGlassbot("datagen " + spec_ + " --out " + Out("cut") +
                                        " --count 14 --seed 3 --jobs 2 --resume");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_THAT(resumed.output, HasSubstr("already finished"));
  EXPECT_EQ(FileTree(Out("cut")), FileTree(Out("whole")));
}

TEST_F(DatagenCliTest, BadSpecsAndFlagsExitTwoWithOneLineAndWriteNothing) {
  WriteFileAtomically(Out("bad.yaml"), "bases: [x.yaml]\nglass: {distance: [3, 1]}\n");
  CliResult r = RunGlassbot("datagen " + Out("bad.yaml") + " --out " + Out("o") + " --count 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:1:9: bases[0]: "));
  WriteFileAtomically(Out("bad.yaml"), "bases: [" + std::string(GLASSBOT_SOURCE_DIR) +
                                           "/scenes/datagen/layouts/office.yaml]\n"
                                           "glass: {distance: [3, 1]}\n");
  r = RunGlassbot("datagen " + Out("bad.yaml") + " --out " + Out("o") + " --count 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("bad.yaml:2:19: glass.distance: min > max"));
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  WriteFileAtomically(Out("bad.yaml"), "bases: []\ncamera: {fov: 60}\n");
  r = RunGlassbot("datagen " + Out("bad.yaml") + " --out " + Out("o") + " --count 2");
  EXPECT_EQ(r.exit_code, 2);
  r = RunGlassbot("datagen " + spec_ + " --out " + Out("o") + " --count 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("count = 0 must be in [1, 10000000]"));
  EXPECT_FALSE(fs::exists(Out("o")));
  // an existing data set is not overwritten without --resume
  ASSERT_EQ(RunGlassbot("datagen " + spec_ + " --out " + Out("o") + " --count 1").exit_code, 0);
  r = RunGlassbot("datagen " + spec_ + " --out " + Out("o") + " --count 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.output, HasSubstr("already holds a data set"));
}

}  // namespace
}  // namespace glassbot::testing
