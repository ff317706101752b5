// `glassbot synth2d` as a user meets it: a run that writes the data set, and bad flags that exit
// with code 2, one clear line and no output directory.
#include <gtest/gtest.h>

#include <filesystem>

#include "../scenes/temp_dir.hpp"
#include "cli_runner.hpp"

namespace glassbot {
namespace {

using testing::RunGlassbot;

TEST(Synth2dCliTest, WritesTheDataSet) {
  const scenes::testing::TempDir temp;
  const std::string dir = temp.File("out");
  auto r = RunGlassbot("synth2d --out " + dir + " --count 2 --seed 3 --size 64x48 --families wood");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_TRUE(std::filesystem::exists(dir + "/images/00001.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/masks/00001.png"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/meta.jsonl"));
  std::filesystem::remove_all(dir);
}

TEST(Synth2dCliTest, BadFlagsExitWithTwoAndWriteNothing) {
  const scenes::testing::TempDir temp;
  const std::string dir = temp.File("out");
  const std::pair<std::string, std::string> cases[] = {
      {"--count 0", "--count"},
      {"--count 2 --size 320", "--size"},
      {"--count 2 --size 0x10", "--size"},
      {"--count 2 --families tiles,marble", "marble"},
      {"--count 2 --strength-min 0.9 --strength-max 0.2", "strength_max"},
      {"--count 2 --p-no-glass 1.5", "p_no_glass"},
      {"--count abc", "--count"},
      {"--count 2 --seed -5", "--seed"},
  };
  for (const auto& [flags, expected] : cases) {
    auto r = RunGlassbot("synth2d --out " + dir + " " + flags);
    EXPECT_EQ(r.exit_code, 2) << flags << ": " << r.output;
    EXPECT_NE(r.output.find(expected), std::string::npos) << flags << ": " << r.output;
    EXPECT_FALSE(std::filesystem::exists(dir)) << flags;
  }
  auto r = RunGlassbot("synth2d --count 2");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("--out"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace glassbot
