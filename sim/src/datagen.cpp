// Data generation: worker threads render spec samples and write each image's files atomically;
// meta.jsonl is the record of what is finished, so a resumed run trusts it and nothing else.
#include "glassbot/sim/datagen.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <ostream>
#include <sstream>
#include <thread>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/hash.hpp"
#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"

namespace glassbot::sim {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

constexpr const char* kSubdirs[] = {"images", "masks", "labels", "depth"};
constexpr const char* kDatagenMetaFile = "meta.jsonl";
constexpr const char* kManifestFile = "datagen.json";

std::string ImageName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", index);
  return name;
}

std::string_view Bytes(const std::vector<std::uint8_t>& v) {
  return {reinterpret_cast<const char*>(v.data()), v.size()};
}

// The finished images of an earlier run: meta lines that parse and whose four files exist.
// A line cut short by an interruption (no newline) is not finished.
std::map<int, std::string> FinishedImages(const fs::path& dir) {
  std::map<int, std::string> done;
  std::error_code ec;
  if (!fs::exists(dir / kDatagenMetaFile, ec)) return done;
  const std::string text = ReadFile(dir / kDatagenMetaFile);
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    const nlohmann::json meta = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!meta.is_object() || !meta.contains("index") || !meta["index"].is_number_integer())
      continue;
    const int index = meta["index"].get<int>();
    const std::string name = ImageName(index);
    const bool files = std::all_of(std::begin(kSubdirs), std::end(kSubdirs), [&](const char* sub) {
      return fs::is_regular_file(dir / sub / name, ec);
    });
    if (files) done[index] = line;
  }
  return done;
}

void WriteMeta(const fs::path& dir, const std::map<int, std::string>& lines) {
  std::string text;
  for (const auto& [index, line] : lines) text += line + "\n";
  WriteFileAtomically(dir / kDatagenMetaFile, text);
}

std::string FormatSeconds(double s) {
  std::ostringstream out;
  out.precision(s < 10 ? 2 : 0);
  out << std::fixed << s << " s";
  return out.str();
}

}  // namespace

void DatagenOptions::Validate() const {
  const auto fail = [](const std::string& what) { throw Error("datagen options: " + what); };
  if (count < 1 || count > 10'000'000)
    fail("count = " + std::to_string(count) + " must be in [1, 10000000]");
  if (jobs < 1 || jobs > 64) fail("jobs = " + std::to_string(jobs) + " must be in [1, 64]");
  if (png_compression < -1 || png_compression > 9)
    fail("png_compression = " + std::to_string(png_compression) + " must be -1 or in [0, 9]");
  if (!(progress_interval_s >= 0.0))
    fail("progress_interval_s = " + std::to_string(progress_interval_s) + " must be >= 0");
}

DatagenReport WriteDatagenDataset(const std::string& dir_name, const DatagenOptions& options,
                                  const std::string& manifest_json,
                                  const DatagenWorkerFactory& make_worker, std::ostream& log) {
  options.Validate();
  const fs::path dir(dir_name);
  std::error_code ec;
  for (const char* sub : kSubdirs) {
    fs::create_directories(dir / sub, ec);
    if (ec) throw Error(dir_name + ": cannot create directory '" + sub + "': " + ec.message());
  }

  // the manifest says which spec and seed made the folder; a resumed run must match it
  nlohmann::json manifest = nlohmann::json::parse(manifest_json);
  manifest["seed"] = options.seed;
  const bool existing =
      fs::exists(dir / kDatagenMetaFile, ec) || fs::exists(dir / kManifestFile, ec);
  if (existing && !options.resume)
    throw Error(dir_name + ": already holds a data set (" + kDatagenMetaFile + " or " +
                kManifestFile + "); pass --resume to continue it, or choose another --out");
  if (options.resume && fs::exists(dir / kDatagenMetaFile, ec) &&
      !fs::exists(dir / kManifestFile, ec))
    throw Error(dir_name + ": has a " + kDatagenMetaFile + " but no " + kManifestFile +
                ": not a glassbot datagen folder, so there is nothing to resume");
  if (options.resume && fs::exists(dir / kManifestFile, ec)) {
    nlohmann::json before =
        nlohmann::json::parse(ReadFile(dir / kManifestFile), nullptr, /*allow_exceptions=*/false);
    if (!before.is_object())
      throw Error((dir / kManifestFile).string() + ": not a datagen manifest (unparsable)");
    for (const char* key : {"spec_hash", "seed"})
      if (before.value(key, nlohmann::json()) != manifest.value(key, nlohmann::json()))
        throw Error(dir_name + ": was made by another spec or seed (" + key + " " +
                    before.value(key, nlohmann::json()).dump() + ", now " +
                    manifest.value(key, nlohmann::json()).dump() +
                    "); resume with the same spec and --seed, or choose another --out");
  }
  std::map<int, std::string> finished;
  if (options.resume) finished = FinishedImages(dir);
  // leftovers of an interrupted write; the meta file is rewritten with whole lines only
  for (const char* sub : kSubdirs)
    for (const auto& entry : fs::directory_iterator(dir / sub, ec))
      if (entry.path().extension() == ".tmp") fs::remove(entry.path(), ec);
  WriteMeta(dir, finished);
  manifest["count"] = options.count;
  WriteFileAtomically(dir / kManifestFile, manifest.dump(2) + "\n");

  DatagenReport report;
  report.count = options.count;
  std::vector<int> todo;
  for (int i = 0; i < options.count; ++i) {
    if (finished.count(i))
      ++report.already_done;
    else
      todo.push_back(i);
  }
  if (report.already_done > 0)
    log << "datagen: resuming, " << report.already_done << " of " << options.count
        << " images already finished\n";

  std::FILE* meta = std::fopen((dir / kDatagenMetaFile).c_str(), "ab");
  if (meta == nullptr)
    throw Error((dir / kDatagenMetaFile).string() + ": cannot open for appending");
  std::mutex mutex;  // guards meta, log, report
  std::atomic<std::size_t> next{0};
  std::exception_ptr setup_error;
  const Clock::time_point t0 = Clock::now();
  Clock::time_point last_progress = t0;
  const auto progress = [&](bool force) {
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - t0).count();
    if (!force &&
        std::chrono::duration<double>(now - last_progress).count() < options.progress_interval_s)
      return;
    last_progress = now;
    const int done = report.already_done + report.written;
    const double rate = elapsed > 0 ? report.written / elapsed : 0.0;
    const int left =
        static_cast<int>(todo.size()) - report.written - static_cast<int>(report.failed.size());
    log << "datagen: " << done << "/" << options.count << " images (" << 100 * done / options.count
        << "%), " << static_cast<int>(rate * 10) / 10.0 << " images/s, ETA "
        << (rate > 0 ? FormatSeconds(left / rate) : std::string("?")) << "\n";
    log.flush();
  };

  const auto work = [&] {
    DatagenWorker worker;
    try {
      worker = make_worker();
    } catch (...) {
      std::lock_guard lock(mutex);
      if (!setup_error) setup_error = std::current_exception();
      return;
    }
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      const int index = todo[k];
      try {
        const DatagenFiles files = worker(index);
        const std::string name = ImageName(index);
        // the image last among the files, the meta line after all of them
        WriteFileAtomically(dir / "depth" / name, Bytes(files.depth));
        WriteFileAtomically(dir / "labels" / name, Bytes(files.labels));
        WriteFileAtomically(dir / "masks" / name, Bytes(files.mask));
        WriteFileAtomically(dir / "images" / name, Bytes(files.image));
        std::lock_guard lock(mutex);
        const std::string line = files.meta_line + "\n";
        if (std::fwrite(line.data(), 1, line.size(), meta) != line.size() || std::fflush(meta) != 0)
          throw Error((dir / kDatagenMetaFile).string() + ": write failed");
        ++report.written;
        progress(false);
      } catch (const std::exception& e) {
        std::lock_guard lock(mutex);
        report.failed.push_back(index);
        log << "datagen: sample " << index << " failed: " << e.what() << "\n";
      }
    }
  };
  const int threads = std::max(1, std::min<int>(options.jobs, static_cast<int>(todo.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  std::fclose(meta);
  report.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (setup_error && report.written == 0 && !todo.empty()) std::rethrow_exception(setup_error);

  // one line per image in index order: the same file whether or not the run was interrupted
  WriteMeta(dir, FinishedImages(dir));
  std::sort(report.failed.begin(), report.failed.end());
  if (!todo.empty()) progress(true);
  return report;
}

struct DatagenRenderer::Impl {
  int png_compression = -1;
  std::unique_ptr<scenes::Scene> scene;  // the scene the renderer draws
  std::unique_ptr<render::Renderer> renderer;
  cv::Mat bgr, mask;
};

DatagenRenderer::DatagenRenderer(int png_compression) : impl_(std::make_unique<Impl>()) {
  impl_->png_compression = png_compression;
}
DatagenRenderer::~DatagenRenderer() = default;
DatagenRenderer::DatagenRenderer(DatagenRenderer&&) noexcept = default;
const cv::Mat& DatagenRenderer::last_bgr() const { return impl_->bgr; }
const cv::Mat& DatagenRenderer::last_mask() const { return impl_->mask; }

DatagenView DatagenRenderer::RenderView(const scenes::DatagenSample& sample) {
  Impl& r = *impl_;
  render::Options options;
  options.bake_lights = false;  // one program per light layout, not per image
  options.noise_sigma = sample.sensor.noise_sigma;
  options.blur_sigma_px = sample.sensor.blur_sigma_px;
  options.vignetting = sample.sensor.vignetting;
  options.jpeg_quality = sample.sensor.jpeg_quality;
  // the renderer keeps a reference: the new scene replaces the old one only after SetScene
  auto scene = std::make_unique<scenes::Scene>(sample.scene);
  if (!r.renderer)
    r.renderer = std::make_unique<render::Renderer>(*scene, options);
  else
    r.renderer->SetScene(*scene, options);
  r.scene = std::move(scene);
  const render::CameraModel camera =
      render::CameraModel::FromFov(sample.width, sample.height, sample.hfov_deg);
  r.renderer->Render(camera, sample.X_WC, {}, sample.noise_seed);
  const render::Frame frame = r.renderer->ReleaseFrame();
  r.bgr = frame.bgr;
  r.mask = render::TransparentMask(frame.labels);

  // rendered statistics: pixels per glass object, opaque pixels
  std::map<int, int> visible;  // object index -> transparent pixels it is front-most on
  int glass_px = 0, opaque_px = 0;
  for (int y = 0; y < frame.labels.rows; ++y) {
    const std::uint8_t* label = frame.labels.ptr<std::uint8_t>(y);
    const std::uint16_t* instance = frame.instance.ptr<std::uint16_t>(y);
    for (int x = 0; x < frame.labels.cols; ++x) {
      if (label[x] == render::kLabelTransparent) {
        ++glass_px;
        ++visible[instance[x] - 1];
      } else if (label[x] == render::kLabelOpaque) {
        ++opaque_px;
      }
    }
  }
  nlohmann::json meta = nlohmann::json::parse(sample.meta_json);
  std::string family = "none";
  int best = 0;
  for (std::size_t g = 0; g < sample.glass_objects.size(); ++g) {
    const auto it = visible.find(sample.glass_objects[g]);
    const int px = it == visible.end() ? 0 : it->second;
    meta["glass"][g]["visible_px"] = px;
    if (px > best) best = px, family = scenes::ToString(sample.glass_shapes[g]);
  }
  meta["family"] = family;
  meta["glass_px"] = glass_px;
  meta["opaque_px"] = opaque_px;

  return {r.bgr, r.mask, frame.labels, frame.depth, meta.dump()};
}

DatagenFiles DatagenRenderer::Render(const scenes::DatagenSample& sample) {
  const DatagenView view = RenderView(sample);
  DatagenFiles files;
  // without a level OpenCV encodes for speed (the SUB filter, zlib level 1): about three times
  // faster than any explicit level, which also tries every row filter
  std::vector<int> png;
  if (impl_->png_compression >= 0) png = {cv::IMWRITE_PNG_COMPRESSION, impl_->png_compression};
  if (!cv::imencode(".png", view.bgr, files.image, png) ||
      !cv::imencode(".png", view.mask, files.mask, png) ||
      !cv::imencode(".png", view.labels, files.labels, png) ||
      !cv::imencode(".png", render::DepthToMillimetres(view.depth), files.depth, png))
    throw Error("datagen: PNG encoding failed", Error::Kind::kInternal);
  files.meta_line = view.meta_line;
  return files;
}

DatagenReport RunDatagen(const scenes::DatagenSpec& spec, const std::string& dir,
                         const DatagenOptions& options, std::ostream& log) {
  const nlohmann::json manifest = {{"spec", spec.source}, {"spec_hash", Hex(spec.text_hash)}};
  const std::uint64_t seed = options.seed;
  const int png_compression = options.png_compression;
  const DatagenWorkerFactory factory = [&spec, seed, png_compression]() -> DatagenWorker {
    auto renderer = std::make_shared<DatagenRenderer>(png_compression);
    return [&spec, seed, renderer](int index) {
      return renderer->Render(scenes::SampleDatagen(spec, seed, index));
    };
  };
  return WriteDatagenDataset(dir, options, manifest.dump(), factory, log);
}

}  // namespace glassbot::sim
