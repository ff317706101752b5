// The detector's result: the 3x4 region grid with detection ratios, the classified nodes and,
// where the detector has one, a per-pixel glass probability map.
// Plain types without OpenCV, so the controller and the simulator can use them freely.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace glassbot::detector {

// How the k suitably-fit exterior points of an interior point are found.
enum class Mode {
  kFast,    // random selection from cluster stacks with rejection sampling (paper, sec. III-B)
  kNative,  // exhaustive fitness over every exterior node, best k (paper's reference [7])
};
std::string ToString(Mode mode);
// Throws glassbot::Error naming the value when it is neither "fast" nor "native".
Mode ModeFromString(const std::string& text);

// One scanned region R of the grid (paper, sec. IV).
struct Region {
  int row = 0;  // 0 = top
  int col = 0;  // 0 = left
  int x = 0, y = 0, w = 0, h = 0;  // pixels
  int interior_nodes = 0;          // point nodes inside R
  int transparent_nodes = 0;       // of those, classified semi-transparent
  double ratio = 0.0;              // detection ratio = transparent_nodes / interior_nodes; for a
                                   // detector with a per-pixel map, its share of glass pixels
  bool highlighted = false;        // ratio > threshold (0.25 by default)
};

// One interior point node after classification.
struct Node {
  int x = 0, y = 0;        // pixels
  int region = 0;          // index into Detection::regions
  double score = 0.0;      // total collective reward I_i, the strong classifier's output
  bool transparent = false;
};

struct Timing {
  double features_ms = 0.0;
  double clustering_ms = 0.0;
  double rewards_ms = 0.0;
  double total_ms = 0.0;
};

// Per-pixel glass probability in [0, 1] at the analysed image's size, row-major. Empty for a
// detector that has none (the collective-reward detector classifies point nodes, not pixels).
struct ProbabilityMap {
  int width = 0, height = 0;
  std::vector<float> values;  // width * height entries, row-major; empty = no map

  bool empty() const { return values.empty(); }
  // Precondition: 0 <= x < width, 0 <= y < height (not checked).
  float At(int x, int y) const { return values[static_cast<std::size_t>(y) * width + x]; }
};

struct Detection {
  int width = 0, height = 0;
  int rows = 0, cols = 0;        // the region grid, rows x cols
  std::vector<Region> regions;   // row-major, rows * cols entries
  std::vector<Node> nodes;       // every interior node of every region
  ProbabilityMap probability;    // where the detector has one (see ProbabilityMap)
  Timing timing;

  const Region& At(int row, int col) const { return regions[row * cols + col]; }
  int HighlightedCount() const;
};

}  // namespace glassbot::detector
