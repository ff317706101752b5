// Coarse clustering of the point nodes in Cr-Cb (paper III-B), seeded, and the ranking of the
// clusters by hue angle that eq. (2)'s cluster index c_ind refers to.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "glassbot/detector/options.hpp"
#include "nodes.hpp"

namespace glassbot::detector::internal {

struct Clusters {
  std::vector<cv::Point2f> centres;  // (Cr, Cb) centre of gravity per cluster
  std::vector<int> rank;             // rank of each cluster by hue angle around (128, 128)
  int count() const { return static_cast<int>(centres.size()); }
};

// Ranks centres by their hue angle atan2(Cb - 128, Cr - 128), ascending; the paper sorts the
// clusters (by bubble sort) so that neighbouring ranks are neighbouring hues.
std::vector<int> RankByHueAngle(const std::vector<cv::Point2f>& centres);

// k-means (cv::kmeans, k-means++ seeded through cv::RNG(seed)) over the exterior lattice, which
// covers the whole image, thinned to every Options::kmeans_subsample-th node per axis; every
// node, interior ones included, gets its nearest centre.
Clusters ClusterNodes(NodeSet& nodes, const Options& options, std::uint64_t seed);

}  // namespace glassbot::detector::internal
