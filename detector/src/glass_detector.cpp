// The detector factory: names to detectors, and the detectors that need no model of their own
// (the paper's behind the interface, the ground truth, none); the segmenter is net_detector.cpp.
#include "glassbot/detector/glass_detector.hpp"

#include <opencv2/imgproc.hpp>

#include "glassbot/detector/detector.hpp"
#include "glassbot/detector/reward_model.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/hash.hpp"
#include "net_detector.hpp"

namespace glassbot::detector {
namespace {

// The input's image of the type `what` needs, or Error naming the detector and the buffer.
const cv::Mat& Require(const cv::Mat& image, int type, const std::string& detector,
                       const char* what) {
  if (image.empty())
    throw Error("detector " + detector + ": needs " + what + ", and the input has none");
  if (image.type() != type)
    throw Error("detector " + detector + ": " + what + " of type " + std::to_string(image.type()) +
                " is not " + (type == CV_8UC3 ? "8-bit BGR" : "8-bit single-channel"));
  return image;
}

class CrbaDetector final : public GlassDetector {
 public:
  CrbaDetector(RewardModel model, const Options& options, std::string model_path, std::string hash)
      : model_path_(std::move(model_path)),
        hash_(std::move(hash)),
        detector_(std::move(model), options) {}

  Detection Detect(const DetectorInput& input, std::uint64_t seed) override {
    return detector_.Detect(Require(input.bgr, CV_8UC3, name_, "a colour image"), seed);
  }
  DetectorNeeds needs() const override { return {.color = true}; }
  const std::string& name() const override { return name_; }
  double score_threshold() const override { return detector_.model().ensemble.threshold; }
  std::vector<std::pair<std::string, std::string>> Provenance() const override {
    const detector::Provenance& p = detector_.model().provenance;
    return {{"model", model_path_},
            {"hash", hash_},
            {"dataset", p.dataset},
            {"seed", p.seed},
            {"command", p.command}};
  }

 private:
  std::string name_ = "crba";
  std::string model_path_, hash_;  // the model file and the FNV-1a of its text
  Detector detector_;
};

class TruthDetector final : public GlassDetector {
 public:
  explicit TruthDetector(const Options& options) : options_(options) {}

  Detection Detect(const DetectorInput& input, std::uint64_t) override {
    const cv::Mat& mask = Require(input.truth, CV_8UC1, name_,
                                  "a ground-truth mask (a rendered frame's, or a data set's)");
    cv::compare(mask, 0, glass_, cv::CMP_NE);  // any nonzero value is glass: 255
    glass_.convertTo(probability_, CV_32FC1, 1.0 / 255.0);
    return DetectFromGlassPixels(glass_, probability_, options_);
  }
  DetectorNeeds needs() const override { return {.truth = true}; }
  const std::string& name() const override { return name_; }
  double score_threshold() const override { return 0.5; }

 private:
  std::string name_ = "truth";
  Options options_;
  cv::Mat glass_, probability_;  // the mask as 0/255 and as a 0/1 probability map (reused)
};

// The camera ignored: the grid and nodes of the frame with nothing in them, so Algorithm 1
// drives to the goal and node-level figures score it like any detector.
class NoneDetector final : public GlassDetector {
 public:
  explicit NoneDetector(const Options& options) : options_(options) {}

  Detection Detect(const DetectorInput& input, std::uint64_t) override {
    const cv::Size size = !input.bgr.empty()     ? input.bgr.size()
                          : !input.truth.empty() ? input.truth.size()
                                                 : input.size;
    if (size.width <= 0 || size.height <= 0)
      throw Error("detector none: the input has no size (" + std::to_string(size.width) + " x " +
                  std::to_string(size.height) + ")");
    if (nothing_.size() != size) nothing_ = cv::Mat::zeros(size, CV_8UC1);
    return DetectFromGlassPixels(nothing_, cv::Mat(), options_);
  }
  DetectorNeeds needs() const override { return {}; }
  const std::string& name() const override { return name_; }
  double score_threshold() const override { return 0.5; }

 private:
  std::string name_ = "none";
  Options options_;
  cv::Mat nothing_;  // an all-background mask of the last frame's size
};

}  // namespace

DetectorName ParseDetectorName(const std::string& text) {
  if (text == "crba") return {DetectorKind::kCrba, ""};
  if (text == "net") return {DetectorKind::kNet, ""};
  if (text.rfind("onnx:", 0) == 0) {
    if (text.size() == 5) throw Error("detector: 'onnx:' names no file; write onnx:FILE");
    return {DetectorKind::kOnnx, text.substr(5)};
  }
  if (text == "truth") return {DetectorKind::kTruth, ""};
  if (text == "none") return {DetectorKind::kNone, ""};
  if (text == "oracle")
    throw Error("detector: 'oracle' is now called truth (the ground-truth mask); write truth");
  if (text == "blind")
    throw Error("detector: 'blind' is now called none (the camera ignored); write none");
  throw Error("detector: '" + text + "' is not one of " + DetectorChoices());
}

std::string DetectorChoices() { return "crba, net, onnx:FILE, truth, none"; }

std::string DefaultNetPath() { return std::string(GLASSBOT_DETECTOR_MODEL_DIR) + "/net.onnx"; }

void CheckRewardModelGiven(const std::string& name, const std::string& flag) {
  if (ParseDetectorName(name).kind != DetectorKind::kCrba)
    throw Error(flag + ": is the reward model of crba, and detector " + name + " reads none; drop " +
                flag);
}

std::unique_ptr<GlassDetector> MakeDetector(const std::string& name, const DetectorConfig& config) {
  const DetectorName parsed = ParseDetectorName(name);
  config.options.Validate();
  switch (parsed.kind) {
    case DetectorKind::kCrba: {
      const std::string path = DetectorModelPath(name, config);
      const std::string text = ReadFile(path);
      return std::make_unique<CrbaDetector>(RewardModel::Parse(text, path), config.options, path,
                                            Hex(Fnv1a(text)));
    }
    case DetectorKind::kNet:
    case DetectorKind::kOnnx:
      return internal::MakeNetDetector(name, DetectorModelPath(name, config), config.options);
    case DetectorKind::kTruth:
      return std::make_unique<TruthDetector>(config.options);
    case DetectorKind::kNone:
      return std::make_unique<NoneDetector>(config.options);
  }
  GLASSBOT_CHECK_MSG(false, "detector kind " << static_cast<int>(parsed.kind) << " unhandled");
}

std::unique_ptr<GlassDetector> MakeCrbaDetector(RewardModel model, const Options& options) {
  options.Validate();
  const std::string text = model.ToJson();
  return std::make_unique<CrbaDetector>(std::move(model), options, "(in memory)", Hex(Fnv1a(text)));
}

std::string DetectorModelPath(const std::string& name, const DetectorConfig& config) {
  const DetectorName parsed = ParseDetectorName(name);
  if (parsed.kind == DetectorKind::kCrba)
    return config.reward_model_path.empty() ? DefaultModelPath() : config.reward_model_path;
  if (parsed.kind == DetectorKind::kNet) return DefaultNetPath();
  return parsed.file;
}

}  // namespace glassbot::detector
