// `glassbot train DATASET --out MODEL`: trains a reward model (eq. (1) tables, hand-set search,
// ensemble) on a labelled data set and saves it with its provenance.
#include <filesystem>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/detector/training.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::cli {

namespace {

struct TrainArgs {
  std::vector<std::string> datasets;
  std::vector<std::string> without;  // cues left out of the ensemble
  std::string out;
  std::uint64_t seed = 1;
  std::string dataset_note;
  double validation_fraction = detector::TrainOptions{}.validation_fraction;
  double threshold_beta = detector::TrainOptions{}.threshold_beta;
  bool signed_weights = false;  // !TrainOptions::nonnegative_weights
  std::string ensemble = "logistic";
  int boosting_rounds = detector::TrainOptions{}.boosting_rounds;
  int max_validation_images = detector::TrainOptions{}.max_validation_images;
  std::vector<std::string> overrides;  // --option NAME=VALUE
};

// "DIR (glassbot datagen SPEC --count N --seed S)" when DIR was written by datagen, else DIR.
std::string DescribeDataset(const std::string& dir) {
  const std::filesystem::path record = std::filesystem::path(dir) / "datagen.json";
  if (!std::filesystem::exists(record)) return dir;
  try {
    const nlohmann::json j = nlohmann::json::parse(ReadFile(record.string()));
    return dir + " (glassbot datagen " + j.at("spec").get<std::string>() + " --count " +
           std::to_string(j.at("count").get<long>()) + " --seed " +
           std::to_string(j.at("seed").get<std::uint64_t>()) + ")";
  } catch (const nlohmann::json::exception&) {
    return dir;  // a record we cannot read only costs the provenance its detail
  }
}

void RunTrain(const TrainArgs& args, const std::string& command_line) {
  detector::TrainOptions options;
  options.validation_fraction = args.validation_fraction;
  options.threshold_beta = args.threshold_beta;
  options.nonnegative_weights = !args.signed_weights;
  options.ensemble = detector::EnsembleKindFromString(args.ensemble);
  if (args.signed_weights && options.ensemble != detector::Ensemble::Kind::kLogistic)
    throw Error("train: --signed-weights applies to --ensemble logistic only (stumps have no weights)");
  options.boosting_rounds = args.boosting_rounds;
  options.max_validation_images = args.max_validation_images;
  ApplyDetectorOptions(args.overrides, options.detector);
  for (const std::string& cue : args.without) options.use_cue[static_cast<int>(detector::FeatureFromString(cue))] = false;
  detector::TrainReport report;
  detector::RewardModel model = detector::Train(args.datasets, options, args.seed, &report);
  model.provenance.dataset.clear();
  for (const std::string& dir : args.datasets) {
    model.provenance.dataset += (model.provenance.dataset.empty() ? "" : "; ") + DescribeDataset(dir);
  }
  if (!args.dataset_note.empty()) model.provenance.dataset += " (" + args.dataset_note + ")";
  model.provenance.command = command_line;
  model.Save(args.out);
  std::cout << std::fixed << std::setprecision(3) << "trained on " << report.train_images
            << " images (" << report.train_connections << " connections), validated on "
            << report.validation_images << " images (" << report.validation_nodes << " nodes)\n"
            << "validation AUC per collective reward:";
  for (int f = 0; f < detector::kFeatureCount; ++f) {
    std::cout << " " << detector::ToString(static_cast<detector::Feature>(f)) << "=" << report.auc[f];
  }
  std::cout << "\nvalidation region F_" << options.threshold_beta << " " << report.validation_region_fbeta << ", node F1 "
            << report.validation_node_f1 << " at threshold "
            << model.ensemble.threshold << "\nwrote " << args.out << "\n";
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a reward model on DIR/images + DIR/masks");
  cmd->add_option("datasets", args->datasets, "Data set directories (images/ and masks/), pooled")->required();
  cmd->add_option("--out", args->out, "Model file to write (JSON)")->required();
  cmd->add_option("--seed", args->seed, "Seed of the train/validation split and every draw")
      ->capture_default_str();
  cmd->add_option("--threshold-beta", args->threshold_beta,
                  "The ensemble threshold maximises region F_beta on validation data; < 1 favours "
                  "precision (a false region turns the robot away from a free path)")
      ->capture_default_str();
  cmd->add_option("--validation-fraction", args->validation_fraction,
                  "Share of images held out to fit the ensemble and the hand-set parameters, (0, 1)")
      ->capture_default_str();
  cmd->add_option("--dataset-note", args->dataset_note,
                  "How the data set was made (e.g. the synth2d command), kept in the provenance")
      ->capture_default_str();
  cmd->add_option("--without", args->without,
                  "Leave a cue out of the ensemble (weight 0, or no stump on it), repeatable: highlight, cr, cb, "
                  "saturation, intensity, ncc");
  cmd->add_flag("--signed-weights", args->signed_weights,
                "Logistic ensemble: let its weights go negative (a cue that anti-correlates with glass on the "
                "validation part is flipped); by default such a cue is left out (weight 0)");
  cmd->add_option("--ensemble", args->ensemble,
                  "Strong classifier: logistic (weights and bias) or boosted (Real AdaBoost over "
                  "one-cue decision stumps)")
      ->check(CLI::IsMember({"logistic", "boosted"}))
      ->capture_default_str();
  cmd->add_option("--boosting-rounds", args->boosting_rounds, "Stumps of a boosted ensemble")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--max-validation-images", args->max_validation_images,
                  "Validation images the ensemble and the hand-set parameters are fitted on, at most")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  AddDetectorOptionFlag(*cmd, args->overrides);
  cmd->callback([args, cmd] {
    std::string command = "glassbot train";
    for (const std::string& dir : args->datasets) command += " " + dir;
    command += " --out " + args->out + " --seed " + std::to_string(args->seed);
    for (const std::string& cue : args->without) command += " --without " + cue;
    if (cmd->count("--threshold-beta")) command += " --threshold-beta " + std::to_string(args->threshold_beta);
    if (args->signed_weights) command += " --signed-weights";
    if (cmd->count("--ensemble")) command += " --ensemble " + args->ensemble;
    if (cmd->count("--boosting-rounds")) command += " --boosting-rounds " + std::to_string(args->boosting_rounds);
    if (cmd->count("--max-validation-images"))
      command += " --max-validation-images " + std::to_string(args->max_validation_images);
    if (cmd->count("--validation-fraction")) command += " --validation-fraction " + std::to_string(args->validation_fraction);
    for (const std::string& text : args->overrides) command += " --option " + text;
    RunTrain(*args, command);
  });
}

}  // namespace glassbot::cli
