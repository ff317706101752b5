// `glassbot train DATASET --out MODEL`: trains a reward model (eq. (1) tables, hand-set search,
// ensemble) on a labelled data set and saves it with its provenance.
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/detector/training.hpp"

namespace glassbot::cli {

namespace {

struct TrainArgs {
  std::string dataset;
  std::string out;
  std::uint64_t seed = 1;
  std::string dataset_note;
  double validation_fraction = detector::TrainOptions{}.validation_fraction;
  std::vector<std::string> overrides;  // --option NAME=VALUE
};

void RunTrain(const TrainArgs& args, const std::string& command_line) {
  detector::TrainOptions options;
  options.validation_fraction = args.validation_fraction;
  ApplyDetectorOptions(args.overrides, options.detector);
  detector::TrainReport report;
  detector::RewardModel model = detector::Train(args.dataset, options, args.seed, &report);
  model.provenance.dataset = args.dataset_note.empty() ? args.dataset : args.dataset + " (" + args.dataset_note + ")";
  model.provenance.command = command_line;
  model.Save(args.out);
  std::cout << std::fixed << std::setprecision(3) << "trained on " << report.train_images
            << " images (" << report.train_connections << " connections), validated on "
            << report.validation_images << " images (" << report.validation_nodes << " nodes)\n"
            << "validation AUC per collective reward:";
  for (int f = 0; f < detector::kFeatureCount; ++f) {
    std::cout << " " << detector::ToString(static_cast<detector::Feature>(f)) << "=" << report.auc[f];
  }
  std::cout << "\nvalidation region F1 " << report.validation_region_f1 << ", node F1 "
            << report.validation_node_f1 << " at threshold "
            << model.ensemble.threshold << "\nwrote " << args.out << "\n";
}

}  // namespace

void AddTrainCommand(CLI::App& app) {
  auto args = std::make_shared<TrainArgs>();
  CLI::App* cmd = app.add_subcommand("train", "Train a reward model on DIR/images + DIR/masks");
  cmd->add_option("dataset", args->dataset, "Data set directory (images/ and masks/)")->required();
  cmd->add_option("--out", args->out, "Model file to write (JSON)")->required();
  cmd->add_option("--seed", args->seed, "Seed of the train/validation split and every draw")
      ->capture_default_str();
  cmd->add_option("--validation-fraction", args->validation_fraction,
                  "Share of images held out to fit the ensemble and the hand-set parameters, (0, 1)")
      ->capture_default_str();
  cmd->add_option("--dataset-note", args->dataset_note,
                  "How the data set was made (e.g. the synth2d command), kept in the provenance")
      ->capture_default_str();
  AddDetectorOptionFlag(*cmd, args->overrides);
  cmd->callback([args, cmd] {
    std::string command = "glassbot train " + args->dataset + " --out " + args->out + " --seed " +
                          std::to_string(args->seed);
    if (cmd->count("--validation-fraction")) command += " --validation-fraction " + std::to_string(args->validation_fraction);
    for (const std::string& text : args->overrides) command += " --option " + text;
    RunTrain(*args, command);
  });
}

}  // namespace glassbot::cli
