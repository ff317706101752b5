#include "rewards.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace glassbot::detector::internal {
namespace {

TEST(RewardHistogramTest, Equation1OnAHandComputedCase) {
  // d in bin 0: 3 transparent, 1 background; bin 1: 1 transparent, 3 background
  RewardHistogram histogram(0.0, 2.0, 2);
  for (int i = 0; i < 3; ++i) histogram.Add(0.5, true);
  histogram.Add(0.5, false);
  histogram.Add(1.5, true);
  for (int i = 0; i < 3; ++i) histogram.Add(1.5, false);
  const RewardTable table = histogram.Table(0.0, 0.0);
  EXPECT_DOUBLE_EQ(table(0.5), 3.0 / (3.0 + 1.0));
  EXPECT_DOUBLE_EQ(table(1.5), 1.0 / (1.0 + 3.0));
  // out-of-range d clamps to the end bins
  EXPECT_DOUBLE_EQ(table(-7.0), 0.75);
  EXPECT_DOUBLE_EQ(table(99.0), 0.25);
}

TEST(RewardHistogramTest, BalancesClassTotalsAndSmoothsEmptyBins) {
  // 10x more background than glass with the same shape: no evidence either way
  RewardHistogram histogram(0.0, 3.0, 3);
  histogram.Add(0.5, true);
  for (int i = 0; i < 10; ++i) histogram.Add(0.5, false);
  const RewardTable table = histogram.Table(0.0, 0.0);
  EXPECT_DOUBLE_EQ(table(0.5), 0.5);
  EXPECT_DOUBLE_EQ(histogram.Table(0.1, 0.0)(2.5), 0.5);  // empty bin
}

TEST(RewardHistogramTest, SmoothingKeepsAnIsolatedSpikeFromDominatingItsBin) {
  // plenty of evidence that small d is background and larger d glass, and one stray glass
  // connection far out among background ones
  RewardHistogram histogram(0.0, 20.0, 20);
  for (int b = 0; b < 20; ++b) {
    for (int i = 0; i < 50; ++i) histogram.Add(b + 0.5, b >= 5 && b < 10);
  }
  histogram.Add(15.5, true);
  const RewardTable raw = histogram.Table(0.0, 0.0);
  const RewardTable smoothed = histogram.Table(0.0, 1.5);
  EXPECT_GT(smoothed(7.5), 0.9);   // the glass band stays glass
  EXPECT_LT(smoothed(1.5), 0.1);   // and the background background
  EXPECT_LT(smoothed(15.5), 0.1);  // the stray count does not lift its bin ...
  EXPECT_GT(raw(15.5), 0.0);       // ... as the raw ratio lets it
  // the prior pulls an evidence-free table to 0.5
  EXPECT_DOUBLE_EQ(RewardHistogram(0.0, 1.0, 4).Table(0.05, 1.5)(0.5), 0.5);
}

TEST(DistortionTest, SaturationIsTheShareOfTheExteriorsThatTheInteriorLost) {
  NodeSet nodes;
  nodes.nodes.resize(4);
  nodes.nodes[0].saturation = 200;  // a vivid exterior
  nodes.nodes[1].saturation = 150;  // behind glass that takes a quarter of it
  nodes.nodes[2].saturation = 40;   // a dull exterior
  nodes.nodes[3].saturation = 30;   // the same glass in front of it
  EXPECT_FLOAT_EQ(ComputeDistortion(nodes, 1, 0).saturation, 0.25);
  EXPECT_FLOAT_EQ(ComputeDistortion(nodes, 3, 2).saturation, 0.25);  // the same distortion
  EXPECT_FLOAT_EQ(ComputeDistortion(nodes, 0, 1).saturation, -50.0 / 150.0);  // more vivid inside
  // near grey the share is taken of the floor, not of noise
  nodes.nodes[2].saturation = 4;
  nodes.nodes[3].saturation = 0;
  EXPECT_FLOAT_EQ(ComputeDistortion(nodes, 3, 2).saturation, 4.0 / kSaturationFloor);
}

TEST(HandSetRewardTest, HighlightIsAGaussianOfTheDistance) {
  EXPECT_DOUBLE_EQ(HighlightReward(0, 20), 1.0);
  EXPECT_NEAR(HighlightReward(20, 20), std::exp(-0.5), 1e-12);
  EXPECT_DOUBLE_EQ(HighlightReward(1e6, 20), 0.0);
}

TEST(HandSetRewardTest, IntensityRewardsLoweredMichelsonContrastOnTexture) {
  HandSetParameters p;
  p.michelson_lowering = 0.3;
  p.michelson_min_exterior = 0.05;
  EXPECT_EQ(IntensityReward(0.2, 0.5, p), 1.0);   // lowered by 60 %
  EXPECT_EQ(IntensityReward(0.45, 0.5, p), 0.0);  // by 10 %
  EXPECT_EQ(IntensityReward(0.6, 0.5, p), 0.0);   // raised
  EXPECT_EQ(IntensityReward(0.0, 0.02, p), 0.0);  // untextured exterior says nothing
}

TEST(HandSetRewardTest, CrossCorrelationRewardIsABand) {
  HandSetParameters p;
  p.ncc_low = 0.2;
  p.ncc_high = 0.9;
  EXPECT_EQ(CrossCorrelationReward(0.5, true, p), 1.0);
  EXPECT_EQ(CrossCorrelationReward(0.95, true, p), 0.0);
  EXPECT_EQ(CrossCorrelationReward(0.1, true, p), 0.0);
  EXPECT_EQ(CrossCorrelationReward(0.5, false, p), 0.0);
}

TEST(FeatureRewardsTest, TablesActOnTheirOwnDistortion) {
  RewardModel model;
  model.cr = RewardTable{0, 10, {0.9, 0.1}};
  model.cb = RewardTable{0, 10, {0.2, 0.8}};
  model.saturation = RewardTable{-10, 10, {0.3, 0.7}};
  Distortion d;
  d.cr = 2;
  d.cb = 7;
  d.saturation = 4;
  d.highlight_distance = 1e6;
  const auto rewards = FeatureRewards(d, model);
  EXPECT_DOUBLE_EQ(rewards[static_cast<int>(Feature::kCr)], 0.9);
  EXPECT_DOUBLE_EQ(rewards[static_cast<int>(Feature::kCb)], 0.8);
  EXPECT_DOUBLE_EQ(rewards[static_cast<int>(Feature::kSaturation)], 0.7);
  EXPECT_DOUBLE_EQ(rewards[static_cast<int>(Feature::kHighlight)], 0.0);
}

}  // namespace
}  // namespace glassbot::detector::internal
