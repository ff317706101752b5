// Fig. 5 style overlay: highlighted regions shaded blue, the grid and the ratios drawn.
#include "glassbot/detector/overlay.hpp"

#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"

namespace glassbot::detector {

cv::Mat DrawOverlay(const cv::Mat& bgr, const Detection& detection) {
  if (bgr.empty() || bgr.type() != CV_8UC3) throw Error("overlay: image is empty or not 8-bit BGR");
  if (bgr.cols != detection.width || bgr.rows != detection.height) {
    throw Error("overlay: image is " + std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) +
                " but the detection is " + std::to_string(detection.width) + "x" +
                std::to_string(detection.height));
  }
  cv::Mat out = bgr.clone();
  cv::Mat shade = out.clone();
  for (const Region& region : detection.regions) {
    if (region.highlighted) {
      cv::rectangle(shade, cv::Rect(region.x, region.y, region.w, region.h), cv::Scalar(255, 64, 0),
                    cv::FILLED);
    }
  }
  cv::addWeighted(shade, 0.45, out, 0.55, 0.0, out);
  const double font = std::max(0.3, detection.width / 1600.0);
  const int line = std::max(1, detection.width / 640);  // lines and node dots grow with a photo
  for (const Region& region : detection.regions) {
    const cv::Rect rect(region.x, region.y, region.w, region.h);
    cv::rectangle(out, rect, region.highlighted ? cv::Scalar(255, 64, 0) : cv::Scalar(200, 200, 200),
                  line);
    char label[32];
    std::snprintf(label, sizeof(label), "%.2f", region.ratio);
    cv::putText(out, label, cv::Point(region.x + 3, region.y + static_cast<int>(14 * font / 0.4)),
                cv::FONT_HERSHEY_SIMPLEX, font, cv::Scalar(255, 255, 255), line, cv::LINE_AA);
  }
  for (const Node& node : detection.nodes) {
    if (node.transparent) cv::circle(out, cv::Point(node.x, node.y), line, cv::Scalar(0, 255, 255), cv::FILLED);
  }
  return out;
}

}  // namespace glassbot::detector
