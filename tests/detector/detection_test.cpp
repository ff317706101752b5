#include "glassbot/detector/detection.hpp"

#include <gtest/gtest.h>

#include "glassbot/error.hpp"

namespace glassbot::detector {
namespace {

TEST(ModeTest, RoundTripsThroughItsName) {
  for (Mode mode : {Mode::kFast, Mode::kNative}) EXPECT_EQ(ModeFromString(ToString(mode)), mode);
}

TEST(ModeTest, UnknownNameIsABadInputErrorNamingTheValue) {
  try {
    ModeFromString("quick");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    EXPECT_NE(std::string(e.what()).find("quick"), std::string::npos);
  }
}

}  // namespace
}  // namespace glassbot::detector
