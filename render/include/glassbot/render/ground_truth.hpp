// Views of a Frame's ground truth in the file formats users and data sets expect.
#pragma once

#include <opencv2/core.hpp>

namespace glassbot::render {

// The data-set mask: CV_8UC1, 255 where labels == kLabelTransparent, else 0.
cv::Mat TransparentMask(const cv::Mat& labels);
// Labels colour-coded for eyes (CV_8UC3 BGR): background dark grey, opaque blue, transparent cyan.
cv::Mat ColorizeLabels(const cv::Mat& labels);
// Depth (CV_32FC1 metres) as CV_16UC1 millimetres, rounded, saturated at 65535; 0 stays 0.
cv::Mat DepthToMillimetres(const cv::Mat& depth_m);

}  // namespace glassbot::render
