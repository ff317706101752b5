// The strong classifier built from the six weak ones (paper III-C): a class-balanced logistic
// combination of the collective rewards fitted by Newton's method, or boosted decision stumps;
// and its region-F1-best threshold.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector::internal {

using RewardVector = std::array<double, kFeatureCount>;

// Fits weights and bias (threshold left at 0.5) on samples with labels (1 = transparent).
// Each class weighs half, so the fit does not just learn how rare glass is. A cue with
// use_cue false is left out (weight 0). With `nonnegative`, a cue whose fitted weight comes out
// negative is left out too and the rest refitted (active set, most negative first), until
// every weight is >= 0. `l2` regularises.
Ensemble FitEnsemble(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                     const std::array<bool, kFeatureCount>& use_cue = {true, true, true, true, true, true},
                     bool nonnegative = false, double l2 = 1e-3);

// Real AdaBoost (Schapire and Singer) over one-cue decision stumps on the collective rewards:
// `rounds` stumps, each the split of one cue in use that minimises the normaliser Z, voting half
// the weighted log-odds of glass on each side; the samples start with equal weight. The
// threshold is left at 0.5.
Ensemble FitBoosted(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                    const std::array<bool, kFeatureCount>& use_cue, int rounds);

// The score threshold that maximises region-level F_beta: node n votes in region groups[n]; a
// region is predicted when more than ratio_threshold of its nodes score above the threshold, and
// truly holds glass when more than ratio_threshold of its labels are 1. beta < 1 weighs
// precision above recall. Writes the F_beta reached.
double BestRegionThreshold(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels,
                           const std::vector<int>& groups, double ratio_threshold, double beta,
                           double* best_score);

}  // namespace glassbot::detector::internal
