// `glassbot synth2d`: writes a bootstrap data set of synthetic floor/wall images with glass and
// opaque patches (DIR/images, DIR/masks, DIR/meta.jsonl) for training and evaluating the detector.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "glassbot/error.hpp"
#include "glassbot/scenes/synth2d.hpp"

namespace glassbot::cli {
namespace {

struct Synth2dArgs {
  std::string out;
  int count = 0;
  std::uint64_t seed = 1;
  std::string size = "320x240";
  std::string families = "tiles,wood,carpet,brick,stripes,poster";
  double p_no_glass = scenes::Synth2dOptions{}.p_no_glass;
  double strength_min = scenes::Synth2dOptions{}.strength_min;
  double strength_max = scenes::Synth2dOptions{}.strength_max;
};

// "WxH" -> (W, H); throws Error naming the flag and value
void ParseSize(const std::string& text, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X'))
    throw Error("--size '" + text + "' is not WIDTHxHEIGHT (e.g. 320x240)");
  width = w;
  height = h;
}

void Run(const Synth2dArgs& a) {
  scenes::Synth2dOptions options;
  ParseSize(a.size, options.width, options.height);
  if (options.width < 32 || options.width > 4096 || options.height < 32 || options.height > 4096)
    throw Error("--size '" + a.size + "': width and height must be in [32, 4096]");
  try {
    options.families = scenes::ParseTextureFamilies(a.families);
  } catch (const Error& e) {
    throw Error(std::string("--families: ") + e.what());
  }
  if (a.count < 1) throw Error("--count " + std::to_string(a.count) + " must be at least 1");
  options.p_no_glass = a.p_no_glass;
  options.strength_min = a.strength_min;
  options.strength_max = a.strength_max;
  options.Validate();
  scenes::WriteSynth2dDataset(a.out, a.count, a.seed, options);
  std::cout << "wrote " << a.count << " images (" << options.width << "x" << options.height
            << ") to " << a.out << "/images, masks to " << a.out << "/masks, meta to " << a.out
            << "/meta.jsonl\n";
}

}  // namespace

void AddSynth2dCommand(CLI::App& app) {
  auto args = std::make_shared<Synth2dArgs>();
  CLI::App* cmd = app.add_subcommand(
      "synth2d", "Write synthetic floor/wall images with glass and opaque patches and their masks");
  cmd->add_option("--out", args->out, "Output directory (images/, masks/, meta.jsonl)")->required();
  cmd->add_option("--count", args->count, "Number of images (>= 1)")->required();
  cmd->add_option("--seed", args->seed, "Seed (>= 0); image i is a pure function of (seed, i)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT")->capture_default_str();
  cmd->add_option("--families", args->families,
                  "Comma-separated texture families of the surfaces: tiles, wood, carpet, brick, "
                  "stripes, poster")
      ->capture_default_str();
  cmd->add_option("--p-no-glass", args->p_no_glass, "Probability of an image without glass [0, 1]")
      ->capture_default_str();
  cmd->add_option("--strength-min", args->strength_min, "Lowest per-patch glass strength (0, 1]")
      ->capture_default_str();
  cmd->add_option("--strength-max", args->strength_max, "Highest per-patch glass strength (0, 1]")
      ->capture_default_str();
  cmd->callback([args] { Run(*args); });
}

}  // namespace glassbot::cli
