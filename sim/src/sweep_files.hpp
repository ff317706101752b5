// The files of a sweep directory: sweep.json (which sweep and shard) and episodes.jsonl (one
// line per finished episode), shared by the runner, merge and the report.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "glassbot/sim/sweep.hpp"

namespace glassbot::sim::internal {

inline constexpr const char* kSweepFormat = "glassbot-sweep/2";

// sweep.json of a directory holding shard `index` of `count` of the sweep.
nlohmann::ordered_json SweepMeta(const Sweep& sweep, int shard_index, int shard_count);
// Reads DIR/sweep.json; throws Error naming the file when it is missing or not one.
nlohmann::ordered_json ReadSweepMeta(const std::string& dir);

struct EpisodeLine {
  int id = 0;
  nlohmann::ordered_json record;  // the whole line
};

// Reads DIR/episodes.jsonl (none = empty). A last line without its newline is a torn write:
// with `repair` it is cut off the file, else ignored. Any other bad line throws Error naming
// the file and line.
std::vector<EpisodeLine> ReadEpisodeLines(const std::string& dir, bool repair);

}  // namespace glassbot::sim::internal
