// The segmenter: the model read and checked at load time, each frame resized to the network's
// input, normalised, run through OpenCV dnn, its output turned into a probability map at the
// frame's size and scanned with the per-pixel region rule.
#include "net_detector.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/hash.hpp"
#include "onnx_info.hpp"

namespace glassbot::detector::internal {
namespace {

// The first line of an OpenCV exception: the rest is a source location and a stack of asserts.
std::string Brief(const cv::Exception& e) {
  const std::string text = e.err.empty() ? e.what() : e.err;
  return text.substr(0, text.find('\n'));
}

float Number(const std::string& path, const std::string& key, const std::string& value) {
  char* end = nullptr;
  const float v = std::strtof(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || !std::isfinite(v))
    throw Error(path + ": metadata " + key + " = '" + value + "' is not a number");
  return v;
}

std::array<float, 3> Triple(const std::string& path, const std::string& key,
                            const std::string& value) {
  std::array<float, 3> out{};
  std::stringstream in(value);
  std::string item;
  int n = 0;
  while (std::getline(in, item, ',')) {
    if (n == 3) break;
    out[n++] = Number(path, key, item);
  }
  if (n != 3 || std::getline(in, item))
    throw Error(path + ": metadata " + key + " = '" + value + "' is not three numbers (a,b,c)");
  return out;
}

// The contract from the metadata and the input's declared shape.
NetContract ReadContract(const std::string& path, const OnnxInfo& info) {
  if (info.inputs.size() != 1)
    throw Error(path + ": has " + std::to_string(info.inputs.size()) +
                " inputs; a segmentation model takes one image (1 x 3 x H x W)");
  const OnnxTensorInfo& input = info.inputs[0];
  const std::vector<std::int64_t>& d = input.dims;
  if (!input.has_shape || d.size() != 4)
    throw Error(path + ": input '" + input.name + "' has rank " +
                (input.has_shape ? std::to_string(d.size()) + " (" + ShapeText(d) + ")"
                                 : std::string("unknown")) +
                "; expected 4: 1 x 3 x H x W (NCHW)");
  if (d[1] != 3 || (d[0] != 1 && d[0] != -1))
    throw Error(path + ": input '" + input.name + "' has shape " + ShapeText(d) +
                "; expected 1 x 3 x H x W (NCHW, three colour channels)");
  NetContract c;
  if (d[2] > 0 && d[3] > 0) c.input = cv::Size(static_cast<int>(d[3]), static_cast<int>(d[2]));
  for (const auto& [key, value] : info.metadata) {
    if (key == "input_size") {
      int w = 0, h = 0;
      char extra = 0;
      if (std::sscanf(value.c_str(), "%dx%d%c", &w, &h, &extra) != 2 || w < 8 || h < 8 ||
          w > 4096 || h > 4096)
        throw Error(path + ": metadata input_size = '" + value +
                    "' is not WxH with 8 <= W, H <= 4096");
      if (!c.input.empty() && c.input != cv::Size(w, h))
        throw Error(path + ": metadata input_size = '" + value + "' disagrees with input '" +
                    input.name + "' of shape " + ShapeText(d));
      c.input = cv::Size(w, h);
    } else if (key == "input_layout" && value != "NCHW") {
      throw Error(path + ": metadata input_layout = '" + value + "'; only NCHW is read");
    } else if (key == "channel_order") {
      if (value != "RGB" && value != "BGR")
        throw Error(path + ": metadata channel_order = '" + value + "' is not RGB or BGR");
      c.rgb = value == "RGB";
    } else if (key == "scale") {
      c.scale = Number(path, key, value);
      if (!(c.scale > 0)) throw Error(path + ": metadata scale = '" + value + "' must be > 0");
    } else if (key == "mean") {
      c.mean = Triple(path, key, value);
    } else if (key == "std") {
      c.std = Triple(path, key, value);
      for (float s : c.std)
        if (!(s > 0)) throw Error(path + ": metadata std = '" + value + "' must be > 0");
    } else if (key == "output") {
      if (value != "logits" && value != "probabilities")
        throw Error(path + ": metadata output = '" + value + "' is not logits or probabilities");
      c.logits = value == "logits";
    } else if (key == "threshold") {
      c.threshold = Number(path, key, value);
      if (!(c.threshold > 0 && c.threshold < 1))
        throw Error(path + ": metadata threshold = '" + value + "' must be in (0, 1)");
    }
  }
  if (c.input.empty())
    throw Error(path + ": input '" + input.name + "' has the dynamic shape " + ShapeText(d) +
                " and no metadata input_size (WxH) says what size to run it at");
  return c;
}

class NetDetector final : public GlassDetector {
 public:
  NetDetector(const std::string& name, const std::string& path, const Options& options)
      : name_(name), path_(path), options_(options) {
    const std::string bytes = ReadFile(path);
    const OnnxInfo info = ReadOnnxInfo(bytes, path);
    CheckOnnxWiring(info, path);
    contract_ = ReadContract(path, info);
    for (int c = 0; c < 3; ++c)
      for (int v = 0; v < 256; ++v)
        lut_[c * 256 + v] =
            (static_cast<float>(v) * contract_.scale - contract_.mean[c]) / contract_.std[c];
    metadata_ = info.metadata;
    hash_ = Hex(Fnv1a(bytes));
    try {
      net_ = cv::dnn::readNetFromONNX(bytes.data(), bytes.size());
      net_.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
      net_.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    } catch (const cv::Exception& e) {
      throw Error(path + ": OpenCV dnn cannot load it: " + Brief(e));
    }
    // one run on a blank frame: the output's shape is known before the first real frame
    const cv::Mat probe(contract_.input, CV_8UC3, cv::Scalar(128, 128, 128));
    const std::string output = info.outputs.empty() ? "" : info.outputs[0].name;
    cv::Mat out;
    try {
      out = Forward(probe);
    } catch (const cv::Exception& e) {
      throw Error(path + ": does not run on a 1x3x" + std::to_string(contract_.input.height) +
                  "x" + std::to_string(contract_.input.width) + " input: " + Brief(e));
    }
    std::vector<std::int64_t> shape;
    for (int i = 0; i < out.dims; ++i) shape.push_back(out.size[i]);
    if (out.dims != 4 || out.size[0] != 1 || (out.size[1] != 1 && out.size[1] != 2))
      throw Error(path + ": output '" + output + "' has shape " + ShapeText(shape) +
                  "; expected 1 x 1 x H x W (glass) or 1 x 2 x H x W (background, glass)");
    output_size_ = cv::Size(out.size[3], out.size[2]);
  }

  Detection Detect(const DetectorInput& input, std::uint64_t) override {
    const auto start = std::chrono::steady_clock::now();
    if (input.bgr.empty())
      throw Error("detector " + name_ + ": needs a colour image, and the input has none");
    if (input.bgr.type() != CV_8UC3)
      throw Error("detector " + name_ + ": colour image of type " +
                  std::to_string(input.bgr.type()) + " is not 8-bit BGR");
    const cv::Mat out = Forward(input.bgr);
    // the glass channel as a probability, at the network's output size, then the frame's
    const int channels = out.size[1];
    const int h = out.size[2], w = out.size[3];
    const auto plane = [&](int c) {
      return cv::Mat(h, w, CV_32FC1, const_cast<float*>(out.ptr<float>(0, c)));
    };
    cv::Mat p;
    if (contract_.logits) {
      // sigmoid of the glass logit; of two logits, softmax's glass share = sigmoid(l1 - l0)
      const cv::Mat logit = channels == 2 ? cv::Mat(plane(1) - plane(0)) : plane(0);
      cv::exp(-logit, p);
      p = 1.0f / (1.0f + p);
    } else {
      cv::min(cv::max(plane(channels - 1), 0.0f), 1.0f, p);
    }
    cv::Mat probability;
    if (p.size() == input.bgr.size())
      probability = p;
    else
      cv::resize(p, probability, input.bgr.size(), 0, 0, cv::INTER_LINEAR);
    const cv::Mat glass = probability >= contract_.threshold;
    Detection detection = DetectFromGlassPixels(glass, probability, options_);
    detection.timing.total_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    return detection;
  }

  DetectorNeeds needs() const override { return {.color = true, .truth = false}; }
  const std::string& name() const override { return name_; }
  double score_threshold() const override { return contract_.threshold; }
  std::vector<std::pair<std::string, std::string>> Provenance() const override {
    std::vector<std::pair<std::string, std::string>> out = {
        {"model", path_},
        {"hash", hash_},
        {"runs at", std::to_string(contract_.input.width) + "x" +
                        std::to_string(contract_.input.height) + " in, " +
                        std::to_string(output_size_.width) + "x" +
                        std::to_string(output_size_.height) + " out"}};
    for (const auto& entry : metadata_) out.push_back(entry);
    return out;
  }

 private:
  // The network's raw output on `bgr` (1 x C x h x w, float).
  cv::Mat Forward(const cv::Mat& bgr) {
    if (bgr.size() == contract_.input)
      resized_ = bgr;
    else
      cv::resize(bgr, resized_, contract_.input, 0, 0, cv::INTER_AREA);
    FillInput(resized_);
    net_.setInput(blob_);
    return net_.forward();
  }

  // The input blob (1 x 3 x H x W) from an 8-bit BGR image of the input's size in one pass: the
  // planes in the contract's channel order, each value scaled and normalised through a table of
  // the 256 it can take.
  void FillInput(const cv::Mat& bgr) {
    const int h = bgr.rows, w = bgr.cols;
    const int size[4] = {1, 3, h, w};
    blob_.create(4, size, CV_32F);
    for (int c = 0; c < 3; ++c) {
      const int source = contract_.rgb ? 2 - c : c;  // the BGR byte that becomes plane c
      const float* table = lut_.data() + c * 256;
      float* plane = blob_.ptr<float>(0, c);
      for (int y = 0; y < h; ++y) {
        const std::uint8_t* row = bgr.ptr<std::uint8_t>(y) + source;
        float* out = plane + static_cast<std::ptrdiff_t>(y) * w;
        for (int x = 0; x < w; ++x) out[x] = table[row[3 * x]];
      }
    }
  }

  std::string name_, path_, hash_;
  Options options_;
  NetContract contract_;
  std::vector<std::pair<std::string, std::string>> metadata_;
  cv::dnn::Net net_;
  cv::Size output_size_;
  cv::Mat resized_, blob_;  // reused frame after frame
  std::array<float, 3 * 256> lut_;  // FillInput's tables: plane c's value of byte v at c * 256 + v
};

}  // namespace

std::unique_ptr<GlassDetector> MakeNetDetector(const std::string& name, const std::string& path,
                                               const Options& options) {
  return std::make_unique<NetDetector>(name, path, options);
}

}  // namespace glassbot::detector::internal
