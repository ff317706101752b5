// Node- and region-level precision / recall / F1 of the detector over a data set.
#include "glassbot/detector/evaluation.hpp"

#include <algorithm>

#include "glassbot/detector/dataset.hpp"
#include "glassbot/detector/detector.hpp"
#include "glassbot/error.hpp"

namespace glassbot::detector {

double Scores::Precision() const {
  const long predicted = true_positives + false_positives;
  return predicted > 0 ? static_cast<double>(true_positives) / predicted : 0.0;
}

double Scores::Recall() const {
  const long positives = true_positives + false_negatives;
  return positives > 0 ? static_cast<double>(true_positives) / positives : 0.0;
}

double Scores::F1() const {
  const double p = Precision(), r = Recall();
  return p + r > 0.0 ? 2.0 * p * r / (p + r) : 0.0;
}

void Scores::Add(bool predicted, bool truth) {
  if (predicted && truth) ++true_positives;
  if (predicted && !truth) ++false_positives;
  if (!predicted && truth) ++false_negatives;
  if (!predicted && !truth) ++true_negatives;
}

void Accumulate(const Detection& predicted, const Detection& truth, EvalResult& result) {
  GLASSBOT_CHECK(predicted.nodes.size() == truth.nodes.size());
  GLASSBOT_CHECK(predicted.regions.size() == truth.regions.size());
  for (size_t n = 0; n < predicted.nodes.size(); ++n) {
    result.nodes.Add(predicted.nodes[n].transparent, truth.nodes[n].transparent);
  }
  for (size_t r = 0; r < predicted.regions.size(); ++r) {
    result.regions.Add(predicted.regions[r].highlighted, truth.regions[r].highlighted);
  }
  ++result.images;
}

EvalResult Evaluate(const std::string& dataset_dir, const RewardModel& model, const Options& options,
                    std::uint64_t seed) {
  const std::vector<DatasetItem> items = ListDataset(dataset_dir);
  const Detector detector(model, options);
  EvalResult result;
  std::vector<double> times;
  for (size_t i = 0; i < items.size(); ++i) {
    cv::Mat bgr, mask;
    ReadItem(items[i], bgr, mask);
    const Detection predicted = detector.Detect(bgr, seed + i);
    Accumulate(predicted, DetectFromMask(mask, options), result);
    times.push_back(predicted.timing.total_ms);
  }
  double sum = 0.0;
  for (double t : times) sum += t;
  result.mean_total_ms = sum / times.size();
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  result.median_total_ms = times[times.size() / 2];
  return result;
}

}  // namespace glassbot::detector
