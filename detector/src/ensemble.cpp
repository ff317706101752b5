// Strong classifier over the collective rewards: scoring, fitting and threshold choice.
#include "ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <Eigen/Dense>

#include "glassbot/error.hpp"

namespace glassbot::detector {

double Ensemble::Score(const std::array<double, kFeatureCount>& rewards) const {
  double z = bias;
  for (int f = 0; f < kFeatureCount; ++f) z += weights[f] * rewards[f];
  return 1.0 / (1.0 + std::exp(-z));
}

namespace internal {

Ensemble FitEnsemble(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                     double l2) {
  GLASSBOT_CHECK(samples.size() == labels.size());
  constexpr int kDim = kFeatureCount + 1;
  const double positives = std::count(labels.begin(), labels.end(), 1);
  const double negatives = static_cast<double>(labels.size()) - positives;
  if (positives == 0 || negatives == 0) {
    throw Error("training data: needs both transparent and background nodes (has " +
                std::to_string(static_cast<long>(positives)) + " transparent, " +
                std::to_string(static_cast<long>(negatives)) + " background)");
  }
  const double w_pos = 0.5 / positives, w_neg = 0.5 / negatives;
  Eigen::Matrix<double, kDim, 1> beta = Eigen::Matrix<double, kDim, 1>::Zero();
  for (int iteration = 0; iteration < 50; ++iteration) {
    Eigen::Matrix<double, kDim, 1> gradient = l2 * beta;
    Eigen::Matrix<double, kDim, kDim> hessian = l2 * Eigen::Matrix<double, kDim, kDim>::Identity();
    gradient(0) -= l2 * beta(0);  // the bias is not regularised
    hessian(0, 0) = 1e-12;
    for (size_t n = 0; n < samples.size(); ++n) {
      Eigen::Matrix<double, kDim, 1> x;
      x(0) = 1.0;
      for (int f = 0; f < kFeatureCount; ++f) x(f + 1) = samples[n][f];
      const double p = 1.0 / (1.0 + std::exp(-beta.dot(x)));
      const double weight = labels[n] ? w_pos : w_neg;
      gradient += weight * (p - labels[n]) * x;
      hessian += weight * std::max(p * (1.0 - p), 1e-9) * x * x.transpose();
    }
    const Eigen::Matrix<double, kDim, 1> step = hessian.ldlt().solve(gradient);
    beta -= step;
    if (step.norm() < 1e-9) break;
  }
  Ensemble ensemble;
  ensemble.bias = beta(0);
  for (int f = 0; f < kFeatureCount; ++f) ensemble.weights[f] = beta(f + 1);
  ensemble.threshold = 0.5;
  return ensemble;
}

double BestF1Threshold(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels) {
  GLASSBOT_CHECK(scores.size() == labels.size());
  std::vector<size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] > scores[b]; });
  const double positives = std::count(labels.begin(), labels.end(), 1);
  double best_f1 = -1.0, best_threshold = 0.5, true_pos = 0.0;
  // sweep the threshold down through the sorted scores; predicted positive = scores above it
  for (size_t rank = 0; rank < order.size(); ++rank) {
    true_pos += labels[order[rank]];
    const bool tie_next = rank + 1 < order.size() && scores[order[rank + 1]] == scores[order[rank]];
    if (tie_next) continue;
    const double predicted = static_cast<double>(rank + 1);
    const double f1 = 2.0 * true_pos / (predicted + positives);
    if (f1 > best_f1) {
      best_f1 = f1;
      const double next = rank + 1 < order.size() ? scores[order[rank + 1]] : 0.0;
      best_threshold = 0.5 * (scores[order[rank]] + next);
    }
  }
  return best_threshold;
}

}  // namespace internal
}  // namespace glassbot::detector
