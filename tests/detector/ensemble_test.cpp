// The strong classifiers against their definitions: boosted stumps learn a band on one cue that
// no weighted sum can, use only the cues they may, and score within [0, 1].
#include "ensemble.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {
namespace {

// Glass exactly where the saturation reward lies in the band (0.4, 0.6); the other cues are noise.
void BandSamples(int n, std::uint64_t seed, std::vector<RewardVector>& samples,
                 std::vector<std::uint8_t>& labels) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int i = 0; i < n; ++i) {
    RewardVector r;
    for (double& v : r) v = unit(rng);
    const double s = r[static_cast<int>(Feature::kSaturation)];
    samples.push_back(r);
    labels.push_back(s > 0.4 && s < 0.6 ? 1 : 0);
  }
}

double Accuracy(const Ensemble& e, const std::vector<RewardVector>& samples,
                const std::vector<std::uint8_t>& labels) {
  int right = 0;
  for (size_t i = 0; i < samples.size(); ++i) right += (e.Score(samples[i]) > 0.5) == (labels[i] == 1);
  return static_cast<double>(right) / samples.size();
}

TEST(EnsembleTest, BoostedStumpsLearnABandThatNoWeightedSumCan) {
  std::vector<RewardVector> train, test;
  std::vector<std::uint8_t> train_labels, test_labels;
  BandSamples(4000, 1, train, train_labels);
  BandSamples(2000, 2, test, test_labels);
  const std::array<bool, kFeatureCount> all{true, true, true, true, true, true};
  const Ensemble boosted = FitBoosted(train, train_labels, all, 20);
  EXPECT_EQ(boosted.kind, Ensemble::Kind::kBoosted);
  EXPECT_LE(boosted.stumps.size(), 20u);
  EXPECT_GE(Accuracy(boosted, test, test_labels), 0.97);
  // the first two stumps cut the band's two edges, on the saturation cue
  ASSERT_GE(boosted.stumps.size(), 2u);
  for (int t = 0; t < 2; ++t) {
    EXPECT_EQ(boosted.stumps[t].cue, Feature::kSaturation);
    const double edge = boosted.stumps[t].threshold;
    EXPECT_TRUE(std::abs(edge - 0.4) < 0.02 || std::abs(edge - 0.6) < 0.02) << edge;
  }
  // a weighted sum of the cues is monotone in each, so it cannot cut a band
  const Ensemble logistic = FitEnsemble(train, train_labels);
  EXPECT_LT(Accuracy(logistic, test, test_labels), 0.85);
  for (const RewardVector& r : test) {
    EXPECT_GE(boosted.Score(r), 0.0);
    EXPECT_LE(boosted.Score(r), 1.0);
  }
  EXPECT_EQ(FitBoosted(train, train_labels, all, 20).stumps.size(), boosted.stumps.size());
}

TEST(EnsembleTest, BoostingUsesOnlyTheCuesItMay) {
  std::vector<RewardVector> samples;
  std::vector<std::uint8_t> labels;
  BandSamples(2000, 3, samples, labels);
  std::array<bool, kFeatureCount> without_saturation{true, true, true, true, true, true};
  without_saturation[static_cast<int>(Feature::kSaturation)] = false;
  const Ensemble e = FitBoosted(samples, labels, without_saturation, 10);
  ASSERT_FALSE(e.stumps.empty());
  for (const Stump& s : e.stumps) EXPECT_NE(s.cue, Feature::kSaturation);
  const std::vector<std::uint8_t> one_class(samples.size(), 0);
  EXPECT_THROW(FitBoosted(samples, one_class, without_saturation, 10), glassbot::Error);
}

}  // namespace
}  // namespace glassbot::detector::internal
