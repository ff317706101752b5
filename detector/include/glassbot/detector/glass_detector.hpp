// The one interface every detector has (an image in, a Detection out) and the factory that makes
// a detector from its name: crba (the paper), net (the shipped segmenter), onnx:FILE (a user's
// own ONNX segmentation model), truth (a rendered frame's ground truth), none.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <string>
#include <utility>
#include <vector>

#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector {

// What a detector is given for one frame.
struct DetectorInput {
  cv::Mat bgr;    // CV_8UC3 camera image; may be empty for a detector that needs no colour
  cv::Mat truth;  // CV_8UC1 ground-truth glass mask of a rendered frame (nonzero = glass);
                  // empty for a photograph
  cv::Size size;  // the frame's size: that of bgr or truth; alone for a detector that reads
                  // neither (none), so that its region grid has the camera's geometry
};

// The buffers a detector reads, so that a caller renders only those.
struct DetectorNeeds {
  bool color = false;  // DetectorInput::bgr
  bool truth = false;  // DetectorInput::truth
};

class GlassDetector {
 public:
  virtual ~GlassDetector() = default;

  // Throws Error when the input lacks what needs() asks for, or on a wrong image type.
  // Same input and seed => same result.
  virtual Detection Detect(const DetectorInput& input, std::uint64_t seed) = 0;

  virtual DetectorNeeds needs() const = 0;
  // The name the factory made it from ("crba", "truth", ...).
  virtual const std::string& name() const = 0;
  // A node counts as transparent when its Node::score is above this (the PR sweep's marked
  // point): crba's ensemble threshold, 0.5 for a probability map.
  virtual double score_threshold() const = 0;
  // What made the model, as key/value pairs (file, hash, and for a network its metadata); empty
  // for a detector without a model file.
  virtual std::vector<std::pair<std::string, std::string>> Provenance() const { return {}; }
};

// The detectors by kind; a name is the kind's name (onnx: with its file).
enum class DetectorKind {
  kCrba,   // the collective-reward based detector (the paper)
  kNet,    // the shipped segmenter, DefaultNetPath()
  kOnnx,   // a user's ONNX segmentation model (contract: detector/models/README.md)
  kTruth,  // the ground-truth mask of a rendered frame
  kNone,   // sees nothing: every region clear (the camera ignored)
};

struct DetectorName {
  DetectorKind kind = DetectorKind::kCrba;
  std::string file;  // onnx: the model file
};
// Throws Error "detector: 'TEXT' is not one of ..." naming every choice, and for the old
// controller names (oracle, blind) saying which detector replaced them.
DetectorName ParseDetectorName(const std::string& text);
// "crba, net, onnx:FILE, truth, none": the names a user can write, for help texts.
std::string DetectorChoices();

// <source dir>/detector/models/net.onnx, compiled in: the `net` detector's model.
std::string DefaultNetPath();

// What the factory needs besides the name.
struct DetectorConfig {
  Options options;                // grid, detection ratio; crba's mode, threads, everything else
  std::string reward_model_path;  // crba's reward model; empty = DefaultModelPath()
};

// Makes the detector `name` (see ParseDetectorName). Loads and checks its model now, not on the
// first frame: a bad name, options or model file throw Error naming what is wrong.
std::unique_ptr<GlassDetector> MakeDetector(const std::string& name, const DetectorConfig& config);

// The collective-reward detector with a model in memory (one just trained); throws Error for
// invalid options.
std::unique_ptr<GlassDetector> MakeCrbaDetector(RewardModel model, const Options& options);

// A reward model given for a detector that reads none would be silently ignored: throws Error
// "FLAG: is the reward model of crba, and detector NAME reads none; drop FLAG" unless `name` is
// crba (FLAG is how the caller spells the argument: `--model`, `model=`). Throws for a bad name.
void CheckRewardModelGiven(const std::string& name, const std::string& flag);

// The file the detector `name` loads its model from ("" when it has none): what a sweep hashes
// to tell a retrained model apart. Throws Error for a bad name.
std::string DetectorModelPath(const std::string& name, const DetectorConfig& config);

// The region rule of every detector with a per-pixel map: a region is highlighted when more
// than options.detection_ratio_threshold of its pixels are glass; Region::ratio is that share.
// Nodes are laid out where the collective-reward detector has them, each transparent where its
// pixel is. `glass` is CV_8UC1 (nonzero = glass); `probability` (CV_32FC1 in [0, 1], glass's
// size, or empty) gives the node scores and Detection::probability, else nodes score 0 or 1.
// Throws Error on an empty or wrongly typed map.
Detection DetectFromGlassPixels(const cv::Mat& glass, const cv::Mat& probability,
                                const Options& options);

}  // namespace glassbot::detector
