// Training: eq. (1) histograms over the detector's own connections, AUC search of the hand-set
// parameters, logistic ensemble fit and F1-best threshold on validation data.
#include "glassbot/detector/training.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>

#include "analysis.hpp"
#include "collective.hpp"
#include "ensemble.hpp"
#include "glassbot/detector/dataset.hpp"
#include "glassbot/error.hpp"
#include "rewards.hpp"

namespace glassbot::detector {

void TrainOptions::Validate() const {
  detector.Validate();
  const auto fail = [](const std::string& field, double value, const std::string& bound) {
    throw Error("train option " + field + " = " + std::to_string(value) + " violates " + bound);
  };
  if (!(validation_fraction > 0.0 && validation_fraction < 1.0)) fail("validation_fraction", validation_fraction, "(0, 1)");
  if (table_bins < 2 || table_bins > 4096) fail("table_bins", table_bins, "[2, 4096]");
  if (!(chroma_range > 0.0)) fail("chroma_range", chroma_range, "> 0");
  if (!(saturation_range > 0.0)) fail("saturation_range", saturation_range, "> 0");
  if (!(table_prior_strength >= 0.0)) fail("table_prior_strength", table_prior_strength, ">= 0");
  if (!(table_smoothing_bins >= 0.0)) fail("table_smoothing_bins", table_smoothing_bins, ">= 0");
  if (max_validation_images < 1) fail("max_validation_images", max_validation_images, ">= 1");
  if (!(threshold_beta > 0.0 && threshold_beta <= 10.0)) fail("threshold_beta", threshold_beta, "(0, 10]");
  if (boosting_rounds < 1 || boosting_rounds > 1000) fail("boosting_rounds", boosting_rounds, "[1, 1000]");
}

namespace {

using internal::Distortion;
using internal::RewardVector;

// Whether the mask marks glass under a node of the analysis (in the image's pixels).
bool MaskAt(const cv::Mat& mask, const internal::FrameAnalysis& frame, int node) {
  const internal::PointNode& n = frame.nodes.nodes[node];
  return mask.at<std::uint8_t>(frame.geometry.ToImage(n.x, n.y)) != 0;
}

// One validation interior node and its connections' distortions, kept for the search.
struct ValidationNode {
  bool transparent = false;
  int group = 0;  // image * regions + region: the region the node votes in
  std::vector<std::pair<float, Distortion>> connections;  // (weight, distortion)
};

// Runs the detector's selection on one image and hands every (interior, connection) over.
template <typename Visit>
void ForEachConnection(const cv::Mat& bgr, const Options& options, std::uint64_t seed, Visit visit) {
  const internal::FrameAnalysis frame = internal::AnalyseFrame(bgr, options, seed);
  internal::Selector selector(frame.nodes, frame.clusters, frame.fitness, options, frame.maps.scale);
  internal::RegionConnections connections;
  for (int r = 0; r < static_cast<int>(frame.regions.size()); ++r) {
    internal::SelectRegion(frame, r, options, seed, selector, connections);
    for (size_t n = 0; n < connections.counts.size(); ++n) {
      const int node = connections.begin + static_cast<int>(n);
      for (int j = 0; j < connections.counts[n]; ++j) {
        const auto& c = connections.connections[n * connections.k + j];
        visit(frame, r, node, c);
      }
    }
  }
}

double Auc(const std::vector<double>& scores, const std::vector<std::uint8_t>& labels) {
  std::vector<size_t> order(scores.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return scores[a] < scores[b]; });
  // Mann-Whitney U with midranks for ties
  double rank_sum = 0.0, positives = 0.0;
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j < order.size() && scores[order[j]] == scores[order[i]]) ++j;
    const double midrank = 0.5 * (i + j - 1) + 1.0;
    for (size_t t = i; t < j; ++t) {
      if (labels[order[t]]) {
        rank_sum += midrank;
        positives += 1.0;
      }
    }
    i = j;
  }
  const double negatives = static_cast<double>(scores.size()) - positives;
  if (positives == 0 || negatives == 0) return 0.5;
  return (rank_sum - positives * (positives + 1) / 2.0) / (positives * negatives);
}

std::vector<RewardVector> CollectiveRewards(const std::vector<ValidationNode>& nodes, const RewardModel& model) {
  std::vector<RewardVector> result;
  result.reserve(nodes.size());
  for (const ValidationNode& node : nodes) {
    internal::CollectiveRewardAccumulator collective;
    for (const auto& [weight, d] : node.connections) collective.Add(weight, internal::FeatureRewards(d, model));
    result.push_back(collective.Result());
  }
  return result;
}

double FeatureAuc(const std::vector<ValidationNode>& nodes, const std::vector<std::uint8_t>& labels,
                  const RewardModel& model, Feature feature) {
  const std::vector<RewardVector> rewards = CollectiveRewards(nodes, model);
  std::vector<double> scores;
  for (const RewardVector& r : rewards) scores.push_back(r[static_cast<int>(feature)]);
  return Auc(scores, labels);
}

// Small grid search of one feature's hand-set parameters: keep the candidate whose collective
// reward separates glass from the rest best (AUC furthest from chance, in the useful direction).
template <typename Apply, typename Candidate>
void SearchHandSet(const std::vector<ValidationNode>& nodes, const std::vector<std::uint8_t>& labels,
                   RewardModel& model, Feature feature, const std::vector<Candidate>& candidates,
                   Apply apply) {
  double best = -1.0;
  RewardModel best_model = model;
  for (const Candidate& candidate : candidates) {
    RewardModel trial = model;
    apply(trial.hand_set, candidate);
    const double auc = FeatureAuc(nodes, labels, trial, feature);
    if (auc > best) {
      best = auc;
      best_model = trial;
    }
  }
  model = best_model;
}

}  // namespace

RewardModel Train(const std::vector<std::string>& dataset_dirs, const TrainOptions& options,
                  std::uint64_t seed, TrainReport* report) {
  options.Validate();
  Options detector_options = options.detector;
  detector_options.mode = Mode::kFast;
  if (dataset_dirs.empty()) throw Error("train: no data set given");
  std::string dataset_dir;  // all of them, for messages and the provenance
  std::vector<DatasetItem> items;
  for (const std::string& dir : dataset_dirs) {
    const std::vector<DatasetItem> part = ListDataset(dir);
    items.insert(items.end(), part.begin(), part.end());
    dataset_dir += (dataset_dir.empty() ? "" : " ") + dir;
  }
  if (items.size() < 2) throw Error(dataset_dir + ": training needs at least 2 images, has " + std::to_string(items.size()));
  std::mt19937_64 rng(seed);
  std::shuffle(items.begin(), items.end(), rng);
  const size_t validation_count = std::clamp<size_t>(
      static_cast<size_t>(std::lround(options.validation_fraction * items.size())), 1, items.size() - 1);
  TrainReport local_report;
  TrainReport& out = report ? *report : local_report;
  out = TrainReport{};
  out.validation_images = static_cast<int>(validation_count);
  out.train_images = static_cast<int>(items.size() - validation_count);

  // eq. (1): histograms of the feature differences between interior points (glass or not) and
  // exterior counterparts that are background
  internal::RewardHistogram cr(0.0, options.chroma_range, options.table_bins);
  internal::RewardHistogram cb(0.0, options.chroma_range, options.table_bins);
  internal::RewardHistogram saturation(-options.saturation_range, options.saturation_range, options.table_bins);
  for (size_t i = validation_count; i < items.size(); ++i) {
    cv::Mat bgr, mask;
    ReadItem(items[i], bgr, mask);
    ForEachConnection(bgr, detector_options, seed + i, [&](const internal::FrameAnalysis& frame, int, int node, const internal::Connection& c) {
      if (MaskAt(mask, frame, c.exterior)) return;
      const bool transparent = MaskAt(mask, frame, node);
      const Distortion d = internal::ComputeDistortion(frame.nodes, node, c.exterior);
      cr.Add(d.cr, transparent, c.weight);
      cb.Add(d.cb, transparent, c.weight);
      saturation.Add(d.saturation, transparent, c.weight);
      ++out.train_connections;
    });
  }
  if (cr.TransparentTotal() == 0.0) {
    throw Error(dataset_dir + ": no interior node of the training part lies on glass (masks all zero?)");
  }
  RewardModel model;
  model.cr = cr.Table(options.table_prior_strength, options.table_smoothing_bins);
  model.cb = cb.Table(options.table_prior_strength, options.table_smoothing_bins);
  model.saturation = saturation.Table(options.table_prior_strength, options.table_smoothing_bins);

  // validation part: connections of every interior node, kept for the search and the fit
  std::vector<ValidationNode> nodes;
  const int regions_per_image = detector_options.rows * detector_options.cols;
  const size_t used = std::min<size_t>(validation_count, options.max_validation_images);
  for (size_t i = 0; i < used; ++i) {
    cv::Mat bgr, mask;
    ReadItem(items[i], bgr, mask);
    int current = -1;
    ForEachConnection(bgr, detector_options, seed + i, [&](const internal::FrameAnalysis& frame, int region, int node, const internal::Connection& c) {
      if (node != current) {
        current = node;
        nodes.emplace_back();
        nodes.back().transparent = MaskAt(mask, frame, node);
        nodes.back().group = static_cast<int>(i) * regions_per_image + region;
      }
      nodes.back().connections.emplace_back(c.weight, internal::ComputeDistortion(frame.nodes, node, c.exterior));
    });
  }
  std::vector<std::uint8_t> labels;
  for (const ValidationNode& node : nodes) labels.push_back(node.transparent ? 1 : 0);
  out.validation_nodes = static_cast<long>(nodes.size());

  if (options.search_hand_set) {
    SearchHandSet(nodes, labels, model, Feature::kHighlight, std::vector<double>{5, 10, 20, 40, 80},
                  [](HandSetParameters& h, double sigma) { h.highlight_sigma_px = sigma; });
    std::vector<std::pair<double, double>> michelson;
    for (double lowering : {0.1, 0.2, 0.3, 0.45, 0.6}) {
      for (double min_exterior : {0.02, 0.05, 0.1}) michelson.emplace_back(lowering, min_exterior);
    }
    SearchHandSet(nodes, labels, model, Feature::kIntensity, michelson,
                  [](HandSetParameters& h, const std::pair<double, double>& c) {
                    h.michelson_lowering = c.first;
                    h.michelson_min_exterior = c.second;
                  });
    std::vector<std::pair<double, double>> bands;
    for (double low : {-1.0, -0.3, 0.0, 0.3, 0.5}) {
      for (double high : {0.3, 0.6, 0.8, 0.95, 1.0}) {
        if (high > low) bands.emplace_back(low, high);
      }
    }
    SearchHandSet(nodes, labels, model, Feature::kCrossCorrelation, bands,
                  [](HandSetParameters& h, const std::pair<double, double>& c) {
                    h.ncc_low = c.first;
                    h.ncc_high = c.second;
                  });
  }

  // the strong classifier over the six weak ones, and its F1-best threshold
  const std::vector<RewardVector> rewards = CollectiveRewards(nodes, model);
  model.ensemble = options.ensemble == Ensemble::Kind::kBoosted
                       ? internal::FitBoosted(rewards, labels, options.use_cue, options.boosting_rounds)
                       : internal::FitEnsemble(rewards, labels, options.use_cue, options.nonnegative_weights);
  std::vector<double> scores;
  for (const RewardVector& r : rewards) scores.push_back(model.ensemble.Score(r));
  // the threshold that serves what the robot acts on: region-level F1 on validation data
  std::vector<int> groups;
  for (const ValidationNode& node : nodes) groups.push_back(node.group);
  model.ensemble.threshold = std::clamp(
      internal::BestRegionThreshold(scores, labels, groups, options.detector.detection_ratio_threshold,
                                    options.threshold_beta, &out.validation_region_fbeta),
      0.0, 1.0);
  long tp = 0, fp = 0, fn = 0;
  for (size_t n = 0; n < scores.size(); ++n) {
    const bool predicted = scores[n] > model.ensemble.threshold;
    tp += predicted && labels[n];
    fp += predicted && !labels[n];
    fn += !predicted && labels[n];
  }
  out.validation_node_f1 = tp > 0 ? 2.0 * tp / (2.0 * tp + fp + fn) : 0.0;
  for (int f = 0; f < kFeatureCount; ++f) {
    std::vector<double> column;
    for (const RewardVector& r : rewards) column.push_back(r[f]);
    out.auc[f] = Auc(column, labels);
  }
  model.provenance.dataset = dataset_dir;
  model.provenance.seed = std::to_string(seed);
  return model;
}

}  // namespace glassbot::detector
