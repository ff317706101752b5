// `glassbot eval DATASET`: node-level and region-level precision / recall / F1 / MCC of a detector
// on a labelled data set, pixel IoU of the highlighted regions (and of its probability map where
// it has one), the feet the planner reads from the detection, a per-family breakdown from
// meta.jsonl, crba's fast and native side by side, the precision-recall curve as a PNG, and JSON.
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <optional>
#include <sstream>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/detector/baselines.hpp"
#include "glassbot/detector/evaluation.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::cli {

namespace {

struct EvalArgs {
  std::string dataset;
  DetectorFlags detector;
  std::string json;
  std::string pr_curve;
  std::string per_image;      // CSV of each image's figures (first mode)
  std::string baseline_from;  // fit the saturation baseline here and score it beside the model
  detector::EvalOptions eval;
};

nlohmann::json ScoresJson(const detector::Scores& s) {
  return {{"precision", s.Precision()},
          {"recall", s.Recall()},
          {"f1", s.F1()},
          {"mcc", s.Mcc()},
          {"tp", s.true_positives},
          {"fp", s.false_positives},
          {"fn", s.false_negatives},
          {"tn", s.true_negatives}};
}

nlohmann::json GroupJson(const detector::GroupResult& g) {
  nlohmann::json rows = nlohmann::json::array(),
                 guesses = {{"every_region", ScoresJson(detector::PositionGuess(g, -1))}};
  for (size_t row = 0; row < g.region_rows.size(); ++row) {
    rows.push_back(ScoresJson(g.region_rows[row]));
    guesses["row_" + std::to_string(row) + "_only"] =
        ScoresJson(detector::PositionGuess(g, static_cast<int>(row)));
  }
  return {{"images", g.images},
          {"region_rows", rows},
          {"position_guesses", guesses},
          {"nodes", ScoresJson(g.nodes)},
          {"regions", ScoresJson(g.regions)},
          {"highlighted_region_share", g.regions.PositiveRate()},
          {"pixel_iou", g.highlighted.IoU()},
          {"probability_pixel_iou",
           g.probability_images > 0 ? nlohmann::json(g.probability.IoU()) : nlohmann::json()},
          {"grid_oracle_pixel_iou", g.grid_oracle.IoU()},
          {"feet",
           {{"columns", g.feet.columns},
            {"false_share", g.feet.FalseShare()},
            {"lost_share", g.feet.LostShare()},
            {"open_share", g.feet.OpenShare()},
            {"end_lost_share", g.feet.EndLostShare()},
            {"inside_lost_share", g.feet.InsideLostShare()}}},
          {"highlight_map",
           {{"pixels", g.highlight_map.pixels},
            {"glass_images", g.highlight_map.glass_images},
            {"glass_free_images", g.highlight_map.free_images},
            {"on_glass_share", g.highlight_map.OnGlassShare()},
            {"glass_images_found_share", g.highlight_map.FoundShare()},
            {"glass_free_images_firing_share", g.highlight_map.FiringShare()}}}};
}

nlohmann::json PrJson(const std::vector<detector::PrPoint>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& p : points)
    out.push_back({{"threshold", p.threshold}, {"precision", p.precision}, {"recall", p.recall}});
  return out;
}

// One line of the side-by-side table.
void PrintRow(const std::string& label, const detector::GroupResult& g, double ms) {
  char time[16] = "";
  if (ms >= 0) std::snprintf(time, sizeof(time), "%8.1f", ms);
  char line[256];
  char map_iou[16] = "     -";
  if (g.probability_images > 0)
    std::snprintf(map_iou, sizeof(map_iou), "%6.3f", g.probability.IoU());
  std::snprintf(line, sizeof(line),
                "%-14s %5d  %6.3f %6.3f %6.3f   %6.3f %6.3f %6.3f %6.3f %6.3f   %6.3f %s %s",
                label.c_str(), g.images, g.nodes.Precision(), g.nodes.Recall(), g.nodes.F1(),
                g.regions.Precision(), g.regions.Recall(), g.regions.F1(), g.regions.Mcc(),
                g.regions.PositiveRate(), g.highlighted.IoU(), map_iou, time);
  std::cout << line << "\n";
}

// One line of region figures: precision, recall, F1, share highlighted, share truly glass.
void PrintRegionRow(const std::string& label, const detector::Scores& s) {
  const long all = s.true_positives + s.false_positives + s.false_negatives + s.true_negatives;
  const double glass =
      all > 0 ? static_cast<double>(s.true_positives + s.false_negatives) / all : 0.0;
  char line[160];
  std::snprintf(line, sizeof(line), "%-16s %6.3f %6.3f %6.3f %6.3f  %6.3f", label.c_str(),
                s.Precision(), s.Recall(), s.F1(), s.PositiveRate(), glass);
  std::cout << line << "\n";
}

// Regions by grid row, and the position guesses that look at no image: a detector that does not
// beat them has learnt where glass tends to be, not what it looks like.
void PrintRegionsByRow(const std::string& mode, const detector::GroupResult& g) {
  std::cout << "regions by grid row (" << mode << "; row 0 = top, the controller acts on row "
            << g.region_rows.size() - 1 << "):\n"
            << "                   prec   rec    F1     hl      glass\n";
  for (size_t row = 0; row < g.region_rows.size(); ++row)
    PrintRegionRow("  row " + std::to_string(row), g.region_rows[row]);
  std::cout << "position guesses (no image looked at):\n";
  PrintRegionRow("  every region", detector::PositionGuess(g, -1));
  for (size_t row = 0; row < g.region_rows.size(); ++row)
    PrintRegionRow("  row " + std::to_string(row) + " only",
                   detector::PositionGuess(g, static_cast<int>(row)));
}

void RunEval(const EvalArgs& args) {
  if (args.detector.mode != "fast" && args.detector.mode != "native" &&
      args.detector.mode != "both")
    throw Error("--mode: '" + args.detector.mode + "' is not one of fast, native, both");
  const bool crba =
      detector::ParseDetectorName(args.detector.name).kind == detector::DetectorKind::kCrba;
  if (args.detector.mode == "both" && !crba)
    throw Error("--mode both: compares crba's fast and native selection; --detector " +
                args.detector.name + " has no modes");
  args.eval.Validate();
  if (!args.pr_curve.empty() && !cv::haveImageWriter(args.pr_curve))
    throw Error("--pr-curve: '" + args.pr_curve + "' has no image extension OpenCV writes (.png)");
  const std::vector<std::string> modes = args.detector.mode == "both"
                                             ? std::vector<std::string>{"fast", "native"}
                                             : std::vector<std::string>{args.detector.mode};
  std::vector<detector::EvalResult> results;
  detector::EvalOptions eval = args.eval;
  eval.highlight_map = crba;  // crba's own cue
  std::vector<std::pair<std::string, std::string>> provenance;
  for (const std::string& mode : modes) {
    DetectorFlags flags = args.detector;
    flags.mode = mode;
    const std::unique_ptr<detector::GlassDetector> detector = flags.Make();
    provenance = detector->Provenance();
    results.push_back(
        detector::Evaluate(args.dataset, *detector, flags.ToOptions(), args.detector.seed, eval));
  }

  std::cout << std::fixed << std::setprecision(3) << args.dataset << ": " << results[0].images
            << " images, detector " << args.detector.name << "\n";
  for (const auto& [key, value] : provenance) std::cout << "  " << key << ": " << value << "\n";
  for (size_t m = 0; m < modes.size(); ++m) {
    const detector::EvalResult& r = results[m];
    const auto print = [](const char* what, const detector::Scores& s) {
      std::cout << what << " precision " << s.Precision() << " recall " << s.Recall() << " F1 "
                << s.F1() << " (tp " << s.true_positives << " fp " << s.false_positives << " fn "
                << s.false_negatives << " tn " << s.true_negatives << ")\n";
    };
    std::cout << "mode " << modes[m] << ":\n";
    print("  nodes:  ", r.nodes);
    print("  regions:", r.regions);
    std::cout << "  region MCC " << r.regions.Mcc() << "\n";
    std::cout << "  pixel IoU of the highlighted regions " << r.highlighted.IoU()
              << " (the ground truth's regions reach " << r.grid_oracle.IoU() << ")\n";
    if (r.probability_images > 0)
      std::cout << "  pixel IoU of the probability map (>= 0.5) " << r.probability.IoU() << "\n";
    std::cout << std::setprecision(1) << "  feet (each column's lowest glass pixel, as the "
              << "planner reads them): " << 100 * r.feet.FalseShare()
              << " % of the columns false (below the true foot or without glass), "
              << 100 * r.feet.LostShare() << " % lost (above it or missing)\n"
              << "  where: a false foot in " << 100 * r.feet.OpenShare()
              << " % of the columns without glass; lost in " << 100 * r.feet.EndLostShare()
              << " % of the glass columns at an object's ends ("
              << 100 * detector::FootFigures::kEndShare << " % of the width each), "
              << 100 * r.feet.InsideLostShare() << " % inside\n"
              << std::setprecision(3);
    std::cout << "  time per image: mean " << r.mean_total_ms << " ms, median " << r.median_total_ms
              << " ms\n";
  }
  // the same map in every mode: the cue is computed before any selection
  if (crba) {
    const detector::HighlightMapFigures& h = results[0].highlight_map;
    std::cout << std::setprecision(1) << "highlight map (cue 1): " << h.pixels << " px, "
              << 100 * h.OnGlassShare() << " % on glass; on the glass of " << 100 * h.FoundShare()
              << " % of the images with glass, in " << 100 * h.FiringShare()
              << " % of the glass-free ones\n"
              << std::setprecision(3);
  }
  // hl: share of regions highlighted (on glass-free images the false-alarm rate); pxIoU: of the
  // highlighted regions; mapIoU: of the probability map
  std::cout << "\n                      --- nodes ---------   --- regions ---------------------\n"
               "                 n    prec   rec    F1      prec   rec    F1     MCC    hl       "
               "pxIoU mapIoU  ms/img\n";
  for (size_t m = 0; m < modes.size(); ++m)
    PrintRow(crba ? modes[m] : args.detector.name, results[m], results[m].mean_total_ms);
  std::optional<detector::EvalResult> baseline;
  detector::SaturationBaseline fitted;
  if (!args.baseline_from.empty()) {
    DetectorFlags flags = args.detector;
    flags.mode = "fast";  // the baseline uses the grid and nodes only, which no mode changes
    const detector::Options options = flags.ToOptions();
    fitted = detector::FitSaturationBaseline({args.baseline_from}, options);
    baseline = detector::EvaluateSaturationBaseline(args.dataset, fitted, options);
    PrintRow("saturation<" + std::to_string(fitted.threshold), *baseline, -1.0);
  }
  for (size_t m = 0; m < modes.size(); ++m) {
    const detector::EvalResult& r = results[m];
    if (r.groups.empty()) continue;
    std::cout << "by " << r.group_key << " (" << modes[m] << "):\n";
    for (const auto& [name, g] : r.groups) PrintRow("  " + name, g, -1.0);
  }
  for (size_t m = 0; m < modes.size(); ++m) PrintRegionsByRow(modes[m], results[m]);

  if (!args.pr_curve.empty()) {
    std::vector<detector::PrCurve> curves;
    for (size_t m = 0; m < modes.size(); ++m) {
      curves.push_back({"nodes, " + modes[m], results[m].node_pr, results[m].model_threshold});
      curves.push_back({"regions, " + modes[m], results[m].region_pr, results[m].model_threshold});
    }
    std::vector<std::uint8_t> png;
    cv::imencode(".png", detector::DrawPrCurves(curves), png);
    WriteFileAtomically(args.pr_curve,
                        std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
    std::cout << "precision-recall curves (dot: the model's threshold "
              << results[0].model_threshold << ") in " << args.pr_curve << "\n";
  }
  if (!args.per_image.empty()) {
    std::ostringstream csv;
    csv << "image,node_precision,node_recall,node_f1,region_fp,region_fn,regions\n";
    for (const detector::ImageResult& r : results[0].per_image) {
      csv << r.name << "," << r.nodes.Precision() << "," << r.nodes.Recall() << "," << r.nodes.F1()
          << "," << r.regions.false_positives << "," << r.regions.false_negatives << ","
          << r.regions.true_positives + r.regions.false_positives + r.regions.false_negatives +
                 r.regions.true_negatives
          << "\n";
    }
    WriteFileAtomically(args.per_image, csv.str());
  }
  if (!args.json.empty()) {
    nlohmann::json model = nlohmann::json::object();
    for (const auto& [key, value] : provenance) model[key] = value;
    nlohmann::json json = {{"dataset", args.dataset},
                           {"detector", args.detector.name},
                           {"model", model},
                           {"seed", args.detector.seed},
                           {"images", results[0].images}};
    if (modes.size() == 1 && crba) json["mode"] = modes[0];
    for (size_t m = 0; m < modes.size(); ++m) {
      const detector::EvalResult& r = results[m];
      nlohmann::json j = GroupJson(r);
      j["time_ms"] = {{"mean", r.mean_total_ms}, {"median", r.median_total_ms}};
      j["pr_curve"] = {{"model_threshold", r.model_threshold},
                       {"nodes", PrJson(r.node_pr)},
                       {"regions", PrJson(r.region_pr)}};
      if (!r.groups.empty()) {
        j["group_key"] = r.group_key;
        for (const auto& [name, g] : r.groups) j["groups"][name] = GroupJson(g);
      }
      // one mode: its figures at the top level, as before; both: one object per mode
      if (modes.size() == 1)
        json.update(j);
      else
        json[modes[m]] = j;
    }
    if (baseline) {
      json["saturation_baseline"] = GroupJson(*baseline);
      json["saturation_baseline"]["threshold"] = fitted.threshold;
      json["saturation_baseline"]["fitted_on"] = args.baseline_from;
    }
    WriteFileAtomically(args.json, json.dump(2) + "\n");
  }
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand(
      "eval", "Precision, recall, F1, MCC, pixel IoU of a detector on DIR/images + DIR/masks");
  cmd->add_option("dataset", args->dataset,
                  "Data set directory (images/ and masks/, any size, png/jpg)")
      ->required();
  args->detector.AddTo(*cmd);
  cmd->get_option("--mode")->description("crba: fast, native, or both (side by side)");
  cmd->add_option("--json", args->json, "Also write the figures to this JSON file")
      ->capture_default_str();
  cmd->add_option("--pr-curve", args->pr_curve,
                  "Draw the precision-recall curves over the ensemble threshold to this PNG");
  cmd->add_option("--group-by", args->eval.group_key,
                  "meta.jsonl field to break the figures down by (\"\" = none)")
      ->capture_default_str();
  cmd->add_option("--pr-steps", args->eval.pr_steps, "Thresholds in the precision-recall sweep")
      ->capture_default_str();
  cmd->add_option("--per-image", args->per_image,
                  "Write each image's node P/R/F1 and region errors to this CSV (first mode)");
  cmd->add_option("--baseline-from", args->baseline_from,
                  "Also score the trivial baseline 'saturation below a threshold', the threshold "
                  "fitted (best node F1) on this data set");
  cmd->callback([args] { RunEval(*args); });
}

}  // namespace glassbot::cli
