// Trivial baselines on the detector's node grid: all background, and a saturation threshold.
#include "glassbot/detector/baselines.hpp"

#include <array>
#include <opencv2/imgproc.hpp>

#include "glassbot/detector/dataset.hpp"
#include "glassbot/detector/detector.hpp"
#include "regions.hpp"

namespace glassbot::detector {

namespace {

// For every item: its ground truth, the HSV saturation at each of its nodes, and its mask.
template <typename Visit>
void ForEachImage(const std::string& dataset_dir, const Options& options, Visit visit) {
  for (const DatasetItem& item : ListDataset(dataset_dir)) {
    cv::Mat bgr, mask, hsv;
    ReadItem(item, bgr, mask);
    cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
    const Detection truth = DetectFromMask(mask, options);
    std::vector<int> saturation;
    for (const Node& node : truth.nodes) saturation.push_back(hsv.at<cv::Vec3b>(node.y, node.x)[1]);
    visit(truth, saturation, mask);
  }
}

// The detection the rule "transparent when saturation < threshold" makes on truth's nodes.
Detection Predict(const Detection& truth, const std::vector<int>& saturation, int threshold,
                  const Options& options) {
  Detection predicted = truth;
  for (Region& region : predicted.regions) region.transparent_nodes = 0;
  for (size_t n = 0; n < predicted.nodes.size(); ++n) {
    Node& node = predicted.nodes[n];
    node.transparent = saturation[n] < threshold;
    node.score = node.transparent ? 1.0 : 0.0;
    predicted.regions[node.region].transparent_nodes += node.transparent ? 1 : 0;
  }
  for (Region& region : predicted.regions) {
    region.ratio = internal::DetectionRatio(region.transparent_nodes, region.interior_nodes);
    region.highlighted = region.ratio > options.detection_ratio_threshold;
  }
  return predicted;
}

}  // namespace

SaturationBaseline FitSaturationBaseline(const std::vector<std::string>& dataset_dirs,
                                         const Options& options) {
  // per saturation value: transparent and background node counts; F1 of every threshold from them
  std::array<long, 256> glass{}, background{};
  for (const std::string& dir : dataset_dirs) {
    ForEachImage(dir, options, [&](const Detection& truth, const std::vector<int>& saturation, const cv::Mat&) {
      for (size_t n = 0; n < truth.nodes.size(); ++n) {
        ++(truth.nodes[n].transparent ? glass : background)[saturation[n]];
      }
    });
  }
  long positives = 0;
  for (long g : glass) positives += g;
  SaturationBaseline best;
  double best_f1 = -1.0;
  long tp = 0, fp = 0;
  for (int t = 1; t <= 256; ++t) {  // threshold t takes saturation values below t
    tp += glass[t - 1];
    fp += background[t - 1];
    const double f1 = tp > 0 ? 2.0 * tp / (2.0 * tp + fp + (positives - tp)) : 0.0;
    if (f1 > best_f1) {
      best_f1 = f1;
      best.threshold = t;
    }
  }
  return best;
}

EvalResult EvaluateSaturationBaseline(const std::string& dataset_dir, SaturationBaseline baseline,
                                      const Options& options) {
  EvalResult result;
  ForEachImage(dataset_dir, options, [&](const Detection& truth, const std::vector<int>& saturation,
                                          const cv::Mat& mask) {
    Accumulate(Predict(truth, saturation, baseline.threshold, options), truth, mask, result);
  });
  return result;
}

EvalResult EvaluateAllBackground(const std::string& dataset_dir, const Options& options) {
  return EvaluateSaturationBaseline(dataset_dir, SaturationBaseline{0}, options);
}

}  // namespace glassbot::detector
