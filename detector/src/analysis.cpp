// Per-frame analysis (features, nodes, clusters) and per-region selection of connections.
#include "analysis.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "fitness.hpp"
#include "regions.hpp"

namespace glassbot::detector::internal {

namespace {

double MillisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

AnalysisGeometry AnalysisGeometry::Of(cv::Size image, const Options& options) {
  AnalysisGeometry g;
  g.image = g.analysed = image;
  if (options.analysis_width_px > 0 && image.width > options.analysis_width_px) {
    g.analysed.width = options.analysis_width_px;
    g.analysed.height = std::max(
        1, static_cast<int>(std::lround(static_cast<double>(image.height) * g.analysed.width /
                                        image.width)));
    g.scaled = true;
  }
  return g;
}

cv::Point AnalysisGeometry::ToImage(float x, float y) const {
  if (!scaled) return {static_cast<int>(x), static_cast<int>(y)};
  // pixel centre to pixel centre
  const auto map = [](float v, int from, int to) {
    const int p = static_cast<int>(std::floor((v + 0.5) * to / from));
    return std::clamp(p, 0, to - 1);
  };
  return {map(x, analysed.width, image.width), map(y, analysed.height, image.height)};
}

FrameAnalysis AnalyseFrame(const cv::Mat& bgr, const Options& options, std::uint64_t seed) {
  FrameAnalysis frame;
  AnalyseFrame(bgr, options, seed, frame);
  return frame;
}

const cv::Mat& AnalysedImage(const cv::Mat& bgr, const Options& options, FrameAnalysis& frame) {
  CheckImage(bgr);
  frame.geometry = AnalysisGeometry::Of(bgr.size(), options);
  if (frame.geometry.scaled) {
    // halve with the Gaussian pyramid while that stays above the analysed size (several times
    // cheaper than one area resize of a large photo), then average the rest down
    const cv::Mat* source = &bgr;
    while (source->cols >= 2 * frame.geometry.analysed.width &&
           source->rows >= 2 * frame.geometry.analysed.height) {
      cv::pyrDown(*source, frame.halved);
      std::swap(frame.halved, frame.resized);
      source = &frame.resized;
    }
    cv::resize(*source, frame.halved, frame.geometry.analysed, 0, 0, cv::INTER_AREA);
    std::swap(frame.halved, frame.resized);
  } else {
    frame.resized.release();
  }
  return frame.geometry.scaled ? frame.resized : bgr;
}

void AnalyseFrame(const cv::Mat& bgr, const Options& options, std::uint64_t seed,
                  FrameAnalysis& frame) {
  const auto start = std::chrono::steady_clock::now();
  const cv::Mat& analysed = AnalysedImage(bgr, options, frame);
  ComputeFeatureMaps(analysed, options, frame.maps);
  frame.regions = RegionGrid(analysed.cols, analysed.rows, options.rows, options.cols);
  BuildNodes(frame.maps, frame.regions, options, frame.nodes);
  frame.features_ms = MillisecondsSince(start);

  const auto clustering_start = std::chrono::steady_clock::now();
  frame.clusters = ClusterNodes(frame.nodes, options, seed);
  frame.fitness = ClusterFitnessTable(frame.clusters, options);
  frame.clustering_ms = MillisecondsSince(clustering_start);
}

std::uint64_t RegionSeed(std::uint64_t seed, int region) {
  return SplitMix64(SplitMix64(seed) ^ (static_cast<std::uint64_t>(region) + 1));
}

void SelectRegion(const FrameAnalysis& frame, int region, const Options& options,
                  std::uint64_t seed, Selector& selector, RegionConnections& out) {
  const int begin = frame.nodes.interior_begin[region];
  const int end = frame.nodes.interior_begin[region + 1];
  out.k = options.k;
  out.begin = begin;
  out.connections.resize(static_cast<size_t>(end - begin) * options.k);
  out.counts.assign(end - begin, 0);
  std::mt19937_64 rng(RegionSeed(seed, region));
  const cv::Rect& rect = frame.regions[region];
  for (int node = begin; node < end; ++node) {
    Connection* slots = out.connections.data() + static_cast<size_t>(node - begin) * options.k;
    out.counts[node - begin] = options.mode == Mode::kFast
                                   ? selector.SelectFast(node, rect, rng, slots)
                                   : selector.SelectNative(node, rect, slots);
  }
}

}  // namespace glassbot::detector::internal
