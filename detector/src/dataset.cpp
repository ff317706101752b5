// Data-set listing and image reading, with errors that name the file.
#include "glassbot/detector/dataset.hpp"

#include <algorithm>
#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/image_header.hpp"

namespace glassbot::detector {

namespace fs = std::filesystem;

std::vector<DatasetItem> ListDataset(const std::string& dir) {
  const fs::path images = fs::path(dir) / "images";
  const fs::path masks = fs::path(dir) / "masks";
  if (!fs::is_directory(images)) throw Error(dir + ": no images/ directory (expected DIR/images and DIR/masks)");
  std::vector<DatasetItem> items;
  for (const fs::directory_entry& entry : fs::directory_iterator(images)) {
    std::string ext = entry.path().extension().string();
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    if (!entry.is_regular_file() || (ext != ".png" && ext != ".jpg" && ext != ".jpeg")) continue;
    DatasetItem item;
    item.name = entry.path().stem().string();
    item.image_path = entry.path().string();
    item.mask_path = (masks / (item.name + ".png")).string();
    if (!fs::is_regular_file(item.mask_path)) throw Error(item.mask_path + ": mask missing for " + item.image_path);
    items.push_back(item);
  }
  if (items.empty()) throw Error(images.string() + ": holds no .png or .jpg image");
  std::sort(items.begin(), items.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return items;
}

cv::Mat ReadImage(const std::string& path, int flags) {
  if (!fs::exists(path)) throw Error(path + ": no such image file");
  // the header's size is checked before OpenCV decodes (and allocates) anything
  const std::string bytes = ReadFile(path);
  const ImageHeader header = CheckImageHeader(path, bytes);
  cv::Mat image;
  try {
    image = cv::imdecode(cv::Mat(1, static_cast<int>(bytes.size()), CV_8UC1,
                                 const_cast<char*>(bytes.data())),
                         flags);
  } catch (const cv::Exception& e) {
    throw Error(path + ": cannot decode the " + header.format + " image: " + e.err);
  }
  if (image.empty()) throw Error(path + ": unreadable or empty image");
  return image;
}

void ReadItem(const DatasetItem& item, cv::Mat& bgr, cv::Mat& mask) {
  bgr = ReadImage(item.image_path);
  mask = ReadImage(item.mask_path, cv::IMREAD_GRAYSCALE);
  if (mask.size() != bgr.size()) {
    throw Error(item.mask_path + ": mask is " + std::to_string(mask.cols) + "x" +
                std::to_string(mask.rows) + " but its image is " + std::to_string(bgr.cols) + "x" +
                std::to_string(bgr.rows));
  }
}

}  // namespace glassbot::detector
