// `glassbot detect IMAGE...`: runs a detector on image files and writes, per image,
// DIR/STEM.json (regions, ratios, timing, the model's provenance) and DIR/STEM_overlay.png (the
// paper's Fig. 5 view).
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/detector/dataset.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/detector/overlay.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::cli {

namespace {

namespace fs = std::filesystem;

struct DetectArgs {
  std::vector<std::string> images;
  DetectorFlags detector;
  std::string out = "out/detect";
};

nlohmann::json ProvenanceJson(const detector::GlassDetector& detector) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [key, value] : detector.Provenance()) out[key] = value;
  return out;
}

std::string DetectionJson(const std::string& image, const detector::Detection& detection,
                          const detector::GlassDetector& detector, const detector::Options& options,
                          std::uint64_t seed) {
  nlohmann::json regions = nlohmann::json::array();
  for (const detector::Region& r : detection.regions) {
    regions.push_back({{"row", r.row}, {"col", r.col}, {"x", r.x}, {"y", r.y}, {"w", r.w}, {"h", r.h},
                       {"ratio", r.ratio}, {"highlighted", r.highlighted},
                       {"interior_nodes", r.interior_nodes}, {"transparent_nodes", r.transparent_nodes}});
  }
  const nlohmann::json json = {
      {"image", image},
      {"width", detection.width},
      {"height", detection.height},
      {"detector", detector.name()},
      {"model", ProvenanceJson(detector)},
      {"mode", detector::ToString(options.mode)},
      {"seed", seed},
      {"rows", detection.rows},
      {"cols", detection.cols},
      {"timing_ms",
       {{"features", detection.timing.features_ms},
        {"clustering", detection.timing.clustering_ms},
        {"rewards", detection.timing.rewards_ms},
        {"total", detection.timing.total_ms}}},
      {"highlighted_count", detection.HighlightedCount()},
      {"regions", regions},
  };
  return json.dump(2) + "\n";
}

void RunDetect(const DetectArgs& args) {
  const detector::Options options = args.detector.ToOptions();
  const std::unique_ptr<detector::GlassDetector> detector = args.detector.Make();
  if (detector->needs().truth)
    throw Error("--detector " + detector->name() +
                ": reads the ground-truth mask of a rendered frame, and detect is given images "
                "alone; score it on a data set with glassbot eval");
  for (const auto& [key, value] : detector->Provenance())
    std::cout << detector->name() << " " << key << ": " << value << "\n";
  // read and check every input before writing anything, so bad input leaves no output
  std::vector<cv::Mat> images;
  for (const std::string& path : args.images) images.push_back(detector::ReadImage(path));
  std::error_code ec;
  fs::create_directories(args.out, ec);
  if (ec || !fs::is_directory(args.out)) throw Error(args.out + ": cannot create output directory");
  for (size_t i = 0; i < images.size(); ++i) {
    detector::DetectorInput input;
    input.bgr = images[i];
    input.size = images[i].size();
    const detector::Detection detection = detector->Detect(input, args.detector.seed);
    const std::string stem = fs::path(args.images[i]).stem().string();
    std::vector<std::uint8_t> png;
    if (!cv::imencode(".png", detector::DrawOverlay(images[i], detection), png)) {
      throw Error("cannot encode the overlay of " + args.images[i], Error::Kind::kInternal);
    }
    const fs::path json_path = fs::path(args.out) / (stem + ".json");
    const fs::path overlay_path = fs::path(args.out) / (stem + "_overlay.png");
    WriteFileAtomically(overlay_path, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    WriteFileAtomically(json_path, DetectionJson(args.images[i], detection, *detector, options,
                                                 args.detector.seed));
    std::cout << args.images[i] << ": " << detection.HighlightedCount() << " of "
              << detection.regions.size() << " regions highlighted, " << detection.timing.total_ms
              << " ms -> " << json_path.string() << ", " << overlay_path.string() << "\n";
  }
}

}  // namespace

void AddDetectCommand(CLI::App& app) {
  auto args = std::make_shared<DetectArgs>();
  CLI::App* cmd = app.add_subcommand(
      "detect", "Detect semi-transparent objects in images; writes DIR/STEM.json and DIR/STEM_overlay.png");
  cmd->add_option("images", args->images, "Input images (png, jpg, ...)")->required();
  args->detector.AddTo(*cmd);
  cmd->add_option("--out", args->out, "Output directory")->capture_default_str();
  cmd->callback([args] { RunDetect(*args); });
}

}  // namespace glassbot::cli
