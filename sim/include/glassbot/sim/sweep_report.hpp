// The report of a finished sweep directory: a tidy summary.csv, outcome rates with Wilson
// intervals per controller and scene, collision-rate heat maps over the swept obstacle
// placement, and the worst episodes with the command that replays each.
#pragma once

#include <string>
#include <vector>

namespace glassbot::sim {

// A binomial proportion's confidence interval.
struct Interval {
  double lo = 0.0, hi = 0.0;
};
// Wilson score interval of `successes` out of `trials` (z = 1.96: 95 %); [0, 1] for no trials.
Interval WilsonInterval(int successes, int trials, double z = 1.959963984540054);

struct SweepReportFiles {
  std::string summary_csv;            // one row per episode
  std::string report_md;              // rate tables and the worst episodes
  std::vector<std::string> heatmaps;  // heatmap_CONTROLLER.png, when the sweep moves an object
};

// Writes the report files into `dir` (a sweep or merged directory). Throws Error when the
// directory holds no sweep or no episodes.
SweepReportFiles WriteSweepReport(const std::string& dir);

}  // namespace glassbot::sim
