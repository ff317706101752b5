// Data generation from rendered scenes: samples of a scenes::DatagenSpec rendered by worker
// threads (one renderer each) into DIR/images, masks, labels, depth and meta.jsonl, resumable
// after an interruption without redoing or losing a finished image.
#pragma once

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "glassbot/scenes/datagen_spec.hpp"

namespace glassbot::sim {

struct DatagenOptions {
  int count = 1;           // images 0..count-1, [1, 10^7]
  std::uint64_t seed = 1;  // image i is a pure function of (spec, seed, i)
  int jobs = 1;            // worker threads, each with its own renderer, [1, 64]
  bool resume = false;     // continue the run in the output folder (same spec and seed)
  // zlib level of the PNGs, [0, 9], or -1: OpenCV's speed setting (SUB row filter, level 1),
  // about 3x faster than an explicit level (which tries every row filter), files ~10 % bigger
  int png_compression = -1;
  double progress_interval_s = 2.0;  // seconds between progress lines, >= 0 (0: every image)
  // Throws Error naming the field and its bound.
  void Validate() const;
};

// What a run did.
struct DatagenReport {
  int count = 0;            // images the data set holds when complete
  int already_done = 0;     // found finished (resume)
  int written = 0;          // made by this run
  std::vector<int> failed;  // indices whose sample threw (reported, not written)
  double seconds = 0.0;     // wall time of this run
  double ImagesPerSecond() const { return seconds > 0 ? written / seconds : 0.0; }
};

// The files of one image, encoded, and its meta.jsonl line (no newline).
struct DatagenFiles {
  std::vector<std::uint8_t> image, mask, labels, depth;  // PNG bytes
  std::string meta_line;
};

// Makes the files of sample `index`; each worker thread gets its own from the factory (it may
// hold a renderer). Throwing reports that sample as failed; the run goes on.
using DatagenWorker = std::function<DatagenFiles(int index)>;
using DatagenWorkerFactory = std::function<DatagenWorker()>;

// Writes samples 0..count-1 to DIR: images/NAME.png, masks/NAME.png (255 = transparent),
// labels/NAME.png (render::Label values), depth/NAME.png (16-bit mm), meta.jsonl (one line per
// image, sorted by index when the run ends) and datagen.json (the manifest: `manifest` plus seed
// and count). Each file is written atomically and each meta line whole and flushed after its
// image's files, so an interrupted run loses nothing finished; with `resume` the images whose
// meta line and files exist are kept and the rest made. Progress lines (done/count, images/s,
// ETA) and failures go to `log`. Throws Error when DIR cannot be written, when it already holds a
// data set and resume is off, or when resume finds another spec or seed there.
DatagenReport WriteDatagenDataset(const std::string& dir, const DatagenOptions& options,
                                  const std::string& manifest_json,
                                  const DatagenWorkerFactory& make_worker, std::ostream& log);

// One rendered sample in memory, before encoding: what DatagenRenderer::Render writes as files.
struct DatagenView {
  cv::Mat bgr;     // CV_8UC3, the image with the sample's sensor effects
  cv::Mat mask;    // CV_8UC1, 255 = transparent (render::TransparentMask)
  cv::Mat labels;  // CV_8UC1, render::Label per pixel
  cv::Mat depth;   // CV_32FC1, metres along the optical axis to the first surface; 0 = none
  std::string meta_line;  // the meta.jsonl line (no newline)
};

// Renders one sample and encodes its files; the meta line adds the rendered statistics to the
// sampled parameters: glass_px, opaque_px, per glass object visible_px, and `family` (the shape
// of the most visible glass object, "none" when no glass pixel is in view).
class DatagenRenderer {
 public:
  explicit DatagenRenderer(int png_compression = -1);  // as DatagenOptions::png_compression
  ~DatagenRenderer();
  DatagenRenderer(DatagenRenderer&&) noexcept;
  DatagenFiles Render(const scenes::DatagenSample& sample);
  // The same sample unencoded; its buffers are the caller's (the next call makes new ones).
  DatagenView RenderView(const scenes::DatagenSample& sample);
  // The last rendered frame's mask and image (CV_8UC1 / CV_8UC3), for tests and previews.
  const cv::Mat& last_bgr() const;
  const cv::Mat& last_mask() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// `glassbot datagen`: the spec's samples rendered by `options.jobs` threads into DIR.
DatagenReport RunDatagen(const scenes::DatagenSpec& spec, const std::string& dir,
                         const DatagenOptions& options, std::ostream& log);

}  // namespace glassbot::sim
