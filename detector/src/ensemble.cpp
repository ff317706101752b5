// Strong classifier over the collective rewards: scoring, fitting and threshold choice.
#include "ensemble.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include <Eigen/Dense>

#include "glassbot/error.hpp"

namespace glassbot::detector {

double Ensemble::Score(const std::array<double, kFeatureCount>& rewards) const {
  double z = 0.0;
  if (kind == Kind::kBoosted) {
    for (const Stump& stump : stumps)
      z += rewards[static_cast<int>(stump.cue)] <= stump.threshold ? stump.below : stump.above;
    z *= 2.0;
  } else {
    z = bias;
    for (int f = 0; f < kFeatureCount; ++f) z += weights[f] * rewards[f];
  }
  return 1.0 / (1.0 + std::exp(-z));
}

namespace internal {

namespace {

// Throws Error unless both classes are present; returns the number of labels 1.
double RequireBothClasses(const std::vector<std::uint8_t>& labels) {
  const double positives = std::count(labels.begin(), labels.end(), 1);
  const double negatives = static_cast<double>(labels.size()) - positives;
  if (positives == 0 || negatives == 0) {
    throw Error("training data: needs both transparent and background nodes (has " +
                std::to_string(static_cast<long>(positives)) + " transparent, " +
                std::to_string(static_cast<long>(negatives)) + " background)");
  }
  return positives;
}

// The unconstrained class-balanced logistic fit (Newton's method) over the cues in use_cue.
Ensemble FitLogistic(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                     const std::array<bool, kFeatureCount>& use_cue, double l2) {
  constexpr int kDim = kFeatureCount + 1;
  const double positives = RequireBothClasses(labels);
  const double negatives = static_cast<double>(labels.size()) - positives;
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
      // a left-out cue is a zero column: its weight stays at 0 under the l2 term
      for (int f = 0; f < kFeatureCount; ++f) x(f + 1) = use_cue[f] ? samples[n][f] : 0.0;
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

}  // namespace

Ensemble FitEnsemble(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                     const std::array<bool, kFeatureCount>& use_cue, bool nonnegative, double l2) {
  GLASSBOT_CHECK(samples.size() == labels.size());
  std::array<bool, kFeatureCount> active = use_cue;
  for (;;) {
    const Ensemble ensemble = FitLogistic(samples, labels, active, l2);
    if (!nonnegative) return ensemble;
    // active set: the most negative weight's cue leaves, and the rest are refitted without it
    int worst = -1;
    for (int f = 0; f < kFeatureCount; ++f) {
      if (active[f] && ensemble.weights[f] < 0 && (worst < 0 || ensemble.weights[f] < ensemble.weights[worst]))
        worst = f;
    }
    if (worst < 0) return ensemble;
    active[worst] = false;
  }
}

Ensemble FitBoosted(const std::vector<RewardVector>& samples, const std::vector<std::uint8_t>& labels,
                    const std::array<bool, kFeatureCount>& use_cue, int rounds) {
  GLASSBOT_CHECK(samples.size() == labels.size() && rounds >= 1);
  const size_t n = samples.size();
  RequireBothClasses(labels);
  // each cue's samples in increasing order (ties by index, so the fit is fully determined)
  std::array<std::vector<std::uint32_t>, kFeatureCount> order;
  for (int f = 0; f < kFeatureCount; ++f) {
    if (!use_cue[f]) continue;
    order[f].resize(n);
    std::iota(order[f].begin(), order[f].end(), 0u);
    std::stable_sort(order[f].begin(), order[f].end(),
                     [&](std::uint32_t a, std::uint32_t b) { return samples[a][f] < samples[b][f]; });
  }
  std::vector<double> weight(n, 1.0 / static_cast<double>(n));
  const double epsilon = 1.0 / static_cast<double>(n);  // keeps a pure side's vote finite
  Ensemble ensemble;
  ensemble.kind = Ensemble::Kind::kBoosted;
  for (int round = 0; round < rounds; ++round) {
    double total_pos = 0.0, total_neg = 0.0;
    for (size_t i = 0; i < n; ++i) (labels[i] ? total_pos : total_neg) += weight[i];
    // the split that minimises Z = 2 sum over sides sqrt(W+ W-) (Schapire and Singer)
    double best_z = std::numeric_limits<double>::infinity();
    Stump best;
    double best_pos = 0.0, best_neg = 0.0;
    for (int f = 0; f < kFeatureCount; ++f) {
      if (!use_cue[f]) continue;
      double pos = 0.0, neg = 0.0;  // weight at or below the candidate threshold
      for (size_t k = 0; k + 1 < n; ++k) {
        const std::uint32_t i = order[f][k];
        (labels[i] ? pos : neg) += weight[i];
        const double here = samples[i][f], next = samples[order[f][k + 1]][f];
        if (next <= here) continue;  // only between distinct values
        const double z = std::sqrt(pos * neg) + std::sqrt((total_pos - pos) * (total_neg - neg));
        if (z < best_z) {
          best_z = z;
          best.cue = static_cast<Feature>(f);
          best.threshold = 0.5 * (here + next);
          best_pos = pos;
          best_neg = neg;
        }
      }
    }
    if (!std::isfinite(best_z)) break;  // every cue constant: nothing to split on
    best.below = 0.5 * std::log((best_pos + epsilon) / (best_neg + epsilon));
    best.above = 0.5 * std::log((total_pos - best_pos + epsilon) / (total_neg - best_neg + epsilon));
    ensemble.stumps.push_back(best);
    // reweight: the nodes this stump gets wrong count more in the next round
    double sum = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double vote = samples[i][static_cast<int>(best.cue)] <= best.threshold ? best.below : best.above;
      weight[i] *= std::exp(labels[i] ? -vote : vote);
      sum += weight[i];
    }
    for (double& w : weight) w /= sum;
  }
  if (ensemble.stumps.empty()) throw Error("training data: every cue in use is constant; nothing to boost");
  return ensemble;
}

double BestRegionThreshold(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels,
                           const std::vector<int>& groups, double ratio_threshold, double beta,
                           double* best_score) {
  GLASSBOT_CHECK(scores.size() == labels.size() && scores.size() == groups.size());
  std::map<int, std::vector<size_t>> regions;
  for (size_t n = 0; n < groups.size(); ++n) regions[groups[n]].push_back(n);
  std::vector<bool> truth;
  for (const auto& [group, members] : regions) {
    size_t positives = 0;
    for (size_t n : members) positives += labels[n];
    truth.push_back(positives > ratio_threshold * members.size());
  }
  // candidates: 200 quantiles of the scores
  std::vector<double> sorted = scores;
  std::sort(sorted.begin(), sorted.end());
  double best = -1.0, best_threshold = 0.5;
  for (int q = 1; q < 200 && !sorted.empty(); ++q) {
    const double threshold = sorted[sorted.size() * q / 200];
    long tp = 0, fp = 0, fn = 0;
    size_t r = 0;
    for (const auto& [group, members] : regions) {
      size_t above = 0;
      for (size_t n : members) above += scores[n] > threshold;
      const bool predicted = above > ratio_threshold * members.size();
      tp += predicted && truth[r];
      fp += predicted && !truth[r];
      fn += !predicted && truth[r];
      ++r;
    }
    const double b2 = beta * beta;
    const double f1 = tp > 0 ? (1 + b2) * tp / ((1 + b2) * tp + b2 * fn + fp) : 0.0;
    if (f1 > best) {
      best = f1;
      best_threshold = threshold;
    }
  }
  if (best_score != nullptr) *best_score = std::max(best, 0.0);
  return best_threshold;
}

}  // namespace internal
}  // namespace glassbot::detector
