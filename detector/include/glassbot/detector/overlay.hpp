// The paper's Fig. 5 view of a detection: highlighted regions shaded, the grid drawn.
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/detector/detection.hpp"

namespace glassbot::detector {

// Returns a copy of bgr (CV_8UC3, same size as the detection) with highlighted regions shaded
// blue, every region outlined and its detection ratio written, transparent nodes marked.
cv::Mat DrawOverlay(const cv::Mat& bgr, const Detection& detection);

}  // namespace glassbot::detector
