// Detector::Detect: the collective-reward pipeline of Algorithm 1 over the region grid, regions
// spread over threads; and DetectFromMask, the same grid and nodes scored by a ground-truth mask.
#include "glassbot/detector/detector.hpp"

#include <chrono>
#include <thread>

#include "analysis.hpp"
#include "collective.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/error.hpp"
#include "nodes.hpp"
#include "regions.hpp"
#include "rewards.hpp"

namespace glassbot::detector {

using internal::Connection;

Detector::Detector(RewardModel model, Options options)
    : model_(std::move(model)), options_(std::move(options)) {
  options_.Validate();
}

namespace {

// Collective rewards, the strong classifier and the detection ratio of one region.
void ScoreRegion(const internal::FrameAnalysis& frame, int region, const Options& options,
                 const RewardModel& model, std::uint64_t seed, Detection& detection) {
  internal::Selector selector(frame.nodes, frame.clusters, frame.fitness, options, frame.maps.scale);
  internal::RegionConnections connections;
  internal::SelectRegion(frame, region, options, seed, selector, connections);
  const int interior_count = static_cast<int>(connections.counts.size());
  Region& out = detection.regions[region];
  for (int n = 0; n < interior_count; ++n) {
    const int node = connections.begin + n;
    internal::CollectiveRewardAccumulator collective;  // eq. (4), all six features
    const double highlight = internal::HighlightReward(frame.nodes.nodes[node].highlight_distance,
                                                       model.hand_set.highlight_sigma_px);
    for (int j = 0; j < connections.counts[n]; ++j) {
      const Connection& c = connections.connections[static_cast<size_t>(n) * connections.k + j];
      const internal::Distortion d = internal::ComputeDistortion(frame.nodes, node, c.exterior);
      collective.Add(c.weight, internal::FeatureRewards(d, model, highlight));
    }
    Node& result = detection.nodes[node - frame.nodes.grid_count];
    result.score = model.ensemble.Score(collective.Result());
    result.transparent = result.score > model.ensemble.threshold;
    out.transparent_nodes += result.transparent ? 1 : 0;
  }
  out.interior_nodes = interior_count;
  out.ratio = internal::DetectionRatio(out.transparent_nodes, out.interior_nodes);
  out.highlighted = out.ratio > options.detection_ratio_threshold;
}

// The grid of an image of `width` x `height` and, with an analysis, its interior nodes in image
// pixels, before any classification.
Detection EmptyDetection(int width, int height, const Options& options,
                         const internal::FrameAnalysis* frame) {
  Detection detection;
  detection.width = width;
  detection.height = height;
  detection.rows = options.rows;
  detection.cols = options.cols;
  const std::vector<cv::Rect> rects = internal::RegionGrid(width, height, options.rows, options.cols);
  for (size_t r = 0; r < rects.size(); ++r) {
    Region region;
    region.row = static_cast<int>(r) / options.cols;
    region.col = static_cast<int>(r) % options.cols;
    region.x = rects[r].x;
    region.y = rects[r].y;
    region.w = rects[r].width;
    region.h = rects[r].height;
    detection.regions.push_back(region);
    if (frame == nullptr) continue;
    const internal::NodeSet& nodes = frame->nodes;
    for (int n = nodes.interior_begin[r]; n < nodes.interior_begin[r + 1]; ++n) {
      const cv::Point p = frame->geometry.ToImage(nodes.nodes[n].x, nodes.nodes[n].y);
      Node node;
      node.x = p.x;
      node.y = p.y;
      node.region = static_cast<int>(r);
      detection.nodes.push_back(node);
    }
  }
  return detection;
}

}  // namespace

Detection Detector::Detect(const cv::Mat& bgr, std::uint64_t seed) const {
  const auto start = std::chrono::steady_clock::now();
  // one analysis per thread, kept between calls: its buffers are reused frame after frame
  thread_local internal::FrameAnalysis workspace;
  internal::AnalyseFrame(bgr, options_, seed, workspace);
  const internal::FrameAnalysis& frame = workspace;
  Detection detection = EmptyDetection(bgr.cols, bgr.rows, options_, &frame);

  const auto rewards_start = std::chrono::steady_clock::now();
  const int region_count = static_cast<int>(frame.regions.size());
  const int threads = std::min(options_.threads, region_count);
  // regions are independent and each writes only its own region and nodes
  const auto work = [&](int first) {
    for (int r = first; r < region_count; r += threads) {
      ScoreRegion(frame, r, options_, model_, seed, detection);
    }
  };
  std::vector<std::thread> workers;
  for (int t = 1; t < threads; ++t) workers.emplace_back(work, t);
  work(0);
  for (std::thread& worker : workers) worker.join();
  workspace.maps.bgr.release();  // the workspace keeps its buffers, not the caller's image

  const auto now = std::chrono::steady_clock::now();
  detection.timing.features_ms = frame.features_ms;
  detection.timing.clustering_ms = frame.clustering_ms;
  detection.timing.rewards_ms = std::chrono::duration<double, std::milli>(now - rewards_start).count();
  detection.timing.total_ms = std::chrono::duration<double, std::milli>(now - start).count();
  return detection;
}

Detection DetectFromGlassPixels(const cv::Mat& glass, const cv::Mat& probability,
                                const Options& options) {
  options.Validate();
  if (glass.empty()) throw Error("mask: empty (0 x 0 pixels)");
  if (glass.type() != CV_8UC1) {
    throw Error("mask: type " + std::to_string(glass.type()) + " is not 8-bit single-channel");
  }
  const bool scored = !probability.empty();
  GLASSBOT_CHECK(!scored || (probability.type() == CV_32FC1 && probability.size() == glass.size()));
  Detection detection = EmptyDetection(glass.cols, glass.rows, options, nullptr);
  // the nodes Detect has on an image of this size: laid out where it analyses the image
  const auto geometry = internal::AnalysisGeometry::Of(glass.size(), options);
  const std::vector<cv::Rect> rects = internal::RegionGrid(
      geometry.analysed.width, geometry.analysed.height, options.rows, options.cols);
  const double scale = geometry.analysed.width / options.reference_width_px;
  const int interior_stride =
      std::max(internal::ScaledLength(options.exterior_stride_px, scale),
               internal::ScaledLength(options.interior_stride_px, scale));
  for (size_t r = 0; r < rects.size(); ++r) {
    Region& region = detection.regions[r];
    for (const cv::Point& analysed : internal::InteriorNodePositions(rects[r], interior_stride)) {
      const cv::Point p = geometry.ToImage(static_cast<float>(analysed.x), static_cast<float>(analysed.y));
      Node node;
      node.x = p.x;
      node.y = p.y;
      node.region = static_cast<int>(r);
      node.transparent = glass.at<std::uint8_t>(p) != 0;
      node.score = scored ? probability.at<float>(p) : node.transparent ? 1.0 : 0.0;
      detection.nodes.push_back(node);
      ++region.interior_nodes;
      region.transparent_nodes += node.transparent ? 1 : 0;
    }
    // the region's share of glass pixels (in the image's own pixels), not of its nodes
    const cv::Rect rect(region.x, region.y, region.w, region.h);
    region.ratio =
        rect.area() > 0 ? static_cast<double>(cv::countNonZero(glass(rect))) / rect.area() : 0.0;
    region.highlighted = region.ratio > options.detection_ratio_threshold;
  }
  if (scored) {
    detection.probability.width = probability.cols;
    detection.probability.height = probability.rows;
    detection.probability.values.resize(probability.total());
    cv::Mat values(probability.size(), CV_32FC1, detection.probability.values.data());
    probability.copyTo(values);  // same size and type: written in place
  }
  return detection;
}

Detection DetectFromMask(const cv::Mat& mask, const Options& options) {
  return DetectFromGlassPixels(mask, cv::Mat(), options);
}

}  // namespace glassbot::detector
