// Collective reward of eq. (4).
#include "collective.hpp"

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {

double CollectiveReward(std::span<const double> weights, std::span<const double> rewards) {
  GLASSBOT_CHECK(weights.size() == rewards.size());
  double weighted = 0.0, normalization = 0.0;  // W'_1 = W_1 + ... + W_k
  for (size_t j = 0; j < weights.size(); ++j) {
    weighted += weights[j] * rewards[j];
    normalization += weights[j];
  }
  return normalization > 0.0 ? weighted / normalization : 0.0;
}

void CollectiveRewardAccumulator::Add(double weight,
                                      const std::array<double, kFeatureCount>& rewards) {
  for (int f = 0; f < kFeatureCount; ++f) weighted_[f] += weight * rewards[f];
  weight_sum_ += weight;
}

std::array<double, kFeatureCount> CollectiveRewardAccumulator::Result() const {
  std::array<double, kFeatureCount> result{};
  if (weight_sum_ <= 0.0) return result;
  for (int f = 0; f < kFeatureCount; ++f) result[f] = weighted_[f] / weight_sum_;
  return result;
}

}  // namespace glassbot::detector::internal
