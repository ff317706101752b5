// The strong classifier built from the six weak ones (paper III-C): a class-balanced logistic
// combination of the collective rewards, fitted by Newton's method, and its F1-best threshold.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector::internal {

using RewardVector = std::array<double, kFeatureCount>;

// Fits weights and bias (threshold left at 0.5) on samples with labels (1 = transparent).
// Each class weighs half, so the fit does not just learn how rare glass is. `l2` regularises.
Ensemble FitEnsemble(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                     double l2 = 1e-3);

// The score threshold that maximises F1 of (score > threshold) against labels.
double BestF1Threshold(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels);

}  // namespace glassbot::detector::internal
