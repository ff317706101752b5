// The export and import path of the shipped segmenter: detector/models/net.onnx on its reference
// frame gives in C++ (OpenCV dnn) the probability map PyTorch gave when scripts/train-net
// exported it (saved beside the model).
#include <gtest/gtest.h>

#include <cmath>
#include <opencv2/imgcodecs.hpp>

#include "glassbot/detector/glass_detector.hpp"

namespace glassbot::detector {
namespace {

DetectorInput Image(const cv::Mat& bgr) {
  DetectorInput input;
  input.bgr = bgr;
  input.size = bgr.size();
  return input;
}

TEST(ShippedNetTest, GivesWhatPyTorchGaveAtExport) {
  const std::string stem = DefaultNetPath().substr(0, DefaultNetPath().size() - 5);
  const cv::Mat frame = cv::imread(stem + "_reference_frame.png", cv::IMREAD_COLOR);
  const cv::Mat expected = cv::imread(stem + "_reference_probability.png", cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(frame.empty()) << stem << "_reference_frame.png";
  ASSERT_EQ(expected.type(), CV_16UC1);
  ASSERT_EQ(expected.size(), frame.size());
  const Detection d = MakeDetector("net", {})->Detect(Image(frame), 1);
  ASSERT_EQ(d.probability.width, frame.cols);
  double worst = 0.0;
  for (int y = 0; y < frame.rows; ++y)
    for (int x = 0; x < frame.cols; ++x)
      worst = std::max(worst, std::abs(d.probability.At(x, y) - expected.at<std::uint16_t>(y, x) / 65535.0));
  ::testing::Test::RecordProperty("largest_difference", std::to_string(worst));
  // 1e-4, plus half a step of the 16-bit file
  EXPECT_LE(worst, 1e-4 + 0.5 / 65535) << "largest difference from PyTorch's output";
}

}  // namespace
}  // namespace glassbot::detector
