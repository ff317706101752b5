// The sweep report: summary.csv, report.md (outcome rates with Wilson intervals, the worst
// episodes and their replay commands) and collision-rate heat maps drawn with OpenCV.
#include "glassbot/sim/sweep_report.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <map>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>
#include <tuple>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "sweep_files.hpp"

namespace glassbot::sim {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

const std::vector<std::string> kOutcomes = {"goal", "collision", "timeout", "error"};

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string ParamText(const json& value) {
  if (value.is_string()) return value.get<std::string>();
  if (value.is_number()) return Fixed(value.get<double>(), 4);
  return value.dump();
}

double MinClearance(const json& record) {
  double best = std::numeric_limits<double>::infinity();
  if (record.contains("min_clearance_m"))
    for (const auto& [name, value] : record["min_clearance_m"].items())
      if (value.is_number()) best = std::min(best, value.get<double>());
  return best;
}

std::string Percent(int k, int n) {
  if (n == 0) return "–";
  const Interval ci = WilsonInterval(k, n);
  return Fixed(100.0 * k / n, 1) + " % [" + Fixed(100.0 * ci.lo, 1) + ", " +
         Fixed(100.0 * ci.hi, 1) + "]";
}

// "detector / controller": who drove an episode, as the report's tables name it.
std::string AgentOf(const json& record) {
  return record.value("detector", "") + " / " + record.value("controller", "");
}

// A name as part of a file name: letters, digits, '-' and '.' kept, anything else '_'.
std::string FileSafe(const std::string& name) {
  std::string out;
  for (char c : name)
    out += std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.' ? c : '_';
  return out;
}

std::string SummaryCsv(const json& meta, const std::vector<internal::EpisodeLine>& lines) {
  std::ostringstream out;
  out << "id,sample,scene,detector,controller,seed";
  for (const json& p : meta["parameters"]) out << "," << p["name"].get<std::string>();
  out << ",glass_in_path,outcome,time_s,path_length_m,collisions,first_obstacle,"
         "min_clearance_m,frames,highlighted_frames,real_time_factor,message\n";
  for (const internal::EpisodeLine& line : lines) {
    const json& r = line.record;
    out << r["id"].get<int>() << "," << r.value("sample", 0) << ","
        << CsvField(r.value("scene", "")) << "," << CsvField(r.value("detector", "")) << ","
        << r.value("controller", "") << "," << r.value("seed", std::uint64_t{0});
    for (const json& p : meta["parameters"]) {
      const std::string name = p["name"].get<std::string>();
      out << "," << (r["params"].contains(name) ? CsvField(ParamText(r["params"][name])) : "");
    }
    const json collisions = r.value("collisions", json::array());
    const double clearance = MinClearance(r);
    out << "," << (r.value("glass_in_path", false) ? "true" : "false") << ","
        << r.value("outcome", "") << "," << Fixed(r.value("time_s", 0.0), 3) << ","
        << Fixed(r.value("path_length_m", 0.0), 3) << "," << collisions.size() << ","
        << (collisions.empty() ? "" : CsvField(collisions[0].value("obstacle", ""))) << ","
        << (std::isfinite(clearance) ? Fixed(clearance, 4) : "") << "," << r.value("frames", 0)
        << "," << r.value("highlighted_frames", 0) << ","
        << Fixed(r.value("real_time_factor", 0.0), 2) << "," << CsvField(r.value("message", ""))
        << "\n";
  }
  return out.str();
}

// Outcome counts per (detector, controller, scene), optionally only where glass is in the path.
std::string RateTable(const std::vector<internal::EpisodeLine>& lines, bool in_path_only) {
  std::map<std::tuple<std::string, std::string, std::string>, std::map<std::string, int>> counts;
  for (const internal::EpisodeLine& line : lines) {
    const json& r = line.record;
    if (in_path_only && !r.value("glass_in_path", false)) continue;
    auto& c = counts[{r.value("detector", ""), r.value("controller", ""), r.value("scene", "")}];
    ++c[r.value("outcome", "")];
    ++c[""];
  }
  if (counts.empty()) return "";
  std::ostringstream out;
  out << "| detector | controller | scene | episodes | goal | collision | timeout | error | "
         "collision-free |\n"
         "|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  for (auto& [key, c] : counts) {
    const int n = c[""];
    out << "| " << std::get<0>(key) << " | " << std::get<1>(key) << " | " << std::get<2>(key)
        << " | " << n;
    for (const std::string& o : kOutcomes) out << " | " << Percent(c[o], n);
    out << " | " << Percent(n - c["collision"] - c["error"], n) << " |\n";
  }
  return out.str();
}

// How a value of a placement parameter falls into the heat map's cells.
struct Axis {
  std::string name;
  std::vector<double> centres;  // cell centres (parameter units)
  double lo = 0, hi = 0;
  bool levels = false;  // grid levels or listed values: the nearest centre

  int Cell(double v) const {
    if (levels) {
      int best = 0;
      for (int i = 1; i < static_cast<int>(centres.size()); ++i)
        if (std::abs(centres[i] - v) < std::abs(centres[best] - v)) best = i;
      return best;
    }
    const int n = static_cast<int>(centres.size());
    const double t = hi > lo ? (v - lo) / (hi - lo) : 0.0;
    return std::clamp(static_cast<int>(std::floor(t * n)), 0, n - 1);
  }
};

Axis MakeAxis(const json& p, const json& meta) {
  Axis axis;
  axis.name = p["name"].get<std::string>();
  const bool grid = meta.value("sampling", "") == "grid";
  if (p.contains("values")) {
    axis.levels = true;
    for (const json& v : p["values"]) axis.centres.push_back(v.get<double>());
  } else {
    axis.lo = p["range"][0].get<double>();
    axis.hi = p["range"][1].get<double>();
    const int steps = p.value("levels", 1);
    if (grid) {
      axis.levels = true;
      for (int k = 0; k < steps; ++k)
        axis.centres.push_back(steps == 1 ? axis.lo
                                          : axis.lo + (axis.hi - axis.lo) * k / (steps - 1));
    } else {
      // about four samples per cell of a square map, between 2 and 10 cells a side
      const int samples = meta.value("samples", 1);
      const int n = std::clamp(static_cast<int>(std::lround(std::sqrt(samples / 4.0))), 2, 10);
      for (int k = 0; k < n; ++k)
        axis.centres.push_back(axis.lo + (axis.hi - axis.lo) * (k + 0.5) / n);
    }
  }
  return axis;
}

// Green (no collision) through yellow to red (always), BGR.
cv::Scalar RateColour(double rate) {
  const double r = std::clamp(rate, 0.0, 1.0);
  return r < 0.5 ? cv::Scalar(60, 190, 60 + 2 * r * 170)
                 : cv::Scalar(60, 190 - 2 * (r - 0.5) * 150, 230);
}

void Text(cv::Mat& image, const std::string& text, cv::Point at, double scale,
          bool centred = false) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, cv::FONT_HERSHEY_SIMPLEX, scale, 1, &baseline);
  if (centred) at -= cv::Point(size.width / 2, -size.height / 2);
  cv::putText(image, text, at, cv::FONT_HERSHEY_SIMPLEX, scale, cv::Scalar(20, 20, 20), 1,
              cv::LINE_AA);
}

// Collision rate of one agent ("detector / controller") over the heat map's axes.
cv::Mat Heatmap(const std::string& agent, const Axis& x, const std::optional<Axis>& y,
                const std::vector<internal::EpisodeLine>& lines) {
  const int nx = static_cast<int>(x.centres.size()),
            ny = y ? static_cast<int>(y->centres.size()) : 1;
  std::vector<int> hits(nx * ny, 0), trials(nx * ny, 0);
  for (const internal::EpisodeLine& line : lines) {
    const json& r = line.record;
    if (AgentOf(r) != agent) continue;
    const json& params = r["params"];
    if (!params.contains(x.name) || (y && !params.contains(y->name))) continue;
    const int cx = x.Cell(params[x.name].get<double>());
    const int cy = y ? y->Cell(params[y->name].get<double>()) : 0;
    ++trials[cy * nx + cx];
    if (r.value("outcome", "") == "collision") ++hits[cy * nx + cx];
  }
  constexpr int kCell = 64, kLeft = 90, kTop = 52, kBottom = 56, kRight = 20;
  cv::Mat image(kTop + ny * kCell + kBottom, kLeft + nx * kCell + kRight, CV_8UC3,
                cv::Scalar(255, 255, 255));
  Text(image, "collision rate: " + agent, {kLeft, 22}, 0.6);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // the y axis grows upwards, as in a plot
      const cv::Rect cell(kLeft + i * kCell, kTop + (ny - 1 - j) * kCell, kCell, kCell);
      const int n = trials[j * nx + i];
      cv::rectangle(image, cell,
                    n ? RateColour(double(hits[j * nx + i]) / n) : cv::Scalar(210, 210, 210),
                    cv::FILLED);
      cv::rectangle(image, cell, cv::Scalar(255, 255, 255), 1);
      const cv::Point centre(cell.x + kCell / 2, cell.y + kCell / 2);
      if (n) {
        Text(image, Fixed(double(hits[j * nx + i]) / n, 2), centre - cv::Point(0, 8), 0.45, true);
        Text(image, "n=" + std::to_string(n), centre + cv::Point(0, 12), 0.35, true);
      }
    }
  for (int i = 0; i < nx; ++i)
    Text(image, Fixed(x.centres[i], 2), {kLeft + i * kCell + kCell / 2, kTop + ny * kCell + 14},
         0.38, true);
  Text(image, x.name, {kLeft + nx * kCell / 2, kTop + ny * kCell + 42}, 0.5, true);
  if (y) {
    for (int j = 0; j < ny; ++j)
      Text(image, Fixed(y->centres[j], 2), {8, kTop + (ny - 1 - j) * kCell + kCell / 2 + 4}, 0.38);
    Text(image, y->name, {8, kTop - 6}, 0.45);
  }
  return image;
}

}  // namespace

Interval WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {0.0, 1.0};
  const double n = trials, p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

SweepReportFiles WriteSweepReport(const std::string& dir) {
  const json meta = internal::ReadSweepMeta(dir);
  std::vector<internal::EpisodeLine> lines = internal::ReadEpisodeLines(dir, false);
  if (lines.empty()) throw Error(dir + ": the sweep has no finished episodes yet");
  std::sort(lines.begin(), lines.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  SweepReportFiles files;
  const fs::path root(dir);

  files.summary_csv = (root / "summary.csv").string();
  WriteFileAtomically(files.summary_csv, SummaryCsv(meta, lines));

  // heat maps over the parameters the sweep file names, else over the first two placement
  // parameters, one per detector and controller
  std::vector<Axis> axes;
  if (meta.contains("heatmap")) {
    for (const json& name : meta["heatmap"])
      for (const json& p : meta["parameters"])
        if (p["name"] == name) axes.push_back(MakeAxis(p, meta));
  } else {
    for (const json& p : meta["parameters"])
      if (p.value("placement", false) && axes.size() < 2) axes.push_back(MakeAxis(p, meta));
  }
  if (!axes.empty())
    for (const json& d : meta["detectors"])
      for (const json& c : meta["controllers"]) {
        const std::string detector = d.get<std::string>(), controller = c.get<std::string>();
        const cv::Mat image =
            Heatmap(detector + " / " + controller, axes[0],
                    axes.size() > 1 ? std::optional<Axis>(axes[1]) : std::nullopt, lines);
        std::vector<std::uint8_t> png;
        cv::imencode(".png", image, png, {cv::IMWRITE_PNG_COMPRESSION, 9});
        const std::string path =
            (root / ("heatmap_" + FileSafe(detector) + "_" + FileSafe(controller) + ".png"))
                .string();
        WriteFileAtomically(path, std::string(png.begin(), png.end()));
        files.heatmaps.push_back(path);
      }

  // report.md
  const int total = meta.value("episodes", 0);
  std::ostringstream md;
  md << "# Sweep report: " << meta.value("sweep", "?") << "\n\n"
     << lines.size() << " of " << total << " episodes finished; scene `" << meta.value("scene", "?")
     << "`, " << meta.value("sampling", "?") << " sampling, " << meta.value("samples", 0)
     << " samples. Rates in % with Wilson 95 % intervals.\n\n"
     << "## Outcomes per detector, controller and scene\n\n"
     << RateTable(lines, false) << "\n";
  const std::string in_path = RateTable(lines, true);
  if (!in_path.empty())
    md << "## Episodes with glass in the straight path to the goal\n\n" << in_path << "\n";
  if (!files.heatmaps.empty()) {
    md << "## Collision rate over " << axes[0].name
       << (axes.size() > 1 ? " and " + axes[1].name : std::string()) << "\n\n";
    for (const std::string& path : files.heatmaps)
      md << "![" << fs::path(path).stem().string() << "](" << fs::path(path).filename().string()
         << ")\n";
    md << "\n";
  }

  // the worst episodes: errors, then collisions, then timeouts; closest shaves first
  const auto severity = [](const json& r) {
    const std::string o = r.value("outcome", "");
    return o == "error" ? 3 : o == "collision" ? 2 : o == "timeout" ? 1 : 0;
  };
  std::vector<const json*> worst;
  for (const internal::EpisodeLine& line : lines)
    if (severity(line.record) > 0) worst.push_back(&line.record);
  std::stable_sort(worst.begin(), worst.end(), [&](const json* a, const json* b) {
    if (severity(*a) != severity(*b)) return severity(*a) > severity(*b);
    return MinClearance(*a) < MinClearance(*b);
  });
  md << "## Worst episodes\n\n";
  if (worst.empty()) md << "None: every episode reached the goal.\n";
  // at most five per detector and controller, so that every pair's failures show
  std::map<std::string, int> shown;
  md << "| id | detector / controller | parameters | outcome | message | replay "
        "|\n|---:|---|---|---|---|---|\n";
  const std::string agent_flags = meta.value("agent_flags", "");
  for (const json* r : worst) {
    const std::string agent = AgentOf(*r);
    if (++shown[agent] > 5) continue;
    std::string params;
    for (const auto& [name, value] : (*r)["params"].items())
      params += (params.empty() ? "" : ", ") + name + "=" + ParamText(value);
    const int id = (*r)["id"].get<int>();
    md << "| " << id << " | " << agent << " | " << params << " | " << r->value("outcome", "")
       << " | " << r->value("message", "") << " | `glassbot run --sweep "
       << meta.value("sweep", "?") << (agent_flags.empty() ? "" : " " + agent_flags)
       << " --episode " << id << " --video --out out/replay-" << id << "` |\n";
  }
  files.report_md = (root / "report.md").string();
  WriteFileAtomically(files.report_md, md.str());
  return files;
}

}  // namespace glassbot::sim
