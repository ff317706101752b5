// The per-frame part of the pipeline shared by detection and training: feature maps, point
// nodes, clustering and cluster fitness once per frame; then connection selection per region.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "clustering.hpp"
#include "features.hpp"
#include "glassbot/detector/options.hpp"
#include "nodes.hpp"
#include "selection.hpp"

namespace glassbot::detector::internal {

// Where a frame is analysed: at its own size, or downscaled to Options::analysis_width_px when
// it is wider. Nodes and regions of the analysis are in analysed pixels; ToImage maps a node
// back to the image pixel it stands for.
struct AnalysisGeometry {
  cv::Size image, analysed;
  bool scaled = false;  // analysed != image

  static AnalysisGeometry Of(cv::Size image, const Options& options);
  // The image pixel under the analysed point (x, y): the point itself when not scaled.
  cv::Point ToImage(float x, float y) const;
};

struct FrameAnalysis {
  AnalysisGeometry geometry;
  cv::Mat resized;  // the downscaled image when geometry.scaled
  cv::Mat halved;   // scratch of the downscaling
  FeatureMaps maps;
  std::vector<cv::Rect> regions;  // RegionGrid, row-major
  NodeSet nodes;
  Clusters clusters;
  std::vector<double> fitness;    // ClusterFitnessTable
  double features_ms = 0.0, clustering_ms = 0.0;
};

// The image the analysis works on: `bgr` itself, or its downscaled copy in frame.resized; sets
// frame.geometry. Throws Error on an empty image or one that is not CV_8UC3.
const cv::Mat& AnalysedImage(const cv::Mat& bgr, const Options& options, FrameAnalysis& frame);

// Analyses `bgr` into `frame`, reusing its buffers (a detector keeps one per thread, so a
// camera stream allocates nothing per frame). Throws Error on an empty image or one that is not
// CV_8UC3.
void AnalyseFrame(const cv::Mat& bgr, const Options& options, std::uint64_t seed,
                  FrameAnalysis& frame);
// The same into a new analysis.
FrameAnalysis AnalyseFrame(const cv::Mat& bgr, const Options& options, std::uint64_t seed);

// Seed of region r's selection engine: depends on (seed, r) only, so that how regions are
// spread over threads never changes a draw.
std::uint64_t RegionSeed(std::uint64_t seed, int region);

// The k suitably-fit connections of every interior node of one region.
struct RegionConnections {
  int k = 0;
  int begin = 0;                         // node index of the region's first interior node
  std::vector<Connection> connections;   // (node - begin) * k + j
  std::vector<int> counts;               // connections per interior node
};

void SelectRegion(const FrameAnalysis& frame, int region, const Options& options,
                  std::uint64_t seed, Selector& selector, RegionConnections& out);

}  // namespace glassbot::detector::internal
