// Reading images as `glassbot detect`, `eval` and `train` do: the header's claimed size is
// checked before OpenCV decodes anything, so a file claiming more pixels than memory holds, an
// unknown format or a broken header is one Error naming the file, never a crash or an
// exception of OpenCV's.
#include "glassbot/detector/dataset.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/image_header.hpp"

namespace glassbot::detector {
namespace {

using ::testing::HasSubstr;

class ReadImageTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("glassbot_read_image_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& bytes) const {
    const std::string path = (dir_ / name).string();
    WriteFileAtomically(path, bytes);
    return path;
  }
  std::string Encode(const std::string& ext, const cv::Mat& image) const {
    std::vector<std::uint8_t> bytes;
    EXPECT_TRUE(cv::imencode(ext, image, bytes));
    return std::string(bytes.begin(), bytes.end());
  }
  static std::string ErrorOf(const std::string& path) {
    try {
      ReadImage(path);
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
      return e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

TEST_F(ReadImageTest, EachReadFormatGivesItsSizeFromTheHeaderAndDecodes) {
  const cv::Mat image(7, 13, CV_8UC3, cv::Scalar(10, 200, 30));
  for (const std::string ext : {".png", ".jpg", ".bmp", ".ppm"}) {
    const std::string bytes = Encode(ext, image);
    const auto header = ReadImageHeader(bytes);
    ASSERT_TRUE(header) << ext;
    EXPECT_EQ(header->width, 13) << ext;
    EXPECT_EQ(header->height, 7) << ext;
    const cv::Mat read = ReadImage(Write("image" + ext, bytes));
    EXPECT_EQ(read.size(), image.size()) << ext;
    EXPECT_EQ(read.type(), CV_8UC3) << ext;
  }
  // a one-pixel-wide image is an image
  EXPECT_EQ(ReadImage(Write("thin.png", Encode(".png", cv::Mat(480, 1, CV_8UC3)))).cols, 1);
}

TEST_F(ReadImageTest, AnImageClaimingMoreThanAHundredMegapixelsIsRefusedBeforeDecoding) {
  // a real PNG whose header is edited to claim 60000 x 60000 (10.8 GB as BGR)
  std::string png = Encode(".png", cv::Mat(4, 4, CV_8UC3, cv::Scalar(1, 2, 3)));
  for (int at : {16, 20}) {
    png[at] = 0, png[at + 1] = 0, png[at + 2] = char(0xEA), png[at + 3] = 0x60;
  }
  EXPECT_THAT(ErrorOf(Write("bomb.png", png)),
              HasSubstr("bomb.png: PNG image of 60000x60000 pixels is more than the 100 megapixels"));
  // 10001 x 10000 is just over; 10000 x 10000 would be decoded
  EXPECT_THAT(std::string(ErrorOf(Write("over.bmp", [] {
                std::string bmp(54, '\0');
                bmp[0] = 'B', bmp[1] = 'M', bmp[14] = 40;
                bmp[18] = char(0x11), bmp[19] = 0x27;  // 10001
                bmp[22] = char(0x10), bmp[23] = 0x27;  // 10000
                return bmp;
              }()))),
              HasSubstr("BMP image of 10001x10000 pixels is more than"));
}

TEST_F(ReadImageTest, OtherFormatsBrokenHeadersAndCutFilesNameTheFile) {
  EXPECT_THAT(ErrorOf(Write("notes.png", "just text")),
              HasSubstr("notes.png: not an image glassbot reads (PNG, JPEG, BMP or PNM)"));
  EXPECT_THAT(ErrorOf(Write("empty.jpg", "")), HasSubstr("empty.jpg: not an image glassbot reads"));
  EXPECT_THAT(ErrorOf(Write("zero.ppm", "P6 0 5 255\n")), HasSubstr("zero.ppm: PNM header claims 0x5 pixels"));
  // a PNG cut after its header: OpenCV cannot decode it
  const std::string png = Encode(".png", cv::Mat(64, 64, CV_8UC3, cv::Scalar(9, 9, 9)));
  EXPECT_THAT(ErrorOf(Write("cut.png", png.substr(0, 40))), HasSubstr("cut.png: "));
  EXPECT_THAT(ErrorOf((dir_ / "absent.png").string()), HasSubstr("absent.png: no such image file"));
}

}  // namespace
}  // namespace glassbot::detector
