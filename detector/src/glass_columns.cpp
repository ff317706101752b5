// Each image column's lowest glass pixel, from a probability map or from the transparent nodes.
#include "glassbot/detector/glass_columns.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "glassbot/error.hpp"

namespace glassbot::detector {
namespace {

// the smallest positive gap between nodes on one row (or, failing that, one column): the
// lattice stride the detector laid its nodes on
int NodeStride(const std::vector<Node>& nodes) {
  int best = std::numeric_limits<int>::max();
  for (int pass = 0; pass < 2 && best == std::numeric_limits<int>::max(); ++pass) {
    std::vector<std::pair<int, int>> keys;  // (line, position along it)
    keys.reserve(nodes.size());
    for (const Node& n : nodes) keys.emplace_back(pass == 0 ? n.y : n.x, pass == 0 ? n.x : n.y);
    std::sort(keys.begin(), keys.end());
    for (std::size_t i = 1; i < keys.size(); ++i)
      if (keys[i].first == keys[i - 1].first && keys[i].second > keys[i - 1].second)
        best = std::min(best, keys[i].second - keys[i - 1].second);
  }
  return best == std::numeric_limits<int>::max() ? 1 : best;
}

}  // namespace

GlassColumns LowestGlass(const Detection& detection, double glass_probability) {
  GlassColumns columns;
  const ProbabilityMap& map = detection.probability;
  if (!map.empty()) {
    GLASSBOT_CHECK_MSG(map.width > 0 && map.height > 0 &&
                           map.values.size() == static_cast<std::size_t>(map.width) * map.height,
                       map.values.size() << " values for a " << map.width << "x" << map.height
                                         << " probability map");
    columns.width = map.width;
    columns.height = map.height;
    columns.lowest_row.assign(map.width, -1);
    // row by row from the top (the map is row-major): the last glass row of a column is its
    // lowest (a branch-free pass the compiler vectorises)
    const float threshold = static_cast<float>(glass_probability);
    int* lowest = columns.lowest_row.data();
    for (int y = 0; y < map.height; ++y) {
      const float* row = map.values.data() + static_cast<std::size_t>(y) * map.width;
      for (int x = 0; x < map.width; ++x) lowest[x] = row[x] >= threshold ? y : lowest[x];
    }
    return columns;
  }

  columns.width = std::max(0, detection.width);
  columns.height = std::max(0, detection.height);
  columns.lowest_row.assign(columns.width, -1);
  if (columns.width == 0 || columns.height == 0) return columns;
  // each transparent node covers its stride x stride block of the lattice
  const int stride = NodeStride(detection.nodes);
  for (const Node& node : detection.nodes) {
    if (!node.transparent) continue;
    const int x0 = std::max(0, node.x - stride / 2);
    const int x1 = std::min(columns.width, node.x - stride / 2 + stride);
    const int bottom = std::clamp(node.y - stride / 2 + stride - 1, 0, columns.height - 1);
    for (int x = x0; x < x1; ++x) columns.lowest_row[x] = std::max(columns.lowest_row[x], bottom);
  }
  return columns;
}

}  // namespace glassbot::detector
