// Fuzz harness: a model file as `--detector onnx:FILE` loads it (the metadata contract read by our
// protobuf reader, then OpenCV dnn's importer and one run), and a model that loads detects once.
#include <opencv2/core.hpp>
#include <opencv2/core/utils/logger.hpp>

#include "fuzz_target.hpp"
#include "glassbot/detector/glass_detector.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glassbot::detector;
  // OpenCV's worker threads (TBB) make every input slower and a crash harder to read; its
  // importer logs each node it refuses, which the Error we throw already says
  static const int quiet =
      (cv::setNumThreads(0),
       cv::utils::logging::setLogLevel(cv::utils::logging::LOG_LEVEL_SILENT), 0);
  (void)quiet;
  const std::string path =
      glassbot::fuzz::WriteTempFile("model.onnx", glassbot::fuzz::AsText(data, size));
  return glassbot::fuzz::Run([&] {
    const auto detector = MakeDetector("onnx:" + path, {});
    const cv::Mat frame(30, 40, CV_8UC3, cv::Scalar(40, 160, 220));
    detector->Detect({.bgr = frame, .truth = {}, .size = frame.size()}, 1);
  });
}
