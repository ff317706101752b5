// Evaluation of a reward model on a labelled data set: node-level and region-level precision,
// recall and F1 against the masks, in the detector's own grid and nodes; pixel IoU of the
// highlighted-region map and of a probability map; the feet the planner reads from a detection;
// a breakdown by a meta.jsonl field (e.g. the glass family); and the precision-recall curves
// over the ensemble threshold.
#pragma once

#include <cstdint>
#include <map>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/glass_columns.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/detector/reward_model.hpp"

namespace glassbot::detector {

struct Scores {
  long true_positives = 0, false_positives = 0, false_negatives = 0, true_negatives = 0;
  double Precision() const;  // 0 when nothing was predicted positive
  double Recall() const;     // 0 when nothing is positive
  double F1() const;
  // share of all items predicted positive (on glass-free images: the false-alarm rate)
  double PositiveRate() const;
  // Matthews correlation coefficient in [-1, 1]; 0 when a row or column of the table is empty.
  // Unlike F1 it is not fooled where most items are positive (highlighting all scores 0).
  double Mcc() const;
  void Add(bool predicted, bool truth);
};

// Pixels of a predicted binary map against a mask, summed over images.
struct PixelOverlap {
  long intersection_px = 0, union_px = 0;
  // |predicted and mask| / |predicted or mask|; 1 when both are empty everywhere
  double IoU() const;
  // Adds one image: `predicted` and `mask` CV_8UC1 of one size, nonzero = set.
  void Add(const cv::Mat& predicted, const cv::Mat& mask);
};

// The specular-highlight map (the first cue, as the detector computes it at its analysis size)
// against the mask: how much of it lies on glass, how often it finds the glass of an image, how
// often it fires on a glass-free one.
struct HighlightMapFigures {
  long pixels = 0, on_glass_px = 0;              // highlight pixels, and those on the mask
  int glass_images = 0, glass_images_found = 0;  // images with glass; with a highlight on it
  int free_images = 0, free_images_firing = 0;   // glass-free images; with any highlight
  double OnGlassShare() const;  // on_glass_px / pixels; 0 when the map is empty everywhere
  double FoundShare() const;    // glass_images_found / glass_images; 0 without glass images
  double FiringShare() const;   // free_images_firing / free_images; 0 without glass-free images
  // Adds one image: `highlight` and `mask` CV_8UC1 of one size, nonzero = set.
  void Add(const cv::Mat& highlight, const cv::Mat& mask);
  void Add(const HighlightMapFigures& other);
};

// The feet the local planner reads from a detection: each image column's lowest glass pixel
// (LowestGlass at probability 0.5, or the transparent nodes' blocks), against the mask's. A false
// foot lies more than 2 % of the image height below the true one or stands in a column without
// glass (an obstacle in front of the glass, or in the open); a lost foot lies more than that above
// the true one, or is missing (glass placed too far, or not at all). scripts/train-net prints the
// same two shares for every epoch. Where they are: the false feet in the columns without glass (in
// the open), and the lost feet at an object's ends, the glass columns within kEndShare of the
// image's width of either end of their run of glass columns (where a coarse map rounds the
// object's corners), apart from those inside.
struct FootFigures {
  static constexpr double kEndShare = 0.05;         // an end's width, of the image's (16 of 320)
  long columns = 0, false_feet = 0, lost_feet = 0;  // over every column of every image
  long free_columns = 0, open_feet = 0;             // columns without glass; their false feet
  long end_columns = 0, end_lost_feet = 0;          // glass columns at an end; their lost feet
  double FalseShare() const;                        // false_feet / columns; 0 without columns
  double LostShare() const;                         // lost_feet / columns; 0 without columns
  double OpenShare() const;        // open_feet / free_columns; 0 without such columns
  double EndLostShare() const;     // end_lost_feet / end_columns; 0 without such columns
  double InsideLostShare() const;  // the other glass columns' lost feet, of them; 0 without
  // Adds one image: `found` of the mask's size, `mask` CV_8UC1, nonzero = glass.
  void Add(const GlassColumns& found, const cv::Mat& mask);
  void Add(const FootFigures& other);
};

// The figures of a set of images (the whole data set or one group of it).
struct GroupResult {
  int images = 0;
  Scores nodes;    // a node is truly transparent where its mask pixel is nonzero
  Scores regions;  // a region truly holds glass when > threshold of its interior nodes are on glass
  std::vector<Scores> region_rows;  // `regions` split by grid row, 0 = top (the controller acts on
                                    // the bottom one)
  // highlighted regions (their rectangles) against the mask; `grid_oracle` is the same for the
  // regions the ground truth highlights: the best the region grid can do
  PixelOverlap highlighted, grid_oracle;
  // the pixels of the detector's own probability map (>= 0.5) against the mask, over the
  // `probability_images` images where it has one (none for crba)
  PixelOverlap probability;
  int probability_images = 0;
  FootFigures feet;
  HighlightMapFigures highlight_map;  // filled by Evaluate where EvalOptions::highlight_map
};

// One operating point of the ensemble threshold.
struct PrPoint {
  double threshold = 0.0, precision = 0.0, recall = 0.0;
};

// One image's figures, to find where the detector fails.
struct ImageResult {
  std::string name;  // the item's file stem
  Scores nodes, regions;
};

struct EvalResult : GroupResult {
  std::vector<ImageResult> per_image;  // in data-set order
  double mean_total_ms = 0.0;          // Detect time per image
  double median_total_ms = 0.0;
  std::string group_key;                      // the meta.jsonl field of `groups`
  std::map<std::string, GroupResult> groups;  // by its value; empty without DIR/meta.jsonl
  // precision and recall of nodes and of regions as the ensemble threshold sweeps (0, 1)
  // (regions re-derived from the node scores with the options' detection-ratio threshold);
  // `model_threshold` is the model's own
  std::vector<PrPoint> node_pr, region_pr;
  double model_threshold = 0.5;
};

struct EvalOptions {
  // meta.jsonl field to break the figures down by ("" = none); matched to images by its
  // `name` field, else by `index` against the image's file stem read as a number
  std::string group_key = "family";
  int pr_steps = 50;  // ensemble thresholds in the precision-recall sweep, [2, 1000]
  // also score the collective-reward detector's highlight cue (cue 1) on every image: one more
  // feature-map pass per image; of no use for another detector
  bool highlight_map = true;
  // Throws Error naming the field and its bound.
  void Validate() const;
};

// Adds one image's detection against its ground truth (DetectFromMask, same options): node and
// region scores and the pixel overlaps with `mask` (CV_8UC1, nonzero = transparent, the
// detection's size).
void Accumulate(const Detection& predicted, const Detection& truth, const cv::Mat& mask,
                GroupResult& result);

// The region scores of a guess that looks at no image: highlight every region of grid row `row`
// and no other (row < 0: every region), scored against the truth counted in `g.region_rows`.
// Glass has its favourite places (far panes stand at the top of the view), so a detector must
// beat these to show that it sees glass rather than where glass usually is.
Scores PositionGuess(const GroupResult& g, int row);

// The image of the highlighted regions' rectangles (CV_8UC1, 255 inside), the detection's size.
cv::Mat HighlightedMap(const Detection& detection);

// Precision-recall points of nodes and regions over `steps` thresholds evenly in (0, 1), from
// detections and their ground truths (node scores are the ensemble output).
void PrecisionRecallCurves(const std::vector<Detection>& predicted,
                           const std::vector<Detection>& truth, double ratio_threshold, int steps,
                           std::vector<PrPoint>& node_pr, std::vector<PrPoint>& region_pr);

// Runs `detector` on every item of the data set at DIR (image i gets seed + i; the detector is
// given the image and its mask, which only truth reads); `options` gives the ground truth's grid
// and detection ratio. Throws Error for a bad data set or a meta.jsonl line that does not parse.
EvalResult Evaluate(const std::string& dataset_dir, GlassDetector& detector, const Options& options,
                    std::uint64_t seed, const EvalOptions& eval = {});
// The same for the collective-reward detector with `model`.
EvalResult Evaluate(const std::string& dataset_dir, const RewardModel& model,
                    const Options& options, std::uint64_t seed, const EvalOptions& eval = {});

// A precision-recall plot (CV_8UC3, width x height >= 200 x 150): recall on x, precision on y,
// one line per curve with its label, and a dot at each curve's `marked` threshold.
struct PrCurve {
  std::string label;
  std::vector<PrPoint> points;
  double marked = -1.0;  // threshold to mark (the model's); < 0 = none
};
cv::Mat DrawPrCurves(const std::vector<PrCurve>& curves, int width = 640, int height = 480);

}  // namespace glassbot::detector
