// Node- and region-level precision / recall / F1 of the detector over a data set, pixel IoU of the
// highlighted regions, per-group breakdown from meta.jsonl and precision-recall curves.
#include "glassbot/detector/evaluation.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgproc.hpp>

#include "analysis.hpp"
#include "glassbot/detector/dataset.hpp"
#include "glassbot/detector/detector.hpp"
#include "glassbot/error.hpp"

namespace glassbot::detector {
namespace {

// image name -> value of `key` in DIR/meta.jsonl; empty without the file
std::map<std::string, std::string> GroupsFromMeta(const std::string& dir, const std::string& key,
                                                  const std::vector<DatasetItem>& items) {
  std::map<std::string, std::string> groups;
  const std::filesystem::path path = std::filesystem::path(dir) / "meta.jsonl";
  std::ifstream in(path);
  if (key.empty() || !in) return groups;
  std::map<long, std::string> by_index;  // stems that read as numbers
  for (const DatasetItem& item : items) {
    long n = 0;
    const auto [end, ec] =
        std::from_chars(item.name.data(), item.name.data() + item.name.size(), n);
    if (ec == std::errc() && end == item.name.data() + item.name.size()) by_index[n] = item.name;
  }
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    const nlohmann::json meta = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!meta.is_object())
      throw Error(path.string() + ":" + std::to_string(number) + ": not a JSON object");
    std::string name;
    if (meta.contains("name") && meta["name"].is_string()) {
      name = meta["name"].get<std::string>();
    } else if (meta.contains("index") && meta["index"].is_number_integer()) {
      const auto it = by_index.find(meta["index"].get<long>());
      if (it != by_index.end()) name = it->second;
    }
    if (name.empty() || !meta.contains(key)) continue;
    const nlohmann::json& value = meta[key];
    groups[name] = value.is_string() ? value.get<std::string>() : value.dump();
  }
  return groups;
}

void Add(Scores& into, const Scores& one) {
  into.true_positives += one.true_positives;
  into.false_positives += one.false_positives;
  into.false_negatives += one.false_negatives;
  into.true_negatives += one.true_negatives;
}

void Add(GroupResult& into, const GroupResult& one) {
  into.images += one.images;
  Add(into.nodes, one.nodes);
  Add(into.regions, one.regions);
  if (into.region_rows.size() < one.region_rows.size())
    into.region_rows.resize(one.region_rows.size());
  for (size_t row = 0; row < one.region_rows.size(); ++row)
    Add(into.region_rows[row], one.region_rows[row]);
  for (auto [a, b] : {std::pair{&into.highlighted, &one.highlighted},
                      std::pair{&into.grid_oracle, &one.grid_oracle},
                      std::pair{&into.probability, &one.probability}}) {
    a->intersection_px += b->intersection_px;
    a->union_px += b->union_px;
  }
  into.probability_images += one.probability_images;
  into.feet.Add(one.feet);
  into.highlight_map.Add(one.highlight_map);
}

// Each column's lowest nonzero row of a CV_8UC1 map (-1 where the column has none).
std::vector<int> LowestRows(const cv::Mat& map) {
  std::vector<int> lowest(map.cols, -1);
  for (int y = 0; y < map.rows; ++y) {
    const std::uint8_t* row = map.ptr<std::uint8_t>(y);
    for (int x = 0; x < map.cols; ++x)
      if (row[x]) lowest[x] = y;
  }
  return lowest;
}

}  // namespace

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

double Scores::PositiveRate() const {
  const long all = true_positives + false_positives + false_negatives + true_negatives;
  return all > 0 ? static_cast<double>(true_positives + false_positives) / all : 0.0;
}

double Scores::Mcc() const {
  const double tp = true_positives, fp = false_positives, fn = false_negatives, tn = true_negatives;
  const double denominator = (tp + fp) * (tp + fn) * (tn + fp) * (tn + fn);
  return denominator > 0 ? (tp * tn - fp * fn) / std::sqrt(denominator) : 0.0;
}

void Scores::Add(bool predicted, bool truth) {
  if (predicted && truth) ++true_positives;
  if (predicted && !truth) ++false_positives;
  if (!predicted && truth) ++false_negatives;
  if (!predicted && !truth) ++true_negatives;
}

double PixelOverlap::IoU() const {
  return union_px > 0 ? static_cast<double>(intersection_px) / union_px : 1.0;
}

void PixelOverlap::Add(const cv::Mat& predicted, const cv::Mat& mask) {
  GLASSBOT_CHECK(predicted.size() == mask.size() && predicted.type() == CV_8UC1 &&
                 mask.type() == CV_8UC1);
  cv::Mat p = predicted != 0, m = mask != 0, both, either;
  cv::bitwise_and(p, m, both);
  cv::bitwise_or(p, m, either);
  intersection_px += cv::countNonZero(both);
  union_px += cv::countNonZero(either);
}

double FootFigures::FalseShare() const {
  return columns > 0 ? static_cast<double>(false_feet) / columns : 0.0;
}
double FootFigures::LostShare() const {
  return columns > 0 ? static_cast<double>(lost_feet) / columns : 0.0;
}
double FootFigures::OpenShare() const {
  return free_columns > 0 ? static_cast<double>(open_feet) / free_columns : 0.0;
}
double FootFigures::EndLostShare() const {
  return end_columns > 0 ? static_cast<double>(end_lost_feet) / end_columns : 0.0;
}
double FootFigures::InsideLostShare() const {
  const long inside = columns - free_columns - end_columns;
  return inside > 0 ? static_cast<double>(lost_feet - end_lost_feet) / inside : 0.0;
}

void FootFigures::Add(const GlassColumns& found, const cv::Mat& mask) {
  GLASSBOT_CHECK(mask.type() == CV_8UC1 && found.width == mask.cols && found.height == mask.rows &&
                 found.lowest_row.size() == static_cast<std::size_t>(mask.cols));
  const std::vector<int>& foot = found.lowest_row;
  const std::vector<int> truth = LowestRows(mask);
  const double tolerance = 0.02 * mask.rows;
  const int end = static_cast<int>(std::ceil(kEndShare * mask.cols));
  for (int x = 0, run_start = 0, run_end = 0; x < mask.cols; ++x) {
    const bool is_false = foot[x] >= 0 && (truth[x] < 0 || foot[x] > truth[x] + tolerance);
    const bool is_lost = truth[x] >= 0 && (foot[x] < 0 || foot[x] < truth[x] - tolerance);
    false_feet += is_false;
    lost_feet += is_lost;
    if (truth[x] < 0) {
      ++free_columns;
      open_feet += is_false;
      continue;
    }
    if (x == 0 || truth[x - 1] < 0) {  // a run of glass columns starts: find its last
      run_start = run_end = x;
      while (run_end + 1 < mask.cols && truth[run_end + 1] >= 0) ++run_end;
    }
    if (x - run_start < end || run_end - x < end) {
      ++end_columns;
      end_lost_feet += is_lost;
    }
  }
  columns += mask.cols;
}

void FootFigures::Add(const FootFigures& other) {
  columns += other.columns;
  false_feet += other.false_feet;
  lost_feet += other.lost_feet;
  free_columns += other.free_columns;
  open_feet += other.open_feet;
  end_columns += other.end_columns;
  end_lost_feet += other.end_lost_feet;
}

double HighlightMapFigures::OnGlassShare() const {
  return pixels > 0 ? static_cast<double>(on_glass_px) / pixels : 0.0;
}

double HighlightMapFigures::FoundShare() const {
  return glass_images > 0 ? static_cast<double>(glass_images_found) / glass_images : 0.0;
}

double HighlightMapFigures::FiringShare() const {
  return free_images > 0 ? static_cast<double>(free_images_firing) / free_images : 0.0;
}

void HighlightMapFigures::Add(const cv::Mat& highlight, const cv::Mat& mask) {
  GLASSBOT_CHECK(highlight.size() == mask.size() && highlight.type() == CV_8UC1 &&
                 mask.type() == CV_8UC1);
  const cv::Mat on_glass = (highlight != 0) & (mask != 0);
  const int all = cv::countNonZero(highlight), on = cv::countNonZero(on_glass);
  pixels += all;
  on_glass_px += on;
  if (cv::countNonZero(mask) > 0) {
    ++glass_images;
    glass_images_found += on > 0;
  } else {
    ++free_images;
    free_images_firing += all > 0;
  }
}

void HighlightMapFigures::Add(const HighlightMapFigures& other) {
  pixels += other.pixels;
  on_glass_px += other.on_glass_px;
  glass_images += other.glass_images;
  glass_images_found += other.glass_images_found;
  free_images += other.free_images;
  free_images_firing += other.free_images_firing;
}

void EvalOptions::Validate() const {
  if (pr_steps < 2 || pr_steps > 1000)
    throw Error("eval options: pr_steps = " + std::to_string(pr_steps) + " must be in [2, 1000]");
}

Scores PositionGuess(const GroupResult& g, int row) {
  Scores guess;
  for (size_t r = 0; r < g.region_rows.size(); ++r) {
    const Scores& truth = g.region_rows[r];
    const long glass = truth.true_positives + truth.false_negatives;
    const long free = truth.false_positives + truth.true_negatives;
    if (row < 0 || static_cast<int>(r) == row) {
      guess.true_positives += glass;
      guess.false_positives += free;
    } else {
      guess.false_negatives += glass;
      guess.true_negatives += free;
    }
  }
  return guess;
}

cv::Mat HighlightedMap(const Detection& detection) {
  cv::Mat map(detection.height, detection.width, CV_8UC1, cv::Scalar(0));
  for (const Region& r : detection.regions)
    if (r.highlighted) map(cv::Rect(r.x, r.y, r.w, r.h) & cv::Rect(0, 0, map.cols, map.rows)) = 255;
  return map;
}

void Accumulate(const Detection& predicted, const Detection& truth, const cv::Mat& mask,
                GroupResult& result) {
  GLASSBOT_CHECK(predicted.nodes.size() == truth.nodes.size());
  GLASSBOT_CHECK(predicted.regions.size() == truth.regions.size());
  for (size_t n = 0; n < predicted.nodes.size(); ++n)
    result.nodes.Add(predicted.nodes[n].transparent, truth.nodes[n].transparent);
  for (size_t r = 0; r < predicted.regions.size(); ++r) {
    const Region& region = predicted.regions[r];
    result.regions.Add(region.highlighted, truth.regions[r].highlighted);
    if (static_cast<int>(result.region_rows.size()) <= region.row)
      result.region_rows.resize(region.row + 1);
    result.region_rows[region.row].Add(region.highlighted, truth.regions[r].highlighted);
  }
  result.feet.Add(LowestGlass(predicted, 0.5), mask);
  result.highlighted.Add(HighlightedMap(predicted), mask);
  result.grid_oracle.Add(HighlightedMap(truth), mask);
  if (!predicted.probability.empty()) {
    const ProbabilityMap& p = predicted.probability;
    GLASSBOT_CHECK(p.width == mask.cols && p.height == mask.rows);
    const cv::Mat map(p.height, p.width, CV_32FC1, const_cast<float*>(p.values.data()));
    result.probability.Add(map >= 0.5f, mask);
    ++result.probability_images;
  }
  ++result.images;
}

void PrecisionRecallCurves(const std::vector<Detection>& predicted,
                           const std::vector<Detection>& truth, double ratio_threshold, int steps,
                           std::vector<PrPoint>& node_pr, std::vector<PrPoint>& region_pr) {
  GLASSBOT_CHECK(predicted.size() == truth.size() && steps >= 2);
  node_pr.clear();
  region_pr.clear();
  std::vector<int> above;  // per region of an image: nodes scoring above the threshold
  for (int s = 0; s < steps; ++s) {
    const double t = (s + 0.5) / steps;
    Scores nodes, regions;
    for (size_t i = 0; i < predicted.size(); ++i) {
      const Detection& p = predicted[i];
      const Detection& g = truth[i];
      GLASSBOT_CHECK(p.nodes.size() == g.nodes.size() && p.regions.size() == g.regions.size());
      above.assign(p.regions.size(), 0);
      for (size_t n = 0; n < p.nodes.size(); ++n) {
        const bool positive = p.nodes[n].score > t;
        nodes.Add(positive, g.nodes[n].transparent);
        above[p.nodes[n].region] += positive;
      }
      // a region is highlighted when its detection ratio exceeds the threshold, as Detect does
      for (size_t r = 0; r < p.regions.size(); ++r) {
        const int interior = p.regions[r].interior_nodes;
        const bool highlighted =
            interior > 0 && static_cast<double>(above[r]) / interior > ratio_threshold;
        regions.Add(highlighted, g.regions[r].highlighted);
      }
    }
    node_pr.push_back({t, nodes.Precision(), nodes.Recall()});
    region_pr.push_back({t, regions.Precision(), regions.Recall()});
  }
}

EvalResult Evaluate(const std::string& dataset_dir, const RewardModel& model,
                    const Options& options, std::uint64_t seed, const EvalOptions& eval) {
  const std::unique_ptr<GlassDetector> detector = MakeCrbaDetector(model, options);
  return Evaluate(dataset_dir, *detector, options, seed, eval);
}

EvalResult Evaluate(const std::string& dataset_dir, GlassDetector& detector, const Options& options,
                    std::uint64_t seed, const EvalOptions& eval) {
  eval.Validate();
  options.Validate();
  const std::vector<DatasetItem> items = ListDataset(dataset_dir);
  const std::map<std::string, std::string> group_of =
      GroupsFromMeta(dataset_dir, eval.group_key, items);
  EvalResult result;
  result.group_key = group_of.empty() ? "" : eval.group_key;
  result.model_threshold = detector.score_threshold();
  std::vector<double> times;
  std::vector<Detection> predictions, truths;
  internal::FrameAnalysis frame;  // the detector's analysed image and feature maps, again
  cv::Mat analysed_mask;
  for (size_t i = 0; i < items.size(); ++i) {
    cv::Mat bgr, mask;
    ReadItem(items[i], bgr, mask);
    Detection predicted =
        detector.Detect({.bgr = bgr, .truth = mask, .size = bgr.size()}, seed + i);
    Detection truth = DetectFromMask(mask, options);
    GroupResult one;
    Accumulate(predicted, truth, mask, one);
    if (eval.highlight_map) {
      internal::ComputeFeatureMaps(internal::AnalysedImage(bgr, options, frame), options,
                                   frame.maps);
      if (frame.geometry.scaled)
        cv::resize(mask, analysed_mask, frame.geometry.analysed, 0, 0, cv::INTER_NEAREST);
      one.highlight_map.Add(frame.maps.highlight, frame.geometry.scaled ? analysed_mask : mask);
    }
    Add(result, one);
    result.per_image.push_back({items[i].name, one.nodes, one.regions});
    if (!group_of.empty()) {
      const auto it = group_of.find(items[i].name);
      Add(result.groups[it == group_of.end() ? "(no meta)" : it->second], one);
    }
    times.push_back(predicted.timing.total_ms);
    predictions.push_back(std::move(predicted));
    truths.push_back(std::move(truth));
  }
  PrecisionRecallCurves(predictions, truths, options.detection_ratio_threshold, eval.pr_steps,
                        result.node_pr, result.region_pr);
  double sum = 0.0;
  for (double t : times) sum += t;
  result.mean_total_ms = sum / times.size();
  std::nth_element(times.begin(), times.begin() + times.size() / 2, times.end());
  result.median_total_ms = times[times.size() / 2];
  return result;
}

cv::Mat DrawPrCurves(const std::vector<PrCurve>& curves, int width, int height) {
  if (width < 200 || height < 150)
    throw Error("precision-recall plot: " + std::to_string(width) + "x" + std::to_string(height) +
                " is smaller than 200x150");
  cv::Mat plot(height, width, CV_8UC3, cv::Scalar(255, 255, 255));
  const int left = 60, right = 20, top = 20, bottom = 50;
  const cv::Rect area(left, top, width - left - right, height - top - bottom);
  const auto at = [&](double recall, double precision) {
    return cv::Point(area.x + static_cast<int>(std::lround(recall * area.width)),
                     area.y + area.height - static_cast<int>(std::lround(precision * area.height)));
  };
  // grid every 0.1, labelled every 0.2
  for (int k = 0; k <= 10; ++k) {
    const double v = k / 10.0;
    const cv::Scalar grey = k % 5 == 0 ? cv::Scalar(150, 150, 150) : cv::Scalar(225, 225, 225);
    cv::line(plot, at(v, 0), at(v, 1), grey, 1);
    cv::line(plot, at(0, v), at(1, v), grey, 1);
    if (k % 2 == 0) {
      char text[8];
      std::snprintf(text, sizeof(text), "%.1f", v);
      cv::putText(plot, text, at(v, 0) + cv::Point(-10, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
      cv::putText(plot, text, at(0, v) + cv::Point(-32, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
    }
  }
  cv::putText(plot, "recall", cv::Point(area.x + area.width / 2 - 20, height - 12),
              cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  cv::putText(plot, "precision", cv::Point(4, top - 6), cv::FONT_HERSHEY_SIMPLEX, 0.5,
              cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  static const cv::Scalar kColours[] = {{200, 80, 0},  {0, 100, 230}, {40, 160, 40},
                                        {160, 0, 160}, {0, 170, 200}, {90, 90, 90}};
  for (size_t c = 0; c < curves.size(); ++c) {
    const cv::Scalar colour = kColours[c % std::size(kColours)];
    const std::vector<PrPoint>& points = curves[c].points;
    // points where nothing is predicted have no precision; they are left out
    std::vector<cv::Point> line;
    for (const PrPoint& p : points)
      if (p.precision > 0 || p.recall > 0) line.push_back(at(p.recall, p.precision));
    if (line.size() >= 2) cv::polylines(plot, line, false, colour, 2, cv::LINE_AA);
    if (curves[c].marked >= 0 && !points.empty()) {
      const auto nearest = std::min_element(points.begin(), points.end(), [&](auto& a, auto& b) {
        return std::abs(a.threshold - curves[c].marked) < std::abs(b.threshold - curves[c].marked);
      });
      cv::circle(plot, at(nearest->recall, nearest->precision), 5, colour, cv::FILLED, cv::LINE_AA);
    }
    const cv::Point legend(area.x + area.width - 230, area.y + 20 + 20 * static_cast<int>(c));
    cv::line(plot, legend, legend + cv::Point(25, 0), colour, 2, cv::LINE_AA);
    cv::putText(plot, curves[c].label, legend + cv::Point(32, 5), cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  return plot;
}

}  // namespace glassbot::detector
