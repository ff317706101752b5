// Collective reward, eq. (4): the fitness-weighted mean of a feature's rewards over the k
// connections of an interior point.
#pragma once

#include <array>
#include <span>

#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector::internal {

// I_i^f = (W_1 I_{i,1} + ... + W_k I_{i,k}) / (W_1 + ... + W_k); 0 without connections or
// when every weight is 0.
double CollectiveReward(std::span<const double> weights, std::span<const double> rewards);

// The same, accumulated connection by connection for all six features at once.
class CollectiveRewardAccumulator {
 public:
  void Add(double weight, const std::array<double, kFeatureCount>& rewards);
  std::array<double, kFeatureCount> Result() const;

 private:
  std::array<double, kFeatureCount> weighted_{};
  double weight_sum_ = 0.0;
};

}  // namespace glassbot::detector::internal
