// Feature distortions of a connection and the six feature-reward functions.
#include "rewards.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "features.hpp"

namespace glassbot::detector::internal {

Distortion ComputeDistortion(const NodeSet& nodes, int interior, int exterior) {
  const PointNode& i = nodes.nodes[interior];
  const PointNode& e = nodes.nodes[exterior];
  Distortion d;
  d.cr = std::abs(i.cr - e.cr);
  d.cb = std::abs(i.cb - e.cb);
  d.saturation = (e.saturation - i.saturation) / std::max(e.saturation, kSaturationFloor);
  d.highlight_distance = i.highlight_distance;
  d.michelson_interior = i.michelson;
  d.michelson_exterior = e.michelson;
  d.ncc_valid = i.patch_valid && e.patch_valid;
  d.ncc = d.ncc_valid ? NormalizedCrossCorrelation(nodes.Patch(interior), nodes.Patch(exterior),
                                                   nodes.patch_size)
                      : 0.0;
  return d;
}

double HighlightReward(double distance_px, double sigma_px) {
  // most points are far from every highlight; beyond 6 sigma the Gaussian is below 1e-8
  if (distance_px > 6.0 * sigma_px) return 0.0;
  return std::exp(-distance_px * distance_px / (2.0 * sigma_px * sigma_px));
}

double IntensityReward(double michelson_interior, double michelson_exterior,
                       const HandSetParameters& parameters) {
  // only a textured exterior can show that transparency lowered the contrast
  if (michelson_exterior < parameters.michelson_min_exterior) return 0.0;
  const double lowering = (michelson_exterior - michelson_interior) / michelson_exterior;
  return lowering >= parameters.michelson_lowering ? 1.0 : 0.0;
}

double CrossCorrelationReward(double ncc, bool valid, const HandSetParameters& parameters) {
  if (!valid) return 0.0;
  return ncc >= parameters.ncc_low && ncc <= parameters.ncc_high ? 1.0 : 0.0;
}

std::array<double, kFeatureCount> FeatureRewards(const Distortion& d, const RewardModel& model) {
  return FeatureRewards(d, model, HighlightReward(d.highlight_distance, model.hand_set.highlight_sigma_px));
}

std::array<double, kFeatureCount> FeatureRewards(const Distortion& d, const RewardModel& model,
                                                 double highlight_reward) {
  std::array<double, kFeatureCount> rewards{};
  rewards[static_cast<int>(Feature::kHighlight)] = highlight_reward;
  rewards[static_cast<int>(Feature::kCr)] = model.cr(d.cr);
  rewards[static_cast<int>(Feature::kCb)] = model.cb(d.cb);
  rewards[static_cast<int>(Feature::kSaturation)] = model.saturation(d.saturation);
  rewards[static_cast<int>(Feature::kIntensity)] =
      IntensityReward(d.michelson_interior, d.michelson_exterior, model.hand_set);
  rewards[static_cast<int>(Feature::kCrossCorrelation)] =
      CrossCorrelationReward(d.ncc, d.ncc_valid, model.hand_set);
  return rewards;
}

RewardHistogram::RewardHistogram(double lo, double hi, int bins)
    : lo_(lo), hi_(hi), transparent_(bins), background_(bins) {}

void RewardHistogram::Add(double d, bool transparent, double weight) {
  const int bins = static_cast<int>(transparent_.size());
  const int bin = std::clamp(static_cast<int>(std::floor((d - lo_) / (hi_ - lo_) * bins)), 0, bins - 1);
  (transparent ? transparent_ : background_)[bin] += weight;
}

double RewardHistogram::TransparentTotal() const {
  return std::accumulate(transparent_.begin(), transparent_.end(), 0.0);
}

namespace {

// The histogram convolved with a Gaussian of sigma bins (truncated at 3 sigma, mass kept at the
// ends by renormalising the kernel there).
std::vector<double> Smoothed(const std::vector<double>& counts, double sigma) {
  if (sigma <= 0.0) return counts;
  const int n = static_cast<int>(counts.size());
  const int reach = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> out(n, 0.0);
  for (int b = 0; b < n; ++b) {
    double sum = 0.0, norm = 0.0;
    for (int o = std::max(0, b - reach); o <= std::min(n - 1, b + reach); ++o) {
      const double w = std::exp(-0.5 * (o - b) * (o - b) / (sigma * sigma));
      sum += w * counts[o];
      norm += w;
    }
    out[b] = sum / norm;
  }
  return out;
}

}  // namespace

RewardTable RewardHistogram::Table(double prior_strength, double smoothing_bins) const {
  // reweight each class to half of the sample set, then eq. (1) on the balanced counts
  const double total_tr = TransparentTotal();
  const double total_bg = std::accumulate(background_.begin(), background_.end(), 0.0);
  const double total = total_tr + total_bg;
  const double w_tr = total_tr > 0.0 ? total / (2.0 * total_tr) : 0.0;
  const double w_bg = total_bg > 0.0 ? total / (2.0 * total_bg) : 0.0;
  const std::vector<double> transparent = Smoothed(transparent_, smoothing_bins);
  const std::vector<double> background = Smoothed(background_, smoothing_bins);
  const double prior = prior_strength * total / static_cast<double>(transparent_.size());
  RewardTable table{lo_, hi_, {}};
  for (size_t b = 0; b < transparent.size(); ++b) {
    const double tr = w_tr * transparent[b] + prior;
    const double bg = w_bg * background[b] + prior;
    table.values.push_back(tr + bg > 0.0 ? tr / (tr + bg) : 0.5);
  }
  return table;
}

}  // namespace glassbot::detector::internal
