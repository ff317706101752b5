// Point nodes (paper III-B): a dense lattice (1 node to 10 px) that serves as the exterior points
// of every region, and a sparser lattice (1 to 20 px) of interior points per region, each with
// its feature values sampled once from the feature maps.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

#include "features.hpp"
#include "glassbot/detector/options.hpp"

namespace glassbot::detector::internal {

struct PointNode {
  float x = 0, y = 0;               // pixels
  float cr = 0, cb = 0;             // chroma, 8-bit units
  float saturation = 0;             // [0, 255]
  float michelson = 0;              // [0, 1]
  float highlight_distance = 0;     // reference px
  int cluster = 0;                  // Cr-Cb cluster index
  bool patch_valid = false;         // the NCC patch has texture
};

// Lattice coordinates along one axis of length `extent`: offset stride/2, then every stride; a
// span shorter than that offset gets one node in its middle.
std::vector<int> LatticePositions(int begin, int extent, int stride);

struct NodeSet {
  int exterior_stride = 1;
  std::vector<int> grid_x, grid_y;   // exterior lattice columns and rows, pixels
  int grid_count = 0;                // grid_x.size() * grid_y.size(); nodes[0, grid_count)
  std::vector<PointNode> nodes;      // exterior lattice (row-major), then interior per region
  std::vector<int> interior_begin;   // region r's interior nodes: [interior_begin[r], [r + 1])
  int patch_size = 0;                // floats per NCC patch
  std::vector<float> patches;        // nodes.size() * patch_size

  const float* Patch(int node) const { return patches.data() + static_cast<size_t>(node) * patch_size; }
  int GridIndex(int ix, int iy) const { return iy * static_cast<int>(grid_x.size()) + ix; }
};

// Interior node positions of one region: the interior lattice clipped to the region.
std::vector<cv::Point> InteriorNodePositions(const cv::Rect& region, int stride);

// Builds both lattices over the image of `maps` and samples every node's features into `set`,
// reusing its buffers (as ComputeFeatureMaps does).
void BuildNodes(const FeatureMaps& maps, const std::vector<cv::Rect>& regions,
                const Options& options, NodeSet& set);
// The same into a new set.
NodeSet BuildNodes(const FeatureMaps& maps, const std::vector<cv::Rect>& regions,
                   const Options& options);

}  // namespace glassbot::detector::internal
