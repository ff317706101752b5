// The learned segmenter's slot: a user's ONNX model runs under its metadata contract, and a
// wrong one fails when it loads, naming what is wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>

#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "onnx_writer.hpp"

namespace glassbot::detector {
namespace {

namespace fs = std::filesystem;
namespace onnx = glassbot::testing::onnx;
using ::testing::HasSubstr;

class NetDetectorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("glassbot_net_test_" + std::to_string(getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // The model written to a file; its name for the factory.
  std::string Write(const onnx::Model& model, const std::string& file = "m.onnx") {
    WriteFileAtomically(dir_ / file, model.Serialise());
    return "onnx:" + (dir_ / file).string();
  }
  std::string LoadError(const std::string& name) {
    try {
      MakeDetector(name, {});
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
      return e.what();
    }
    return "no error";
  }

  fs::path dir_;
};

DetectorInput Image(const cv::Mat& bgr) {
  DetectorInput input;
  input.bgr = bgr;
  input.size = bgr.size();
  return input;
}

// A frame bright on the left half and dark on the right: the bright-is-glass model highlights
// the left two columns of regions.
TEST_F(NetDetectorTest, AUsersModelRunsInTheNetSlotUnderItsMetadataContract) {
  onnx::Model model = onnx::BrightIsGlass(32, 24);
  model.metadata = {{"output", "logits"}, {"data_spec", "made by hand"}};
  const std::string name = Write(model);
  const std::unique_ptr<GlassDetector> net = MakeDetector(name, {});
  EXPECT_EQ(net->name(), name);
  EXPECT_TRUE(net->needs().color);
  EXPECT_EQ(net->score_threshold(), 0.5);
  cv::Mat frame(96, 128, CV_8UC3, cv::Scalar(20, 20, 20));
  frame(cv::Rect(0, 0, 64, 96)) = cv::Scalar(240, 240, 240);
  const Detection d = net->Detect(Image(frame), 1);
  ASSERT_EQ(d.probability.width, 128);
  ASSERT_EQ(d.probability.height, 96);
  // gain 10 * (240/255 - 0.5) = 4.41: p = sigmoid(4.41); dark: sigmoid(-4.22)
  EXPECT_NEAR(d.probability.At(10, 50), 1 / (1 + std::exp(-10 * (240 / 255.0 - 0.5))), 1e-5);
  EXPECT_NEAR(d.probability.At(120, 50), 1 / (1 + std::exp(-10 * (20 / 255.0 - 0.5))), 1e-5);
  for (const Region& r : d.regions) EXPECT_EQ(r.highlighted, r.col < 2) << r.row << "," << r.col;
  EXPECT_GT(d.timing.total_ms, 0.0);
  bool spec = false;
  for (const auto& [key, value] : net->Provenance()) spec |= key == "data_spec" && value == "made by hand";
  EXPECT_TRUE(spec);

  // BGR order and a mean: a frame bright in its red channel only
  model.metadata = {{"channel_order", "BGR"}, {"mean", "0.5,0,0"}};
  cv::Mat red(24, 32, CV_8UC3, cv::Scalar(0, 0, 255));
  const Detection bgr = MakeDetector(Write(model, "bgr.onnx"), {})->Detect(Image(red), 1);
  // channels B, G, R = (0 - 0.5, 0, 1): mean 1/6, logit 10 * (1/6 - 0.5)
  EXPECT_NEAR(bgr.probability.At(3, 3), 1 / (1 + std::exp(-10 * (1 / 6.0 - 0.5))), 1e-5);
  model.metadata = {{"output", "probabilities"}};
  const Detection clamped = MakeDetector(Write(model, "p.onnx"), {})->Detect(Image(red), 1);
  EXPECT_EQ(clamped.probability.At(3, 3), 0.0f);  // logit 10 * (1/3 - 0.5) < 0, read as p: 0
}

TEST_F(NetDetectorTest, ABatchAxisOfAnySizeIsFine) {
  onnx::Model model = onnx::BrightIsGlass(32, 24);
  model.inputs = onnx::Bytes(11, onnx::ValueInfo("image", {-1, 3, 24, 32}));
  EXPECT_NO_THROW(MakeDetector(Write(model), {}));
}

TEST_F(NetDetectorTest, AWrongModelFailsWhenItLoadsNamingWhatIsWrong) {
  using namespace onnx;
  WriteFileAtomically(dir_ / "text.onnx", "this is not a model");
  EXPECT_THAT(LoadError("onnx:" + (dir_ / "missing.onnx").string()),
              HasSubstr("missing.onnx: cannot open"));
  EXPECT_THAT(LoadError("onnx:" + (dir_ / "text.onnx").string()), HasSubstr("not an ONNX model"));
  EXPECT_THAT(LoadError("onnx:"), HasSubstr("'onnx:' names no file; write onnx:FILE"));
  const auto with_input = [&](const std::vector<std::int64_t>& dims) {
    Model m = BrightIsGlass(32, 24);
    m.inputs = Bytes(11, ValueInfo("image", dims));
    return m;
  };
  EXPECT_THAT(LoadError(Write(with_input({1, 3, 24}))),
              HasSubstr("input 'image' has rank 3 (1x3x24); expected 4: 1 x 3 x H x W (NCHW)"));
  EXPECT_THAT(LoadError(Write(with_input({1, 1, 24, 32}))),
              HasSubstr("has shape 1x1x24x32; expected 1 x 3 x H x W"));
  EXPECT_THAT(LoadError(Write(with_input({1, 3, -1, -1}))),
              HasSubstr("dynamic shape 1x3x?x? and no metadata input_size"));
  Model two = BrightIsGlass(32, 24);
  two.inputs += Bytes(11, ValueInfo("depth", {1, 1, 24, 32}));
  EXPECT_THAT(LoadError(Write(two)), HasSubstr("has 2 inputs; a segmentation model takes one"));
  // OpenCV 4.6's importer crashed on a weight no initializer makes (found by fuzzing:
  // tests/data/fuzz/onnx/conv_weight_made_by_nothing.onnx); the wiring is checked first
  Model unwired = BrightIsGlass(32, 24);
  unwired.nodes = Bytes(1, onnx::Node("Conv", {"image", "w2", "bias"}, {"logits"},
                                      IntsAttribute("kernel_shape", {1, 1})));
  EXPECT_THAT(LoadError(Write(unwired)),
              HasSubstr("m.onnx: node 0 (Conv) reads 'w2', which no graph input, initializer or "
                        "earlier node makes"));
  unwired.nodes = Bytes(1, onnx::Node("Conv", {"image", "weight", "bias"}, {"other"},
                                      IntsAttribute("kernel_shape", {1, 1})));
  EXPECT_THAT(LoadError(Write(unwired)), HasSubstr("graph output 'logits' is made by no node"));
  // OpenCV 4.6's importer copied past the end of raw data shorter than its dims (found by
  // fuzzing: tests/data/fuzz/onnx/initializer_raw_data_shorter_than_dims.onnx)
  Model short_weight = BrightIsGlass(32, 24);
  short_weight.initializers = Bytes(5, FloatTensor("weight", {1, 3, 1, 1}, {1.0f, 1.0f})) +
                              Bytes(5, FloatTensor("bias", {1}, {0.0f}));
  EXPECT_THAT(LoadError(Write(short_weight)),
              HasSubstr("m.onnx: tensor 'weight' of shape 1x3x1x1 needs 12 bytes of raw data and "
                        "has 8"));
  EXPECT_THAT(LoadError(Write(Passthrough({1, 3, 24, 32}))),
              HasSubstr("output 'out' has shape 1x3x24x32; expected 1 x 1 x H x W (glass) or "
                        "1 x 2 x H x W"));
  const std::pair<std::pair<std::string, std::string>, std::string> bad_metadata[] = {
      {{"channel_order", "XYZ"}, "metadata channel_order = 'XYZ' is not RGB or BGR"},
      {{"mean", "0.5,0.5"}, "metadata mean = '0.5,0.5' is not three numbers"},
      {{"std", "1,0,1"}, "metadata std = '1,0,1' must be > 0"},
      {{"scale", "fast"}, "metadata scale = 'fast' is not a number"},
      {{"output", "softmax"}, "metadata output = 'softmax' is not logits or probabilities"},
      {{"threshold", "1.5"}, "metadata threshold = '1.5' must be in (0, 1)"},
      {{"input_size", "64x48"}, "metadata input_size = '64x48' disagrees with input 'image'"},
      {{"input_size", "64"}, "metadata input_size = '64' is not WxH"},
      {{"input_layout", "NHWC"}, "only NCHW is read"},
  };
  for (const auto& [entry, message] : bad_metadata) {
    Model m = BrightIsGlass(32, 24);
    m.metadata = {entry};
    const std::string error = LoadError(Write(m));
    EXPECT_THAT(error, HasSubstr(message)) << entry.first;
    EXPECT_THAT(error, HasSubstr("m.onnx")) << entry.first;
  }
}

}  // namespace
}  // namespace glassbot::detector
