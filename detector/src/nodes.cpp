// Point-node lattices and per-node feature sampling.
#include "nodes.hpp"

#include <algorithm>

namespace glassbot::detector::internal {

std::vector<int> LatticePositions(int begin, int extent, int stride) {
  std::vector<int> positions;
  for (int p = stride / 2; p < extent; p += stride) positions.push_back(begin + p);
  // a span shorter than half a stride (a thin image or region) still gets its middle node
  if (positions.empty() && extent > 0) positions.push_back(begin + extent / 2);
  return positions;
}

std::vector<cv::Point> InteriorNodePositions(const cv::Rect& region, int stride) {
  std::vector<cv::Point> points;
  for (int y : LatticePositions(region.y, region.height, stride)) {
    for (int x : LatticePositions(region.x, region.width, stride)) points.emplace_back(x, y);
  }
  return points;
}

namespace {

void SampleNode(const FeatureMaps& maps, int x, int y, int samples, PointNode& node, float* patch) {
  const PointFeatures f = SampleFeatures(maps, x, y);
  node.x = static_cast<float>(x);
  node.y = static_cast<float>(y);
  node.cr = f.cr;
  node.cb = f.cb;
  node.saturation = f.saturation;
  node.michelson = f.michelson;
  node.highlight_distance = f.highlight_distance;
  node.patch_valid = SampleNormalizedPatch(maps, x, y, samples, patch);
}

}  // namespace

NodeSet BuildNodes(const FeatureMaps& maps, const std::vector<cv::Rect>& regions,
                   const Options& options) {
  NodeSet set;
  BuildNodes(maps, regions, options, set);
  return set;
}

void BuildNodes(const FeatureMaps& maps, const std::vector<cv::Rect>& regions,
                const Options& options, NodeSet& set) {
  const int width = maps.bgr.cols, height = maps.bgr.rows;
  set.exterior_stride = ScaledLength(options.exterior_stride_px, maps.scale);
  const int interior_stride =
      std::max(set.exterior_stride, ScaledLength(options.interior_stride_px, maps.scale));
  set.grid_x = LatticePositions(0, width, set.exterior_stride);
  set.grid_y = LatticePositions(0, height, set.exterior_stride);
  set.grid_count = static_cast<int>(set.grid_x.size() * set.grid_y.size());

  std::vector<cv::Point> positions;
  positions.reserve(set.grid_count);
  set.interior_begin.clear();
  for (int y : set.grid_y) {
    for (int x : set.grid_x) positions.emplace_back(x, y);
  }
  for (const cv::Rect& region : regions) {
    set.interior_begin.push_back(static_cast<int>(positions.size()));
    for (const cv::Point& p : InteriorNodePositions(region, interior_stride)) positions.push_back(p);
  }
  set.interior_begin.push_back(static_cast<int>(positions.size()));

  set.patch_size = options.ncc_samples * options.ncc_samples;
  set.nodes.resize(positions.size());
  set.patches.resize(positions.size() * set.patch_size);
  for (size_t i = 0; i < positions.size(); ++i) {
    SampleNode(maps, positions[i].x, positions[i].y, options.ncc_samples, set.nodes[i],
               set.patches.data() + i * set.patch_size);
  }
}

}  // namespace glassbot::detector::internal
