// The sweep runner: worker threads with one EpisodeRunner each, append-only episodes.jsonl
// (one write per line), resume, shards, progress; and merging shard directories.
#include "glassbot/sim/sweep_run.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/hash.hpp"
#include "glassbot/named_fields.hpp"
#include "summary_json.hpp"
#include "sweep_files.hpp"

namespace glassbot::sim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

constexpr const char* kEpisodesFile = "episodes.jsonl";
constexpr const char* kSweepMetaFile = "sweep.json";

// The head of every line: who the episode is and what was sampled.
json EpisodeHead(const SweepEpisode& episode, const Sweep& sweep) {
  json params = json::object();
  for (const ParameterValue& p : episode.parameters)
    params[p.name] = p.label.empty() ? json(p.number) : json(p.label);
  return {{"id", episode.id},
          {"sample", episode.sample},
          {"scene", sweep.base.name},
          {"detector", episode.agent.detector},
          {"controller", episode.agent.controller},
          {"seed", episode.seed},
          {"params", params},
          {"glass_in_path", episode.glass_in_path}};
}

std::string EpisodeRecord(const SweepEpisode& episode, const Sweep& sweep,
                          const EpisodeSummary& summary) {
  json line = EpisodeHead(episode, sweep);
  const json fields = internal::SummaryJson(summary);
  for (const auto& [key, value] : fields.items())
    if (!line.contains(key)) line[key] = value;
  return line.dump() + "\n";
}

std::string ErrorRecord(const SweepEpisode& episode, const Sweep& sweep,
                        const std::string& message) {
  json line = EpisodeHead(episode, sweep);
  line["outcome"] = "error";
  line["message"] = message;
  return line.dump() + "\n";
}

// Appends whole lines with one write(2) each to an O_APPEND descriptor: no user-space buffer
// that a kill could lose, and lines of concurrent writers never interleave.
class AppendFile {
 public:
  explicit AppendFile(const std::string& path) : path_(path) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(path + ": cannot open for appending: " + std::strerror(errno));
  }
  ~AppendFile() { ::close(fd_); }
  AppendFile(const AppendFile&) = delete;
  AppendFile& operator=(const AppendFile&) = delete;

  // A line that cannot be written whole (a full disk, a file-size limit, a folder turned
  // read-only) is cut off again, so the file keeps only whole lines; the Error names the cause.
  void Append(const std::string& line) {
    const off_t before = ::lseek(fd_, 0, SEEK_END);
    std::size_t done = 0;
    while (done < line.size()) {
      const ssize_t n = ::write(fd_, line.data() + done, line.size() - done);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        const int cause = n < 0 ? errno : ENOSPC;
        if (done > 0 && before >= 0 && ::ftruncate(fd_, before) != 0) {
          throw Error(path_ + ": cannot append an episode: " + std::strerror(cause) +
                      "; its partial line is left at the end (--resume drops it)");
        }
        throw Error(path_ + ": cannot append an episode: " + std::strerror(cause) +
                    "; the file holds the episodes finished before (--resume continues)");
      }
      done += static_cast<std::size_t>(n);
    }
  }

 private:
  std::string path_;
  int fd_ = -1;
};

std::string Duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buffer[32];
  if (s >= 3600)
    std::snprintf(buffer, sizeof buffer, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  else
    std::snprintf(buffer, sizeof buffer, "%ldm%02lds", s / 60, s % 60);
  return buffer;
}

// Progress on stderr: a redrawn bar on a terminal, a plain line per 10 % (or per minute)
// otherwise, so logs of batch jobs stay readable.
class Progress {
 public:
  Progress(int total, bool enabled)
      : total_(total),
        enabled_(enabled && total > 0),
        tty_(::isatty(STDERR_FILENO) != 0),
        start_(Clock::now()),
        last_(start_) {}

  void Update(int done, int errors) {
    if (!enabled_) return;
    const Clock::time_point now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool finished = done == total_;
    const int decile = 10 * done / total_;
    if (tty_ ? (since < 0.2 && !finished) : (decile == decile_ && since < 60 && !finished)) return;
    last_ = now;
    decile_ = decile;
    const double rate = elapsed > 0 ? done / elapsed : 0.0;
    const std::string eta = rate > 0 ? Duration((total_ - done) / rate) : "?";
    char text[160];
    if (tty_) {
      constexpr int kWidth = 30;
      const int filled = kWidth * done / total_;
      std::snprintf(text, sizeof text,
                    "\rsweep [%s%s] %d/%d %3d%%  %.2f ep/s  ETA %s  %d error(s) ",
                    std::string(filled, '#').c_str(), std::string(kWidth - filled, '.').c_str(),
                    done, total_, 100 * done / total_, rate, eta.c_str(), errors);
      std::fputs(text, stderr);
      if (finished) std::fputc('\n', stderr);
    } else {
      std::snprintf(text, sizeof text,
                    "sweep: %d/%d episodes (%d%%), %.2f/s, ETA %s, %d error(s)\n", done, total_,
                    100 * done / total_, rate, eta.c_str(), errors);
      std::fputs(text, stderr);
    }
    std::fflush(stderr);
  }

 private:
  int total_;
  bool enabled_, tty_;
  Clock::time_point start_, last_;
  int decile_ = 0;
};

void CreateDirectory(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory: " + ec.message());
}

}  // namespace

namespace internal {

// The model files the sweep's detectors load: per detector with one, its path and the FNV-1a of
// its text, so that a sweep is not resumed or merged across a retrain. Null when no detector has
// a model; no hash when the file cannot be read (those episodes then fail and are recorded as
// errors).
json ModelIdentity(const Sweep& sweep) {
  detector::DetectorConfig config;
  config.reward_model_path = sweep.episode.model_path;
  json models = json::object();
  for (const std::string& name : sweep.detectors) {
    const std::string path = detector::DetectorModelPath(name, config);
    if (path.empty()) continue;
    json identity = {{"path", path}};
    try {
      identity["hash"] = Hex(Fnv1a(ReadFile(path)));
    } catch (const Error&) {
    }
    models[name] = identity;
  }
  return models.empty() ? json() : models;
}

json SweepMeta(const Sweep& sweep, int shard_index, int shard_count) {
  json parameters = json::array();
  for (const SweepParameter& p : sweep.parameters) {
    json entry = {{"name", p.name},
                  {"target", p.target == SweepTarget::kObject     ? "object"
                             : p.target == SweepTarget::kMaterial ? "material"
                             : p.target == SweepTarget::kRobot    ? "robot"
                                                                  : "camera"},
                  {"targets", p.targets},
                  {"field", p.field},
                  {"levels", p.Levels()},
                  {"placement", p.IsPlacement()}};
    if (p.range) entry["range"] = {p.range->first, p.range->second};
    if (!p.values.empty()) entry["values"] = p.values;
    if (!p.variants.empty()) {
      json labels = json::array();
      for (const GlassVariant& v : p.variants) labels.push_back(v.label);
      entry["labels"] = labels;
    }
    parameters.push_back(entry);
  }
  json meta = {{"format", kSweepFormat},
               {"sweep", sweep.source_path},
               {"fingerprint", sweep.fingerprint},
               {"model", ModelIdentity(sweep)},
               {"scene", sweep.base.name},
               {"sampling", ToString(sweep.sampling)},
               {"samples", sweep.samples},
               {"episodes", sweep.EpisodeCount()},
               {"detectors", sweep.detectors},
               {"controllers", sweep.controllers},
               {"agent_flags", sweep.agent_flags},
               {"parameters", parameters},
               {"shard", {{"index", shard_index}, {"count", shard_count}}}};
  // the report's heat-map axes when the file names them (else it takes the placement ones)
  if (!sweep.heatmap.empty()) meta["heatmap"] = sweep.heatmap;
  return meta;
}

json ReadSweepMeta(const std::string& dir) {
  const std::string path = (fs::path(dir) / kSweepMetaFile).string();
  if (!fs::exists(path)) throw Error(path + ": missing; " + dir + " is not a sweep directory");
  json meta;
  try {
    meta = json::parse(ReadFile(path));
  } catch (const json::exception& e) {
    throw Error(path + ": not JSON: " + e.what());
  }
  if (!meta.is_object() || meta.value("format", "") != kSweepFormat)
    throw Error(path + ": not a glassbot sweep file (format " + kSweepFormat + ")");
  return meta;
}

std::vector<EpisodeLine> ReadEpisodeLines(const std::string& dir, bool repair) {
  const std::string path = (fs::path(dir) / kEpisodesFile).string();
  std::vector<EpisodeLine> lines;
  if (!fs::exists(path)) return lines;
  const std::string text = ReadFile(path);
  // a kill in the middle of a write leaves a last line without its newline
  const std::size_t end = text.empty() ? 0 : text.find_last_of('\n') + 1;
  if (end < text.size() && repair) {
    std::error_code ec;
    fs::resize_file(path, end, ec);
    if (ec) throw Error(path + ": cannot cut off its torn last line: " + ec.message());
  }
  std::size_t start = 0;
  for (int number = 1; start < end; ++number) {
    const std::size_t stop = text.find('\n', start);
    const std::string line = text.substr(start, stop - start);
    start = stop + 1;
    EpisodeLine entry;
    try {
      entry.record = json::parse(line);
      entry.id = entry.record.at("id").get<int>();
    } catch (const json::exception& e) {
      throw Error(path + ":" + std::to_string(number) + ": not an episode record: " + e.what());
    }
    lines.push_back(std::move(entry));
  }
  return lines;
}

}  // namespace internal

void SweepRunOptions::Validate() const {
  const OptionCheck require{"sweep"};
  require(jobs >= 1 && jobs <= 64, "jobs", "in [1, 64]", jobs);
  require(threads >= 1 && threads <= 64, "threads", "in [1, 64]", threads);
  require(shard_count >= 1, "shard_count", ">= 1", shard_count);
  require(shard_index >= 0 && shard_index < shard_count, "shard_index",
          "in [0, " + std::to_string(shard_count) + ")", shard_index);
}

SweepRunSummary RunSweep(const Sweep& sweep, const std::string& out_dir,
                         const SweepRunOptions& options) {
  options.Validate();
  SweepRunSummary summary;
  std::vector<int> ids;
  for (int id = options.shard_index; id < sweep.EpisodeCount(); id += options.shard_count)
    ids.push_back(id);
  summary.episodes = static_cast<int>(ids.size());
  // every sample's scene is built once up front: a bad value fails before any episode runs
  std::set<int> checked;
  for (int id : ids)
    if (checked.insert(id / sweep.AgentCount()).second) MakeSweepEpisode(sweep, id);

  // the directory: new, or (resume) one of this very sweep and shard
  CreateDirectory(out_dir);
  const json meta = internal::SweepMeta(sweep, options.shard_index, options.shard_count);
  const fs::path meta_path = fs::path(out_dir) / kSweepMetaFile;
  std::set<int> done;
  if (fs::exists(meta_path)) {
    const json existing = internal::ReadSweepMeta(out_dir);
    if (existing.value("model", json()) != meta["model"])
      throw Error(out_dir + " was swept with the models " + existing.value("model", json()).dump() +
                  ", which is now " + meta["model"].dump() + " (retrained?); use another --out");
    if (existing.value("fingerprint", "") != sweep.fingerprint ||
        existing["shard"] != meta["shard"])
      throw Error(out_dir + " holds another sweep or shard (" + existing.value("sweep", "?") +
                  ", shard " + existing["shard"].dump() + "); use another --out");
    const fs::path episodes = fs::path(out_dir) / kEpisodesFile;
    if (!options.resume && fs::exists(episodes) && fs::file_size(episodes) > 0)
      throw Error(out_dir +
                  " already holds episodes of this sweep; pass --resume to continue it, "
                  "or use another --out");
    const std::vector<internal::EpisodeLine> lines = internal::ReadEpisodeLines(out_dir, true);
    for (const internal::EpisodeLine& line : lines) done.insert(line.id);
  } else {
    if (fs::exists(fs::path(out_dir) / kEpisodesFile))
      throw Error(out_dir + " has episodes.jsonl but no sweep.json; use another --out");
    WriteFileAtomically(meta_path, meta.dump(2) + "\n");
  }
  std::vector<int> todo;
  for (int id : ids)
    if (!done.count(id)) todo.push_back(id);
  summary.skipped = summary.episodes - static_cast<int>(todo.size());

  AppendFile out((fs::path(out_dir) / kEpisodesFile).string());
  std::mutex mutex;  // guards out, summary, progress and failure
  std::exception_ptr failure;  // the first append that failed
  Progress progress(static_cast<int>(todo.size()), options.progress);
  std::atomic<std::size_t> next{0};
  EpisodeOptions episode_options = sweep.episode;
  episode_options.threads = options.threads;
  const Clock::time_point start = Clock::now();

  const auto work = [&] {
    auto runner = std::make_unique<EpisodeRunner>();
    std::optional<SweepEpisode> episode;  // alive until the next Run: the renderer refers to it
    for (std::size_t i = next++; i < todo.size(); i = next++) {
      episode = MakeSweepEpisode(sweep, todo[i]);  // cannot throw: every sample was checked
      std::string line, outcome;
      try {
        const EpisodeResult result =
            runner->Run(episode->scene, episode->agent, episode->seed, episode_options);
        line = EpisodeRecord(*episode, sweep, result.summary);
        outcome = ToString(result.summary.outcome);
      } catch (const std::exception& e) {
        line = ErrorRecord(*episode, sweep, e.what());
        outcome = "error";
        runner = std::make_unique<EpisodeRunner>();  // a failed set-up may leave state behind
      }
      std::lock_guard lock(mutex);
      if (failure) return;
      try {
        out.Append(line);
      } catch (...) {
        // the file cannot take more: stop every worker after its episode, report on the caller
        failure = std::current_exception();
        next = todo.size();
        return;
      }
      ++summary.ran;
      ++summary.outcomes[outcome];
      if (outcome == "error") ++summary.errors;
      progress.Update(summary.ran, summary.errors);
    }
  };
  const int jobs = std::min<int>(options.jobs, std::max<int>(1, static_cast<int>(todo.size())));
  if (jobs == 1) {
    work();
  } else {
    std::vector<std::thread> workers;
    for (int j = 0; j < jobs; ++j) workers.emplace_back(work);
    for (std::thread& t : workers) t.join();
  }
  if (failure) std::rethrow_exception(failure);
  summary.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return summary;
}

int MergeSweeps(const std::vector<std::string>& dirs, const std::string& out_dir) {
  if (dirs.empty()) throw Error("sweep merge: no directories given");
  json first;
  std::map<int, std::pair<json, std::string>> episodes;  // id -> (record, directory)
  for (const std::string& dir : dirs) {
    const json meta = internal::ReadSweepMeta(dir);
    if (first.is_null()) {
      first = meta;
    } else if (meta.value("fingerprint", "") != first.value("fingerprint", "")) {
      throw Error("sweep merge: " + dir + " holds " + meta.value("sweep", "?") + " (" +
                  meta.value("fingerprint", "?") + "), " + dirs.front() + " holds " +
                  first.value("sweep", "?") + " (" + first.value("fingerprint", "?") +
                  "): not shards of one sweep");
    }
    if (meta.value("model", json()) != first.value("model", json()))
      throw Error("sweep merge: " + dir + " was swept with the models " +
                  meta.value("model", json()).dump() + ", " + dirs.front() + " with " +
                  first.value("model", json()).dump());
    for (internal::EpisodeLine& line : internal::ReadEpisodeLines(dir, false)) {
      auto [it, inserted] = episodes.try_emplace(line.id, std::move(line.record), dir);
      if (!inserted)
        throw Error("sweep merge: episode " + std::to_string(line.id) + " is in both " +
                    it->second.second + " and " + dir);
    }
  }
  const int total = first.value("episodes", 0);
  std::vector<int> missing;
  for (int id = 0; id < total; ++id)
    if (!episodes.count(id)) missing.push_back(id);
  if (!missing.empty()) {
    std::ostringstream out;
    out << "sweep merge: " << missing.size() << " of " << total << " episodes are missing (ids";
    for (std::size_t i = 0; i < std::min<std::size_t>(missing.size(), 10); ++i)
      out << " " << missing[i];
    out << (missing.size() > 10 ? " ...)" : ")") << "; run the missing shards (or --resume them)";
    throw Error(out.str());
  }
  for (const auto& [id, entry] : episodes)
    if (id < 0 || id >= total)
      throw Error("sweep merge: " + entry.second + " has episode " + std::to_string(id) +
                  " outside the sweep's [0, " + std::to_string(total) + ")");

  CreateDirectory(out_dir);
  std::string text;
  for (const auto& [id, entry] : episodes) text += entry.first.dump() + "\n";
  json meta = first;
  meta["shard"] = {{"index", 0}, {"count", 1}};
  meta["merged_from"] = dirs;
  WriteFileAtomically(fs::path(out_dir) / kEpisodesFile, text);
  WriteFileAtomically(fs::path(out_dir) / kSweepMetaFile, meta.dump(2) + "\n");
  return total;
}

}  // namespace glassbot::sim
