// Feature distortions of a connection and the six feature-reward functions.
#include "rewards.hpp"

#include <cmath>

#include "features.hpp"

namespace glassbot::detector::internal {

Distortion ComputeDistortion(const NodeSet& nodes, int interior, int exterior) {
  const PointNode& i = nodes.nodes[interior];
  const PointNode& e = nodes.nodes[exterior];
  Distortion d;
  d.cr = std::abs(i.cr - e.cr);
  d.cb = std::abs(i.cb - e.cb);
  d.saturation = e.saturation - i.saturation;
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
  std::array<double, kFeatureCount> rewards{};
  rewards[static_cast<int>(Feature::kHighlight)] =
      HighlightReward(d.highlight_distance, model.hand_set.highlight_sigma_px);
  rewards[static_cast<int>(Feature::kCr)] = model.cr(d.cr);
  rewards[static_cast<int>(Feature::kCb)] = model.cb(d.cb);
  rewards[static_cast<int>(Feature::kSaturation)] = model.saturation(d.saturation);
  rewards[static_cast<int>(Feature::kIntensity)] =
      IntensityReward(d.michelson_interior, d.michelson_exterior, model.hand_set);
  rewards[static_cast<int>(Feature::kCrossCorrelation)] =
      CrossCorrelationReward(d.ncc, d.ncc_valid, model.hand_set);
  return rewards;
}

}  // namespace glassbot::detector::internal
