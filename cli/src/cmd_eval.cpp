// `glassbot eval DATASET`: node-level and region-level precision / recall / F1 of a reward model
// on a labelled data set, printed and optionally written as JSON.
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/detector/evaluation.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::cli {

namespace {

struct EvalArgs {
  std::string dataset;
  DetectorFlags detector;
  std::string json;
};

nlohmann::json ScoresJson(const detector::Scores& s) {
  return {{"precision", s.Precision()}, {"recall", s.Recall()}, {"f1", s.F1()},
          {"tp", s.true_positives},     {"fp", s.false_positives}, {"fn", s.false_negatives},
          {"tn", s.true_negatives}};
}

void RunEval(const EvalArgs& args) {
  const detector::Options options = args.detector.ToOptions();
  const detector::RewardModel model = detector::RewardModel::Load(args.detector.model);
  const detector::EvalResult result = detector::Evaluate(args.dataset, model, options, args.detector.seed);
  std::cout << std::fixed << std::setprecision(3) << args.dataset << ": " << result.images
            << " images, mode " << args.detector.mode << ", model " << args.detector.model << "\n";
  const auto print = [](const char* what, const detector::Scores& s) {
    std::cout << what << " precision " << s.Precision() << " recall " << s.Recall() << " F1 " << s.F1()
              << " (tp " << s.true_positives << " fp " << s.false_positives << " fn "
              << s.false_negatives << " tn " << s.true_negatives << ")\n";
  };
  print("nodes:  ", result.nodes);
  print("regions:", result.regions);
  std::cout << "time per image: mean " << result.mean_total_ms << " ms, median " << result.median_total_ms << " ms\n";
  if (!args.json.empty()) {
    const nlohmann::json json = {
        {"dataset", args.dataset}, {"model", args.detector.model}, {"mode", args.detector.mode},
        {"seed", args.detector.seed}, {"images", result.images},
        {"nodes", ScoresJson(result.nodes)}, {"regions", ScoresJson(result.regions)},
        {"time_ms", {{"mean", result.mean_total_ms}, {"median", result.median_total_ms}}}};
    WriteFileAtomically(args.json, json.dump(2) + "\n");
  }
}

}  // namespace

void AddEvalCommand(CLI::App& app) {
  auto args = std::make_shared<EvalArgs>();
  CLI::App* cmd = app.add_subcommand("eval", "Precision, recall, F1 of the detector on DIR/images + DIR/masks");
  cmd->add_option("dataset", args->dataset, "Data set directory (images/ and masks/)")->required();
  args->detector.AddTo(*cmd);
  cmd->add_option("--json", args->json, "Also write the figures to this JSON file")->capture_default_str();
  cmd->callback([args] { RunEval(*args); });
}

}  // namespace glassbot::cli
