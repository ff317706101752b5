// Fuzz harness: an image file as `glassbot detect` takes it: read (detector::ReadImage, OpenCV's
// decoders), and, up to 256 x 256 pixels, detected with the shipped model and drawn as the overlay.
#include <opencv2/imgcodecs.hpp>

#include "fuzz_target.hpp"
#include "glassbot/detector/dataset.hpp"
#include "glassbot/detector/detector.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace glassbot::detector;
  static const Detector detector(RewardModel::Load(DefaultModelPath()));
  const std::string path = glassbot::fuzz::WriteTempFile("image", glassbot::fuzz::AsText(data, size));
  return glassbot::fuzz::Run([&] {
    const cv::Mat image = ReadImage(path);
    // detection costs ~0.1 s a frame under ASan and does the same from 640 px width on: the
    // decoders, not the detector, are what large inputs exercise
    if (image.total() > 256 * 256) return;
    const Detection detection = detector.Detect(image, 1);
    std::vector<std::uint8_t> png;
    cv::imencode(".png", DrawOverlay(image, detection), png);
  });
}
