// The episodes of a sweep directory as a test compares them: by id, without the wall-clock
// fields that differ from run to run; a doubled id fails the test.
#pragma once

#include <gtest/gtest.h>

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "glassbot/file_io.hpp"

namespace glassbot::testing {

// the smallest sweep the tests run: 6 short episodes of the corridor pane, 2 detectors
inline const std::string kTinySweep = "tests/data/sweeps/tiny_grid.yaml";

inline std::map<int, nlohmann::json> SweepEpisodes(const std::string& dir) {
  std::map<int, nlohmann::json> episodes;
  std::istringstream lines(ReadFile(dir + "/episodes.jsonl"));
  for (std::string line; std::getline(lines, line);) {
    nlohmann::json record = nlohmann::json::parse(line);
    for (const char* key : {"timing_ms", "wall_s", "real_time_factor"}) record.erase(key);
    const int id = record["id"];
    EXPECT_TRUE(episodes.emplace(id, record).second) << "episode " << id << " twice in " << dir;
  }
  return episodes;
}

}  // namespace glassbot::testing
