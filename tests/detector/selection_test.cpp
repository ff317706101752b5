#include "selection.hpp"

#include <gtest/gtest.h>

#include <map>

#include "analysis.hpp"
#include "fitness.hpp"
#include "synthetic_images.hpp"

namespace glassbot::detector::internal {
namespace {

TEST(RejectionMaskTest, HasTheRegionsSizeAndSitsFortyPixelsBelowThePoint) {
  const cv::Rect region(160, 160, 160, 160);
  EXPECT_EQ(RejectionMask(cv::Point2f(200, 170), region, 40), cv::Rect(120, 130, 160, 160));
}

TEST(SplitInProportionTest, SumsToTotalAndFollowsTheWeights) {
  std::vector<int> counts(3);
  SplitInProportion(std::vector<double>{1.0, 0.5, 0.5}, 32, counts);
  EXPECT_EQ(counts, (std::vector<int>{16, 8, 8}));
  SplitInProportion(std::vector<double>{1.0, 1.0, 1.0}, 32, counts);
  EXPECT_EQ(counts[0] + counts[1] + counts[2], 32);
  EXPECT_EQ(counts, (std::vector<int>{11, 11, 10}));
  SplitInProportion(std::vector<double>{0.0, 0.0, 0.0}, 32, counts);
  EXPECT_EQ(counts, (std::vector<int>{0, 0, 0}));
}

class SelectionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const cv::Rect glass(200, 170, 180, 150);
    const cv::Rect opaque(440, 60, 120, 140);
    scene_ = testing::MakeScene(640, 480, testing::Background::kBlobs, 3, &glass, &opaque);
    frame_ = AnalyseFrame(scene_.bgr, options_, 11);
  }

  // exterior lattice nodes inside mask and outside region, per cluster
  std::vector<int> CandidatesPerCluster(const cv::Rect& mask, const cv::Rect& region) const {
    std::vector<int> counts(frame_.clusters.count());
    for (int e = 0; e < frame_.nodes.grid_count; ++e) {
      const cv::Point p(frame_.nodes.nodes[e].x, frame_.nodes.nodes[e].y);
      if (mask.contains(p) && !region.contains(p)) ++counts[frame_.nodes.nodes[e].cluster];
    }
    return counts;
  }

  testing::SyntheticImage scene_;
  Options options_;
  FrameAnalysis frame_;
};

TEST_F(SelectionTest, FastSelectionStaysInsideTheRejectionMaskAndOutsideTheRegion) {
  const int region = 5;  // row 1, col 1
  const cv::Rect rect = frame_.regions[region];
  Selector selector(frame_.nodes, frame_.clusters, frame_.fitness, options_, frame_.maps.scale);
  std::mt19937_64 rng(5);
  std::vector<Connection> out(options_.k);
  int ungrown = 0;
  for (int node = frame_.nodes.interior_begin[region]; node < frame_.nodes.interior_begin[region + 1]; ++node) {
    const int count = selector.SelectFast(node, rect, rng, out.data());
    EXPECT_EQ(count, options_.k);
    const PointNode& p = frame_.nodes.nodes[node];
    const cv::Rect mask = selector.last_mask();
    if (mask == RejectionMask(cv::Point2f(p.x, p.y), rect, 40)) ++ungrown;
    for (int j = 0; j < count; ++j) {
      const PointNode& e = frame_.nodes.nodes[out[j].exterior];
      EXPECT_TRUE(mask.contains(cv::Point(e.x, e.y)));
      EXPECT_FALSE(rect.contains(cv::Point(e.x, e.y)));
      EXPECT_LT(out[j].exterior, frame_.nodes.grid_count);
    }
  }
  // the paper's mask holds enough exterior points for most interior points (the bottom half)
  EXPECT_GE(ungrown, 24);
}

TEST_F(SelectionTest, PointsPerClusterStackFollowClusterFitness) {
  const int region = 5;
  const cv::Rect rect = frame_.regions[region];
  Selector selector(frame_.nodes, frame_.clusters, frame_.fitness, options_, frame_.maps.scale);
  std::mt19937_64 rng(9);
  std::vector<Connection> out(options_.k);
  const int n_clusters = frame_.clusters.count();
  for (int node = frame_.nodes.interior_begin[region]; node < frame_.nodes.interior_begin[region + 1]; ++node) {
    const int count = selector.SelectFast(node, rect, rng, out.data());
    const std::vector<int> candidates = CandidatesPerCluster(selector.last_mask(), rect);
    std::vector<double> weights(n_clusters);
    const int a = frame_.nodes.nodes[node].cluster;
    for (int b = 0; b < n_clusters; ++b) weights[b] = candidates[b] > 0 ? frame_.fitness[a * n_clusters + b] : 0.0;
    std::vector<int> expected(n_clusters);
    SplitInProportion(weights, options_.k, expected);
    std::vector<int> got(n_clusters);
    for (int j = 0; j < count; ++j) ++got[frame_.nodes.nodes[out[j].exterior].cluster];
    EXPECT_EQ(got, expected) << "node " << node;
  }
}

TEST_F(SelectionTest, DrawsWithinAStackAreUniformAndSeeded) {
  const int region = 5;
  const cv::Rect rect = frame_.regions[region];
  const int node = frame_.nodes.interior_begin[region + 1] - 1;  // bottom right: a big mask part outside
  Selector selector(frame_.nodes, frame_.clusters, frame_.fitness, options_, frame_.maps.scale);
  std::vector<Connection> out(options_.k);
  std::map<int, int> hits;
  int draws = 0;
  const int trials = 3000;
  for (int t = 0; t < trials; ++t) {
    std::mt19937_64 rng(t);
    const int count = selector.SelectFast(node, rect, rng, out.data());
    for (int j = 0; j < count; ++j) {
      if (frame_.nodes.nodes[out[j].exterior].cluster != frame_.nodes.nodes[node].cluster) continue;
      ++hits[out[j].exterior];
      ++draws;
    }
  }
  const int candidates = CandidatesPerCluster(selector.last_mask(), rect)[frame_.nodes.nodes[node].cluster];
  ASSERT_GT(candidates, 4);
  ASSERT_EQ(static_cast<int>(hits.size()), candidates);  // every member gets drawn
  const double expected = static_cast<double>(draws) / candidates;
  for (const auto& [index, n] : hits) EXPECT_NEAR(n, expected, 5 * std::sqrt(expected) + 1) << index;

  std::mt19937_64 a(42), b(42);
  std::vector<Connection> first(options_.k), second(options_.k);
  selector.SelectFast(node, rect, a, first.data());
  selector.SelectFast(node, rect, b, second.data());
  for (int j = 0; j < options_.k; ++j) EXPECT_EQ(first[j].exterior, second[j].exterior);
}

TEST_F(SelectionTest, NativeSelectionKeepsTheBestKByFitness) {
  const int region = 6;
  const cv::Rect rect = frame_.regions[region];
  Selector selector(frame_.nodes, frame_.clusters, frame_.fitness, options_, frame_.maps.scale);
  std::vector<Connection> out(options_.k);
  const int node = frame_.nodes.interior_begin[region] + 10;
  ASSERT_EQ(selector.SelectNative(node, rect, out.data()), options_.k);
  const PointNode& p = frame_.nodes.nodes[node];
  const int n_clusters = frame_.clusters.count();
  std::vector<double> all;
  for (int e = 0; e < frame_.nodes.grid_count; ++e) {
    const PointNode& q = frame_.nodes.nodes[e];
    if (rect.contains(cv::Point(q.x, q.y))) continue;
    all.push_back(frame_.fitness[p.cluster * n_clusters + q.cluster] *
                  DistanceFitness(std::hypot(q.x - p.x, q.y - p.y), options_.sigma_distance_px));
  }
  std::sort(all.rbegin(), all.rend());
  for (int j = 0; j < options_.k; ++j) EXPECT_NEAR(out[j].weight, all[j], 1e-5);
}

}  // namespace
}  // namespace glassbot::detector::internal
