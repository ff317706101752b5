// Ground truth in file formats: the data-set mask, a colour key for eyes, millimetre depth.
#include "glassbot/render/ground_truth.hpp"

#include <opencv2/imgproc.hpp>

#include "glassbot/error.hpp"
#include "glassbot/render/renderer.hpp"

namespace glassbot::render {

cv::Mat TransparentMask(const cv::Mat& labels) {
  GLASSBOT_CHECK(labels.type() == CV_8UC1);
  cv::Mat mask;
  cv::compare(labels, cv::Scalar(kLabelTransparent), mask, cv::CMP_EQ);
  return mask;
}

cv::Mat ColorizeLabels(const cv::Mat& labels) {
  GLASSBOT_CHECK(labels.type() == CV_8UC1);
  cv::Mat lut(1, 256, CV_8UC3, cv::Scalar(255, 0, 255));  // magenta: a label that should not exist
  lut.at<cv::Vec3b>(kLabelBackground) = {60, 60, 60};
  lut.at<cv::Vec3b>(kLabelOpaque) = {200, 90, 30};
  lut.at<cv::Vec3b>(kLabelTransparent) = {255, 255, 0};
  cv::Mat labels3, colour;
  cv::cvtColor(labels, labels3, cv::COLOR_GRAY2BGR);
  cv::LUT(labels3, lut, colour);
  return colour;
}

cv::Mat DepthToMillimetres(const cv::Mat& depth_m) {
  GLASSBOT_CHECK(depth_m.type() == CV_32FC1);
  cv::Mat mm;
  depth_m.convertTo(mm, CV_16UC1, 1000.0);  // rounds and saturates
  return mm;
}

}  // namespace glassbot::render
