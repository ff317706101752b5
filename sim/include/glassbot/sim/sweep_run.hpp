// Running a sweep into a directory (in parallel, sharded, resumable) and merging shards.
// DIR/sweep.json says which sweep and shard the directory holds; DIR/episodes.jsonl has one
// JSON line per finished episode (the run summary plus id, sample, params, glass_in_path),
// each written whole with one append, so a kill loses at most the episodes still running.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "glassbot/sim/sweep.hpp"

namespace glassbot::sim {

struct SweepRunOptions {
  int jobs = 1;         // [1, 64]: episodes run at once, each worker with its own renderer
  int threads = 1;      // [1, 64]: detector threads of each episode (results do not change)
  int shard_index = 0;  // [0, shard_count): run only the ids with id % shard_count == shard_index
  int shard_count = 1;  // >= 1
  bool resume = false;  // skip the ids already in DIR/episodes.jsonl; without it DIR must hold none
  bool progress =
      true;  // progress on stderr: a bar with rate and ETA on a terminal, lines otherwise

  void Validate() const;  // throws Error naming the field and the bound it breaks
};

struct SweepRunSummary {
  int episodes = 0;                     // ids in this shard
  int skipped = 0;                      // already present (resume)
  int ran = 0;                          // run now, errors included
  int errors = 0;                       // episodes that threw (recorded with outcome "error")
  std::map<std::string, int> outcomes;  // of the episodes run now
  double wall_s = 0.0;
  double EpisodesPerHour() const { return wall_s > 0 ? 3600.0 * ran / wall_s : 0.0; }
};

// Runs the sweep's episodes of this shard into `out_dir` (created). Validates every sample's
// scene before the first episode. An episode that throws is recorded as outcome "error" with
// its message and the sweep goes on. With resume, a torn last line (a kill while writing) is
// dropped and its episode runs again. Throws Error for bad options, a directory of another
// sweep or shard, or one that already holds episodes without resume.
SweepRunSummary RunSweep(const Sweep& sweep, const std::string& out_dir,
                         const SweepRunOptions& options = {});

// Joins shard directories of one sweep into `out_dir`: episodes.jsonl sorted by id and a
// sweep.json for the whole sweep. Throws Error when the directories hold different sweeps,
// an id appears twice, or ids are missing (how many, and the first ones). Returns the count.
int MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace glassbot::sim
