// Random selection from the cluster stacks with rejection sampling, and the exhaustive native
// selection.
#include "selection.hpp"

#include <algorithm>
#include <cmath>

#include "fitness.hpp"

namespace glassbot::detector::internal {

cv::Rect RejectionMask(const cv::Point2f& p, const cv::Rect& region, double offset_px) {
  const double cx = p.x, cy = p.y + offset_px;
  return cv::Rect(static_cast<int>(std::lround(cx - region.width / 2.0)),
                  static_cast<int>(std::lround(cy - region.height / 2.0)), region.width,
                  region.height);
}

void SplitInProportion(std::span<const double> weights, int total, std::span<int> counts) {
  double sum = 0.0;
  for (double w : weights) sum += w;
  std::fill(counts.begin(), counts.end(), 0);
  if (sum <= 0.0) return;
  int assigned = 0;
  std::vector<std::pair<double, int>> remainders;
  for (size_t b = 0; b < weights.size(); ++b) {
    const double share = total * weights[b] / sum;
    counts[b] = static_cast<int>(std::floor(share));
    assigned += counts[b];
    if (weights[b] > 0.0) remainders.emplace_back(share - counts[b], static_cast<int>(b));
  }
  std::stable_sort(remainders.begin(), remainders.end(),
                   [](const auto& a, const auto& b) { return a.first > b.first; });
  for (size_t i = 0; assigned < total && i < remainders.size(); ++i, ++assigned) {
    ++counts[remainders[i].second];
  }
}

Selector::Selector(const NodeSet& nodes, const Clusters& clusters, const std::vector<double>& fitness,
                   const Options& options, double scale)
    : nodes_(nodes),
      fitness_(fitness),
      options_(options),
      cluster_count_(clusters.count()),
      scale_(scale),
      candidates_(nodes.grid_count),
      scratch_(nodes.grid_count),
      bucket_begin_(clusters.count()),
      bucket_count_(clusters.count()),
      stack_weight_(clusters.count()),
      quota_(clusters.count()),
      cursor_(clusters.count()) {
  const int width = nodes.grid_x.empty() ? 1 : nodes.grid_x.back() + 1;
  const int height = nodes.grid_y.empty() ? 1 : nodes.grid_y.back() + 1;
  image_ = cv::Rect(0, 0, width, height);
  scored_.reserve(nodes.grid_count);
  for (double w : fitness) log_fitness_.push_back(w > 0.0 ? static_cast<float>(std::log(w)) : -1e30f);
}

float Selector::Weight(const PointNode& interior, int exterior) const {
  const PointNode& e = nodes_.nodes[exterior];
  const double distance = std::hypot(e.x - interior.x, e.y - interior.y) / scale_;
  return static_cast<float>(fitness_[interior.cluster * cluster_count_ + e.cluster] *
                            DistanceFitness(distance, options_.sigma_distance_px));
}

int Selector::GatherCandidates(const cv::Rect& mask, const cv::Rect& region) {
  // lattice columns [x0, x1) and rows [y0, y1) inside a pixel span
  const auto range = [](const std::vector<int>& axis, int lo, int hi) {
    const auto first = std::lower_bound(axis.begin(), axis.end(), lo);
    const auto last = std::lower_bound(axis.begin(), axis.end(), hi);
    return std::pair<int, int>(static_cast<int>(first - axis.begin()),
                               static_cast<int>(last - axis.begin()));
  };
  const auto [x0, x1] = range(nodes_.grid_x, mask.x, mask.x + mask.width);
  const auto [y0, y1] = range(nodes_.grid_y, mask.y, mask.y + mask.height);
  // the region's own lattice span, skipped: its nodes are interior, not exterior
  const auto [rx0, rx1] = range(nodes_.grid_x, region.x, region.x + region.width);
  const auto [ry0, ry1] = range(nodes_.grid_y, region.y, region.y + region.height);
  // one pass collecting (node, cluster) into scratch, then a counting sort by cluster
  std::fill(bucket_count_.begin(), bucket_count_.end(), 0);
  int total = 0;
  const auto take = [&](int ix, int iy) {
    const int index = nodes_.GridIndex(ix, iy);
    scratch_[total++] = index;
    ++bucket_count_[nodes_.nodes[index].cluster];
  };
  for (int iy = y0; iy < y1; ++iy) {
    const bool in_region_rows = iy >= ry0 && iy < ry1;
    for (int ix = x0; ix < x1; ++ix) {
      if (in_region_rows && ix >= rx0 && ix < rx1) {
        ix = rx1 - 1;
        continue;
      }
      take(ix, iy);
    }
  }
  int begin = 0;
  for (int b = 0; b < cluster_count_; ++b) {
    bucket_begin_[b] = begin;
    cursor_[b] = begin;
    begin += bucket_count_[b];
  }
  for (int t = 0; t < total; ++t) {
    const int index = scratch_[t];
    candidates_[cursor_[nodes_.nodes[index].cluster]++] = index;
  }
  return total;
}

int Selector::SelectFast(int interior, const cv::Rect& region, std::mt19937_64& rng,
                         Connection* out) {
  const PointNode& p = nodes_.nodes[interior];
  cv::Rect mask = RejectionMask(cv::Point2f(p.x, p.y), region, options_.mask_offset_px * scale_);
  // the mask test is applied to each stack exactly: drawing uniformly from the stack members
  // that pass it is what rejection sampling yields, without the wasted draws. A mask that
  // holds too few exterior nodes (deep inside R, or off the image) grows about its centre.
  int total = GatherCandidates(mask, region);
  while (total < options_.min_candidates && (mask & image_) != image_) {
    const int w = static_cast<int>(std::ceil(mask.width * options_.mask_growth));
    const int h = static_cast<int>(std::ceil(mask.height * options_.mask_growth));
    mask = cv::Rect(mask.x - (w - mask.width) / 2, mask.y - (h - mask.height) / 2, w, h);
    total = GatherCandidates(mask, region);
  }
  last_mask_ = mask;
  if (total == 0) return 0;

  // how many of the k points each cluster stack gives: in proportion to W_C (eq. 2)
  for (int b = 0; b < cluster_count_; ++b) {
    stack_weight_[b] = bucket_count_[b] > 0 ? fitness_[p.cluster * cluster_count_ + b] : 0.0;
  }
  SplitInProportion(stack_weight_, options_.k, quota_);

  int written = 0;
  for (int b = 0; b < cluster_count_; ++b) {
    const int count = bucket_count_[b];
    int* stack = candidates_.data() + bucket_begin_[b];
    for (int t = 0; t < quota_[b]; ++t) {
      // without replacement while the stack lasts (partial Fisher-Yates), then with
      int j;
      if (t < count) {
        j = std::uniform_int_distribution<int>(t, count - 1)(rng);
        std::swap(stack[t], stack[j]);
        j = t;
      } else {
        j = std::uniform_int_distribution<int>(0, count - 1)(rng);
      }
      out[written++] = Connection{stack[j], Weight(p, stack[j])};
    }
  }
  return written;
}

int Selector::SelectNative(int interior, const cv::Rect& region, Connection* out) {
  const PointNode& p = nodes_.nodes[interior];
  // rank by log W = log W_C - d^2 / (2 sigma^2): the same order as W without an exp per node
  const double sigma = options_.sigma_distance_px * scale_;
  const float inv_two_sigma2 = static_cast<float>(1.0 / (2.0 * sigma * sigma));
  const float* log_fitness = log_fitness_.data() + p.cluster * cluster_count_;
  scored_.clear();
  for (int e = 0; e < nodes_.grid_count; ++e) {
    const PointNode& node = nodes_.nodes[e];
    if (region.contains(cv::Point(static_cast<int>(node.x), static_cast<int>(node.y)))) continue;
    const float dx = node.x - p.x, dy = node.y - p.y;
    scored_.emplace_back(log_fitness[node.cluster] - (dx * dx + dy * dy) * inv_two_sigma2, e);
  }
  const int k = std::min<int>(options_.k, static_cast<int>(scored_.size()));
  // best k; ties go to the lower node index so the result is fully determined
  std::partial_sort(scored_.begin(), scored_.begin() + k, scored_.end(),
                    [](const auto& a, const auto& b) {
                      return a.first != b.first ? a.first > b.first : a.second < b.second;
                    });
  for (int j = 0; j < k; ++j) out[j] = Connection{scored_[j].second, Weight(p, scored_[j].second)};
  return k;
}

}  // namespace glassbot::detector::internal
