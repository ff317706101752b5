// The region scan of paper section IV: the image tiled by rows x cols regions R, and the
// detection ratio that decides whether a region is highlighted.
#pragma once

#include <vector>

#include <opencv2/core.hpp>

namespace glassbot::detector::internal {

// Row-major rectangles that tile a width x height image exactly (sizes differ by at most 1 px).
std::vector<cv::Rect> RegionGrid(int width, int height, int rows, int cols);

// transparent / interior; 0 for a region without interior nodes.
double DetectionRatio(int transparent_nodes, int interior_nodes);

}  // namespace glassbot::detector::internal
