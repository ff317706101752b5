// `glassbot sweep SWEEP.yaml --out DIR`: run a scenario sweep (parallel, sharded, resumable);
// `glassbot sweep merge DIR... --out DIR`: join shards; `glassbot sweep report DIR`: the report.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "glassbot/error.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/sim/sweep.hpp"
#include "glassbot/sim/sweep_report.hpp"
#include "glassbot/sim/sweep_run.hpp"

namespace glassbot::cli {
namespace {

struct SweepArgs {
  std::string sweep;
  std::string out;
  int jobs = 1;
  int threads = 1;
  std::string shard = "0/1";
  bool resume = false;
  bool quiet = false;
  std::vector<std::string> merge_dirs;
  std::string merge_out;
  std::string report_dir;
  std::vector<std::string> detectors, controllers;  // replace the file's lists
};

// "I/N" with 0 <= I < N.
std::pair<int, int> ParseShard(const std::string& text) {
  int index = -1, count = 0;
  char extra = 0;
  if (std::sscanf(text.c_str(), "%d/%d%c", &index, &count, &extra) != 2 || count < 1 || index < 0 ||
      index >= count)
    throw Error("--shard: '" + text + "' is not I/N with 0 <= I < N");
  return {index, count};
}

void RunSweepCommand(const SweepArgs& args) {
  if (args.sweep.empty()) throw Error("sweep: give a sweep file (or the merge/report subcommand)");
  if (args.out.empty()) throw Error("sweep: --out DIR is required");
  sim::SweepRunOptions options;
  std::tie(options.shard_index, options.shard_count) = ParseShard(args.shard);
  options.jobs = args.jobs;
  options.threads = args.threads;
  options.resume = args.resume;
  options.progress = !args.quiet;
  options.Validate();
  sim::Sweep sweep = sim::LoadSweep(args.sweep);
  sim::OverrideAgents(sweep, args.detectors, args.controllers);
  // each job renders in a thread of its own, and so does one whose frames overlap detection
  render::UseWorkerThreadRasterisation(
      sim::OverlapsFrames(sweep.base, sweep.episode) ? 2 * args.jobs : args.jobs);
  const sim::SweepRunSummary s = sim::RunSweep(sweep, args.out, options);
  std::string outcomes;
  for (const auto& [name, count] : s.outcomes)
    outcomes += (outcomes.empty() ? "" : ", ") + std::to_string(count) + " " + name;
  std::printf(
      "sweep %s shard %s: %d episode(s) run (%s), %d already done, %.0f s, %.0f "
      "episodes/hour with %d job(s) -> %s/episodes.jsonl\n",
      args.sweep.c_str(), args.shard.c_str(), s.ran, outcomes.empty() ? "none" : outcomes.c_str(),
      s.skipped, s.wall_s, s.EpisodesPerHour(), args.jobs, args.out.c_str());
}

}  // namespace

void AddSweepCommand(CLI::App& app) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a scenario sweep (SWEEP.yaml --out DIR), or merge / report sweep directories");
  cmd->require_subcommand(0, 1);
  cmd->add_option("sweep", args->sweep, "Sweep file (YAML, see scenes/sweeps/README.md)");
  cmd->add_option("--out", args->out, "Output directory (episodes.jsonl, sweep.json)");
  cmd->add_option("--jobs", args->jobs, "Episodes run in parallel")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads, "Detector threads per episode")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_option("--shard", args->shard, "Run only ids with id mod N = I (I/N)")
      ->capture_default_str();
  cmd->add_option("--detector", args->detectors,
                  "Run these detectors instead of the file's (repeatable; replay with the same "
                  "flags)");
  cmd->add_option("--controller", args->controllers,
                  "Run these controllers instead of the file's (repeatable)");
  cmd->add_flag("--resume", args->resume, "Skip the episodes already in DIR/episodes.jsonl");
  cmd->add_flag("--quiet", args->quiet, "No progress output");

  CLI::App* merge = cmd->add_subcommand("merge", "Join shard directories of one sweep");
  merge->add_option("dirs", args->merge_dirs, "Shard directories")->required();
  merge->add_option("--out", args->merge_out, "Merged directory")->required();
  merge->callback([args] {
    const int n = sim::MergeSweeps(args->merge_dirs, args->merge_out);
    std::printf("merged %zu director%s: %d episodes -> %s/episodes.jsonl\n",
                args->merge_dirs.size(), args->merge_dirs.size() == 1 ? "y" : "ies", n,
                args->merge_out.c_str());
  });

  CLI::App* report = cmd->add_subcommand(
      "report", "Write summary.csv, report.md and heat maps into a sweep directory");
  report->add_option("dir", args->report_dir, "Sweep (or merged) directory")->required();
  report->callback([args] {
    const sim::SweepReportFiles files = sim::WriteSweepReport(args->report_dir);
    std::printf("report: %s, %s, %zu heat map(s)\n", files.report_md.c_str(),
                files.summary_csv.c_str(), files.heatmaps.size());
  });

  cmd->callback([cmd, merge, report, args] {
    if (merge->parsed() || report->parsed()) return;
    RunSweepCommand(*args);
  });
}

}  // namespace glassbot::cli
