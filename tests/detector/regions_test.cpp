#include "regions.hpp"

#include <gtest/gtest.h>

#include "nodes.hpp"

namespace glassbot::detector::internal {
namespace {

TEST(RegionGridTest, TwelveRegionsTileTheImageExactly) {
  for (const cv::Size size : {cv::Size(640, 480), cv::Size(320, 240), cv::Size(333, 197), cv::Size(5, 3)}) {
    const std::vector<cv::Rect> regions = RegionGrid(size.width, size.height, 3, 4);
    ASSERT_EQ(regions.size(), 12u);
    cv::Mat cover = cv::Mat::zeros(size, CV_32S);
    for (const cv::Rect& r : regions) cover(r) += 1;
    EXPECT_EQ(cv::countNonZero(cover != 1), 0) << size;
  }
}

TEST(RegionGridTest, EachRegionIsATwelfthOfTheImageRowMajor) {
  const std::vector<cv::Rect> regions = RegionGrid(640, 480, 3, 4);
  for (const cv::Rect& r : regions) EXPECT_EQ(r.area(), 640 * 480 / 12);
  EXPECT_EQ(regions[1], cv::Rect(160, 0, 160, 160));   // row 0, col 1
  EXPECT_EQ(regions[11], cv::Rect(480, 320, 160, 160));  // row 2, col 3
}

TEST(DetectionRatioTest, TransparentOverInterior) {
  EXPECT_DOUBLE_EQ(DetectionRatio(16, 64), 0.25);
  EXPECT_DOUBLE_EQ(DetectionRatio(0, 0), 0.0);
}

TEST(NodesTest, InteriorLatticeHasTheReferenceStride) {
  // 160 px region at 20 px stride: 8 x 8 nodes, the first at 10 px
  const std::vector<cv::Point> nodes = InteriorNodePositions(cv::Rect(160, 0, 160, 160), 20);
  ASSERT_EQ(nodes.size(), 64u);
  EXPECT_EQ(nodes.front(), cv::Point(170, 10));
  EXPECT_EQ(nodes.back(), cv::Point(310, 150));
}

TEST(NodesTest, ASpanThinnerThanHalfAStrideGetsItsMiddleNode) {
  EXPECT_EQ(LatticePositions(100, 3, 20), std::vector<int>{101});
  EXPECT_EQ(LatticePositions(0, 10, 20), std::vector<int>{5});
  EXPECT_EQ(LatticePositions(0, 11, 20), std::vector<int>{10});  // the offset fits: as usual
  EXPECT_TRUE(LatticePositions(0, 0, 20).empty());
}

TEST(NodesTest, ExteriorLatticeIsDenserThanInteriorAndScalesWithWidth) {
  for (const int width : {320, 640}) {
    const int height = width * 3 / 4;
    const Options options;
    const FeatureMaps maps = ComputeFeatureMaps(cv::Mat(height, width, CV_8UC3, cv::Scalar(80, 90, 100)), options);
    const std::vector<cv::Rect> regions = RegionGrid(width, height, 3, 4);
    const NodeSet nodes = BuildNodes(maps, regions, options);
    // same node counts at any resolution: 64 x 48 exterior, 8 x 8 interior per region
    EXPECT_EQ(nodes.grid_count, 64 * 48);
    for (int r = 0; r < 12; ++r) EXPECT_EQ(nodes.interior_begin[r + 1] - nodes.interior_begin[r], 64);
    EXPECT_EQ(nodes.exterior_stride, width / 64);
  }
}

}  // namespace
}  // namespace glassbot::detector::internal
