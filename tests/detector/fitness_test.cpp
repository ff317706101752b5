#include "fitness.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "collective.hpp"

namespace glassbot::detector::internal {
namespace {

TEST(ClusterFitnessTest, Equation2OnHandComputedCases) {
  EXPECT_DOUBLE_EQ(ClusterFitness(0, 0, 1.5, 24), 1.0);
  // c_ind = 1, md = 10, sigma_c = 1.5, sigma_d = 24
  EXPECT_NEAR(ClusterFitness(1, 10, 1.5, 24), std::exp(-(1.0 / 4.5 + 100.0 / 1152.0)), 1e-12);
  // c_ind = 2, md = 24, sigma_c = 2, sigma_d = 24: exp(-(4/8 + 576/1152)) = exp(-1)
  EXPECT_NEAR(ClusterFitness(2, 24, 2, 24), std::exp(-1.0), 1e-12);
  EXPECT_LT(ClusterFitness(3, 0, 1.5, 24), ClusterFitness(1, 0, 1.5, 24));
  EXPECT_LT(ClusterFitness(0, 50, 1.5, 24), ClusterFitness(0, 10, 1.5, 24));
}

TEST(DistanceFitnessTest, GaussianOfTheImageDistance) {
  EXPECT_DOUBLE_EQ(DistanceFitness(0, 100), 1.0);
  EXPECT_NEAR(DistanceFitness(100, 100), std::exp(-0.5), 1e-12);
}

TEST(RankByHueAngleTest, RanksByAngleAroundTheGreyPoint) {
  // angles atan2(Cb - 128, Cr - 128): (160,128) -> 0, (128,160) -> pi/2, (96,128) -> pi, (128,96) -> -pi/2
  const std::vector<cv::Point2f> centres = {{160, 128}, {128, 160}, {96, 128}, {128, 96}};
  EXPECT_EQ(RankByHueAngle(centres), (std::vector<int>{1, 2, 3, 0}));
}

TEST(ClusterFitnessTableTest, UsesRankDifferenceAndCentreDistance) {
  Clusters clusters;
  clusters.centres = {{160, 128}, {128, 160}, {96, 128}};
  clusters.rank = RankByHueAngle(clusters.centres);  // 0, 1, 2
  Options options;
  const std::vector<double> table = ClusterFitnessTable(clusters, options);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(table[a * 3 + a], 1.0);
    for (int b = 0; b < 3; ++b) EXPECT_DOUBLE_EQ(table[a * 3 + b], table[b * 3 + a]);
  }
  EXPECT_NEAR(table[0 * 3 + 2], ClusterFitness(2, 64, options.sigma_c, options.sigma_d), 1e-12);
}

TEST(CollectiveRewardTest, Equation4IsTheFitnessWeightedMean) {
  const std::vector<double> weights = {1.0, 3.0};
  const std::vector<double> rewards = {0.2, 0.6};
  EXPECT_NEAR(CollectiveReward(weights, rewards), (1 * 0.2 + 3 * 0.6) / 4.0, 1e-12);
  EXPECT_DOUBLE_EQ(CollectiveReward(std::vector<double>{0.0, 0.0}, rewards), 0.0);
  EXPECT_DOUBLE_EQ(CollectiveReward({}, {}), 0.0);

  CollectiveRewardAccumulator accumulator;
  accumulator.Add(1.0, {0.2, 1, 0, 0, 0, 0});
  accumulator.Add(3.0, {0.6, 1, 0, 0, 0, 1});
  const auto result = accumulator.Result();
  EXPECT_NEAR(result[0], 0.5, 1e-12);
  EXPECT_NEAR(result[1], 1.0, 1e-12);
  EXPECT_NEAR(result[5], 0.75, 1e-12);
}

}  // namespace
}  // namespace glassbot::detector::internal
