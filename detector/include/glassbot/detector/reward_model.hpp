// The reward model: the offline-trained feature-reward tables of eq. (1) for Cr, Cb and
// saturation, the hand-set reward parameters, the ensemble's weights and threshold, and the
// provenance of the data it was trained on. Stored as versioned JSON.
#pragma once

#include <algorithm>
#include <array>
#include <string>
#include <vector>

namespace glassbot::detector {

// The six feature cues of the paper, in the order of the collective-reward vector.
enum class Feature { kHighlight = 0, kCr, kCb, kSaturation, kIntensity, kCrossCorrelation };
inline constexpr int kFeatureCount = 6;
std::string ToString(Feature feature);  // "highlight", "cr", "cb", "saturation", "intensity", "ncc"
Feature FeatureFromString(const std::string& text);  // throws Error naming the text and the choices

// Rw(d) of eq. (1) tabulated over [lo, hi) in equal bins; d outside is clamped to the end bins.
struct RewardTable {
  double lo = 0.0, hi = 1.0;
  std::vector<double> values;  // Rw per bin, each in [0, 1]
  // Rw(d): the value of d's bin, equal bins over [lo, hi) (below lo the first bin, from hi on
  // the last). Inline: three cues look it up on every connection. Throws Error if empty.
  double operator()(double d) const {
    if (values.empty()) ThrowEmpty();
    const int last = static_cast<int>(values.size()) - 1;
    const double x = (d - lo) / (hi - lo) * (last + 1);
    // from 0 on, truncation is floor (and the cheap one); below 0, or NaN, is the first bin
    return values[x >= 0.0 ? static_cast<int>(std::min(x, static_cast<double>(last))) : 0];
  }

 private:
  [[noreturn]] static void ThrowEmpty();
};

// Hand-set feature-reward models (paper III-A); picked by a small search on validation data.
struct HandSetParameters {
  double highlight_sigma_px = 20.0;  // Gaussian of the distance to the nearest highlight, ref px
  double michelson_lowering = 0.3;   // intensity: reward 1 when (C_e - C_i) / C_e >= this
  double michelson_min_exterior = 0.04;  // ... and the exterior contrast C_e is at least this
  double ncc_low = 0.2;              // cross-correlation: reward 1 when NCC in [low, high]
  double ncc_high = 0.9;
};

// One weak classifier of a boosted ensemble: a threshold on one cue's collective reward and
// the real-valued vote of each side (Real AdaBoost: half the weighted log-odds of glass there).
struct Stump {
  Feature cue = Feature::kSaturation;
  double threshold = 0.0;
  double below = 0.0, above = 0.0;  // vote when the reward is <= threshold, and when above
};

// Strong classifier over the six collective rewards; a node is semi-transparent when
// Score > threshold. kLogistic: score = sigmoid(bias + w . I). kBoosted: score =
// sigmoid(2 * sum of the stumps' votes), the probability estimate of Real AdaBoost.
struct Ensemble {
  enum class Kind { kLogistic, kBoosted };
  Kind kind = Kind::kLogistic;
  std::array<double, kFeatureCount> weights{};  // kLogistic
  double bias = 0.0;                            // kLogistic
  std::vector<Stump> stumps;                    // kBoosted
  double threshold = 0.5;
  double Score(const std::array<double, kFeatureCount>& rewards) const;
};
std::string ToString(Ensemble::Kind kind);  // "logistic", "boosted"
Ensemble::Kind EnsembleKindFromString(const std::string& text);  // throws Error naming the text

struct Provenance {
  std::string dataset;  // what the model was trained on (directory, and how it was made)
  std::string seed;     // the training seed
  std::string command;  // the command that made the model
};

class RewardModel {
 public:
  static constexpr int kVersion = 2;  // 2: the saturation table is over the relative loss

  RewardModel();  // an untrained model: flat tables of 0.5, zero weights

  // Throws glassbot::Error naming the file, the key and the value when the file is missing,
  // not JSON, of another version, or has a missing key, a wrong size or a value out of range.
  static RewardModel Load(const std::string& path);
  static RewardModel Parse(const std::string& json_text, const std::string& source_name);
  void Save(const std::string& path) const;  // atomically; throws Error if it cannot write
  std::string ToJson() const;

  RewardTable cr, cb, saturation;  // eq. (1) tables; d = |Cr_i - Cr_e|, |Cb_i - Cb_e|,
                                   // (S_e - S_i) / max(S_e, 32)
  HandSetParameters hand_set;
  Ensemble ensemble;
  Provenance provenance;
};

// <source dir>/detector/models/default.json, compiled in.
std::string DefaultModelPath();

}  // namespace glassbot::detector
