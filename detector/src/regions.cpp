// Region grid and detection ratio (paper section IV).
#include "regions.hpp"

namespace glassbot::detector::internal {

std::vector<cv::Rect> RegionGrid(int width, int height, int rows, int cols) {
  std::vector<cv::Rect> regions;
  regions.reserve(static_cast<size_t>(rows) * cols);
  for (int r = 0; r < rows; ++r) {
    const int y0 = static_cast<int>(static_cast<long>(height) * r / rows);
    const int y1 = static_cast<int>(static_cast<long>(height) * (r + 1) / rows);
    for (int c = 0; c < cols; ++c) {
      const int x0 = static_cast<int>(static_cast<long>(width) * c / cols);
      const int x1 = static_cast<int>(static_cast<long>(width) * (c + 1) / cols);
      regions.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
  }
  return regions;
}

double DetectionRatio(int transparent_nodes, int interior_nodes) {
  return interior_nodes > 0 ? static_cast<double>(transparent_nodes) / interior_nodes : 0.0;
}

}  // namespace glassbot::detector::internal
