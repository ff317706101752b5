// Labelled image sets: DIR/images/NAME.{png,jpg,jpeg} with DIR/masks/NAME.png (8-bit, nonzero =
// transparent), any image size; and reading single images for the command line.
#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

namespace glassbot::detector {

struct DatasetItem {
  std::string name;        // file stem, shared by image and mask
  std::string image_path;
  std::string mask_path;
};

// The items of a data set, sorted by name. Throws Error naming the path when DIR/images is
// missing or holds no image, or when an image has no mask.
std::vector<DatasetItem> ListDataset(const std::string& dir);

// Reads a PNG, JPEG, BMP or PNM image as 8-bit BGR (or as `flags` say, e.g.
// cv::IMREAD_GRAYSCALE). Throws Error naming the path when it is missing, of another format,
// claims more than kMaxImagePixels (glassbot/image_header.hpp; checked before decoding), or
// cannot be decoded.
cv::Mat ReadImage(const std::string& path, int flags = cv::IMREAD_COLOR);

// Reads an item's image and mask (as CV_8UC1). Throws Error naming the file when either is
// unreadable or their sizes differ.
void ReadItem(const DatasetItem& item, cv::Mat& bgr, cv::Mat& mask);

}  // namespace glassbot::detector
