// Cr-Cb k-means of the point nodes and the hue-angle ranking of the clusters.
#include "clustering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace glassbot::detector::internal {

std::vector<int> RankByHueAngle(const std::vector<cv::Point2f>& centres) {
  const int n = static_cast<int>(centres.size());
  std::vector<double> angle(n);
  for (int c = 0; c < n; ++c) angle[c] = std::atan2(centres[c].y - 128.0, centres[c].x - 128.0);
  std::vector<int> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return angle[a] < angle[b]; });
  std::vector<int> rank(n);
  for (int r = 0; r < n; ++r) rank[order[r]] = r;
  return rank;
}

Clusters ClusterNodes(NodeSet& nodes, const Options& options, std::uint64_t seed) {
  // the centres are fitted on a sub-lattice (every kmeans_subsample-th node per axis): the
  // clustering is coarse by design, and a quarter of the points costs a quarter of the time
  const int nx = static_cast<int>(nodes.grid_x.size()), ny = static_cast<int>(nodes.grid_y.size());
  const int step = options.kmeans_subsample;
  std::vector<int> fitted;
  for (int iy = 0; iy < ny; iy += step) {
    for (int ix = 0; ix < nx; ix += step) fitted.push_back(nodes.GridIndex(ix, iy));
  }
  const int n = static_cast<int>(fitted.size());
  cv::Mat samples(n, 2, CV_32F);
  for (int i = 0; i < n; ++i) {
    samples.at<float>(i, 0) = nodes.nodes[fitted[i]].cr;
    samples.at<float>(i, 1) = nodes.nodes[fitted[i]].cb;
  }
  const int k = std::min(options.clusters, n);
  cv::Mat labels, centres;
  // cv::kmeans draws from the calling thread's cv::theRNG(); seed it for repeatable clusters
  cv::RNG& rng = cv::theRNG();
  const cv::RNG saved = rng;
  rng = cv::RNG(seed ^ 0x9e3779b97f4a7c15ULL);
  cv::kmeans(samples, k, labels,
             cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS,
                              options.kmeans_iterations, 0.25),
             1, cv::KMEANS_PP_CENTERS, centres);
  rng = saved;

  Clusters clusters;
  for (int c = 0; c < k; ++c) clusters.centres.emplace_back(centres.at<float>(c, 0), centres.at<float>(c, 1));
  clusters.rank = RankByHueAngle(clusters.centres);
  // every node, fitted or not, belongs to its nearest centre
  for (PointNode& node : nodes.nodes) {
    float best = 1e30f;
    for (int c = 0; c < k; ++c) {
      const float dx = node.cr - clusters.centres[c].x, dy = node.cb - clusters.centres[c].y;
      const float d2 = dx * dx + dy * dy;
      if (d2 < best) {
        best = d2;
        node.cluster = c;
      }
    }
  }
  return clusters;
}

}  // namespace glassbot::detector::internal
