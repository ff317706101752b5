// `glassbot datagen SPEC --out DIR --count N --seed S [--jobs J] [--resume]`: renders a data set
// of randomised scenes (images, masks, labels, depth, meta.jsonl) as the spec describes.
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "glassbot/error.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/datagen_spec.hpp"
#include "glassbot/sim/datagen.hpp"

namespace glassbot::cli {
namespace {

struct DatagenArgs {
  std::string spec;
  std::string out;
  sim::DatagenOptions options;
};

void Run(const DatagenArgs& a) {
  a.options.Validate();
  const scenes::DatagenSpec spec = scenes::LoadDatagenSpec(a.spec);
  render::UseWorkerThreadRasterisation(a.options.jobs);
  const sim::DatagenReport report = sim::RunDatagen(spec, a.out, a.options, std::cout);
  std::cout << "datagen: wrote " << report.written << " images to " << a.out << " in "
            << report.seconds << " s (" << report.ImagesPerSecond() << " images/s, "
            << a.options.jobs << " jobs)";
  if (report.already_done > 0) std::cout << ", " << report.already_done << " already there";
  std::cout << "\n";
  if (!report.failed.empty()) {
    std::string list;
    for (int i : report.failed) list += (list.empty() ? "" : ", ") + std::to_string(i);
    throw Error(std::to_string(report.failed.size()) + " of " + std::to_string(a.options.count) +
                    " samples failed (indices " + list + "); the rest are written, " +
                    "--resume retries the failed ones",
                Error::Kind::kInternal);
  }
}

}  // namespace

void AddDatagenCommand(CLI::App& app) {
  auto args = std::make_shared<DatagenArgs>();
  CLI::App* cmd = app.add_subcommand(
      "datagen", "Render a data set of randomised scenes (images, masks, labels, depth, meta)");
  cmd->add_option("spec", args->spec, "Data-generation spec (YAML, see scenes/README.md)")
      ->required();
  cmd->add_option("--out", args->out, "Output directory")->required();
  cmd->add_option("--count", args->options.count, "Number of images (>= 1)")->required();
  cmd->add_option("--seed", args->options.seed,
                  "Seed (>= 0); image i is a pure function of (spec, seed, i)")
      ->capture_default_str();
  cmd->add_option("--jobs", args->options.jobs, "Worker threads, each with its own renderer")
      ->capture_default_str();
  cmd->add_flag("--resume", args->options.resume,
                "Continue an interrupted run in --out (same spec and seed)");
  cmd->add_option("--png-compression", args->options.png_compression,
                  "zlib level of the PNGs [0, 9]; -1: fast (SUB filter, level 1)")
      ->capture_default_str();
  cmd->add_option("--progress-interval", args->options.progress_interval_s,
                  "Seconds between progress lines")
      ->capture_default_str();
  cmd->callback([args] { Run(*args); });
}

}  // namespace glassbot::cli
