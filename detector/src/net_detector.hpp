// The learned segmenter behind the detector interface: an ONNX model run by OpenCV's dnn module,
// its input contract read from the model's metadata and checked when it loads.
#pragma once

#include <array>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

#include "glassbot/detector/glass_detector.hpp"

namespace glassbot::detector::internal {

// How an image becomes the network's input and its output a probability (the documented
// contract of onnx:FILE; each field from the model's metadata_props where present).
struct NetContract {
  cv::Size input;               // metadata input_size "WxH", else the model's fixed input shape
  bool rgb = true;              // channel_order: RGB (default) or BGR
  float scale = 1.0f / 255.0f;  // scale: pixel value (0..255) times this, then
  std::array<float, 3> mean{0.0f, 0.0f, 0.0f};  // mean: subtracted per channel (input order)
  std::array<float, 3> std{1.0f, 1.0f, 1.0f};   // std: divided by, per channel, > 0
  bool logits = true;           // output: logits (default; sigmoid / softmax applied) or
                                // probabilities
  float threshold = 0.5f;       // threshold: a pixel is glass at probability >= this, (0, 1)
};

// Loads the model at `path` for the detector `name` ("net" or "onnx:FILE"), checks it and runs
// it once on a blank input. Throws Error naming the file and what is wrong: missing or not ONNX,
// not one 4-D (NCHW) 3-channel input, no size to run at, a metadata value out of its range, an
// output that is not 1 x 1 x H x W or 1 x 2 x H x W, a model OpenCV cannot run.
std::unique_ptr<GlassDetector> MakeNetDetector(const std::string& name, const std::string& path,
                                               const Options& options);

}  // namespace glassbot::detector::internal
