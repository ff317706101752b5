// The command line as a user meets it: exit codes and messages.
#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace glassbot {
namespace {

using testing::RunGlassbot;

TEST(CliTest, UnknownSubcommandExitsWithTwo) {
  auto r = RunGlassbot("frobnicate");
  EXPECT_EQ(r.exit_code, 2) << r.output;
}

TEST(CliTest, HelpListsSubcommandsAndExitsZero) {
  auto r = RunGlassbot("--help");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_NE(r.output.find("version"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace glassbot
