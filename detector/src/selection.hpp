// Selection of the k suitably-fit exterior points of an interior point (paper III-B).
// Fast mode: k is split among the cluster stacks in proportion to the cluster fitness W_C, and
// each stack is sampled uniformly under the rejection mask (a rectangle of R's size centred at
// (p_i.x, p_i.y + 40 px)). Native mode: W = W_C * W_D for every exterior node, best k.
#pragma once

#include <random>
#include <span>
#include <vector>

#include <opencv2/core.hpp>

#include "clustering.hpp"
#include "glassbot/detector/options.hpp"
#include "nodes.hpp"

namespace glassbot::detector::internal {

struct Connection {
  int exterior = 0;   // node index of p_e
  float weight = 0;   // W = W_C * W_D
};

// The rejection mask of interior point p: R's size, centred at (p.x, p.y + offset_px).
cv::Rect RejectionMask(const cv::Point2f& p, const cv::Rect& region, double offset_px);

// Splits `total` into integer counts proportional to `weights` (largest remainder, ties to
// the lower index); all-zero weights give all-zero counts.
void SplitInProportion(std::span<const double> weights, int total, std::span<int> counts);

// Holds the scratch buffers, so one Selector per thread selects without allocating per node.
class Selector {
 public:
  Selector(const NodeSet& nodes, const Clusters& clusters, const std::vector<double>& fitness,
           const Options& options, double scale);

  // Writes up to options.k connections of interior node `interior` of `region` into out
  // (capacity k); returns how many. Fewer only when the mask holds fewer candidates than k.
  int SelectFast(int interior, const cv::Rect& region, std::mt19937_64& rng, Connection* out);
  int SelectNative(int interior, const cv::Rect& region, Connection* out);

  // The mask actually used by the last SelectFast (grown if it held too few candidates).
  const cv::Rect& last_mask() const { return last_mask_; }

 private:
  // Counts the exterior lattice nodes inside mask and outside region, per cluster.
  int GatherCandidates(const cv::Rect& mask, const cv::Rect& region);
  float Weight(const PointNode& interior, int exterior) const;

  const NodeSet& nodes_;
  const std::vector<double>& fitness_;
  const Options& options_;
  int cluster_count_;
  double scale_;
  cv::Rect image_;
  cv::Rect last_mask_;
  std::vector<int> candidates_;         // exterior nodes grouped by cluster
  std::vector<int> scratch_;            // exterior nodes in gathering order
  std::vector<int> bucket_begin_, bucket_count_;
  std::vector<double> stack_weight_;
  std::vector<int> quota_;
  std::vector<int> cursor_;             // per-bucket write position while gathering
  std::vector<std::pair<float, int>> scored_;
  std::vector<float> log_fitness_;      // log W_C, for the native ranking
};

}  // namespace glassbot::detector::internal
