// Offline training of a reward model (paper III-A and III-C): the eq. (1) tables for Cr, Cb and
// saturation from one part of a labelled data set; the hand-set parameters (small search) and
// the ensemble (weights and threshold) on the held-out validation part.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "glassbot/detector/options.hpp"
#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector {

struct TrainOptions {
  Options detector;                  // the detector whose connections are collected (fast mode)
  double validation_fraction = 0.3;  // share of images held out for the search and the ensemble, (0, 1)
  int table_bins = 32;               // bins per eq. (1) table, [2, 4096]; more = finer but noisier
  double chroma_range = 48.0;        // |dCr|, |dCb| tabulated over [0, this), 8-bit units, > 0
  double saturation_range = 1.5;    // the saturation distortion (S_e - S_i) / max(S_e, 32)
                                    // tabulated over [-this, this), > 0
  double table_prior_strength = 0.05;  // per-bin prior towards 0.5, as a share of the mean bin count,
                                       // >= 0: bins with little evidence say "no evidence"
  double table_smoothing_bins = 0.0;   // Gaussian smoothing of the eq. (1) histograms, in bins, >= 0
  bool search_hand_set = true;       // pick the hand-set parameters by AUC on validation data
  int max_validation_images = 80;    // cap on images used for the search and the fit, >= 1
  // The ensemble threshold maximises region-level F_beta on validation data, (0, 10]. The robot
  // acts on regions, and a false bottom-row region turns it away from a free path, so precision
  // can be made to weigh more with beta < 1 (0.5 did not raise test precision on renders).
  double threshold_beta = 1.0;
  // Every ensemble weight >= 0: each weak classifier adds evidence only in the direction its
  // reward function was built for (more reward = more glass-like); a cue whose validation
  // evidence points the other way is left out (weight 0), not flipped, so an anti-correlation
  // that holds on the training images is not carried to images from elsewhere.
  bool nonnegative_weights = true;
  // The strong classifier: kLogistic (weights and bias, the shipped model's) or kBoosted (Real
  // AdaBoost over one-cue stumps; nonnegative_weights does not apply to it).
  Ensemble::Kind ensemble = Ensemble::Kind::kLogistic;
  int boosting_rounds = 50;          // stumps of a boosted ensemble, [1, 1000]
  std::array<bool, kFeatureCount> use_cue{true, true, true, true, true, true};  // a cue left out
                                     // gets ensemble weight 0 (the leave-one-cue-out study)
  void Validate() const;             // throws Error naming the field
};

struct TrainReport {
  int train_images = 0, validation_images = 0;
  long train_connections = 0;        // connections histogrammed for eq. (1)
  long validation_nodes = 0;
  double validation_node_f1 = 0.0;   // of the fitted ensemble at its threshold
  double validation_region_fbeta = 0.0;  // region-level F_beta, which the threshold maximises
  std::array<double, kFeatureCount> auc{};  // validation AUC of each collective reward
};

// Trains on the data sets at DIRS (their images pooled). Images are split into train and
// validation parts by a shuffle with `seed`. Throws Error for a bad data set or one without glass.
RewardModel Train(const std::vector<std::string>& dataset_dirs, const TrainOptions& options,
                  std::uint64_t seed, TrainReport* report = nullptr);

}  // namespace glassbot::detector
