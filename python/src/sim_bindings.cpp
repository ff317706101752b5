// Episodes, sweeps and data generation from Python: sim::RunEpisode, sim::RunSweep and the
// datagen sampler and renderer that `glassbot run`, `sweep` and `datagen` call.
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/datagen_spec.hpp"
#include "glassbot/sim/datagen.hpp"
#include "glassbot/sim/episode.hpp"
#include "glassbot/sim/sweep.hpp"
#include "glassbot/sim/sweep_run.hpp"

namespace glassbot::python {
namespace {

// {"summary": summary.json as a dict, "trajectory": trajectory.csv's columns as arrays}.
py::dict EpisodeToDict(const sim::EpisodeResult& result) {
  const std::vector<sim::TrajectoryRow>& rows = result.trajectory;
  const std::size_t n = rows.size();
  py::array_t<double> t(n), x(n), y(n), yaw(n), v(n), omega(n), odom_x(n), odom_y(n), odom_yaw(n);
  py::array_t<std::int32_t> highlighted(n);
  py::list state;
  for (std::size_t i = 0; i < n; ++i) {
    const sim::TrajectoryRow& r = rows[i];
    t.mutable_at(i) = r.t, x.mutable_at(i) = r.x, y.mutable_at(i) = r.y;
    yaw.mutable_at(i) = r.yaw, v.mutable_at(i) = r.v, omega.mutable_at(i) = r.omega;
    highlighted.mutable_at(i) = r.highlighted;
    odom_x.mutable_at(i) = r.odom_x, odom_y.mutable_at(i) = r.odom_y;
    odom_yaw.mutable_at(i) = r.odom_yaw;
    state.append(r.state);
  }
  py::dict trajectory(py::arg("t") = t, py::arg("x") = x, py::arg("y") = y, py::arg("yaw") = yaw,
                      py::arg("v") = v, py::arg("omega") = omega,
                      py::arg("state") = py::module_::import("numpy").attr("array")(state),
                      py::arg("highlighted") = highlighted, py::arg("odom_x") = odom_x,
                      py::arg("odom_y") = odom_y, py::arg("odom_yaw") = odom_yaw);
  return py::dict(py::arg("summary") = FromJson(sim::SummaryToJson(result.summary)),
                  py::arg("trajectory") = trajectory);
}

// The episode options `glassbot run` builds from its flags.
sim::EpisodeOptions EpisodeOptionsFrom(double max_time, double latency, int threads,
                                       bool continue_after_collision, double odometry_noise,
                                       const std::string& sensor,
                                       const std::optional<std::string>& model,
                                       const py::dict& options, const py::dict& controller_options,
                                       const py::dict& planner_options,
                                       const py::dict& render_options) {
  sim::EpisodeOptions o;
  o.max_time_s = max_time;
  o.latency_s = latency;
  o.threads = threads;
  o.continue_after_collision = continue_after_collision;
  o.world.odometry_noise = odometry_noise;
  o.render = render::Options::ForSensor(sensor);  // render_options override its fields
  if (model) o.model_path = *model;
  SetOptions(options, o.detector);
  SetOptions(controller_options, o.controller);
  SetOptions(planner_options, o.planner);
  SetOptions(render_options, o.render);
  o.Validate();
  return o;
}

py::dict RunEpisode(std::shared_ptr<const scenes::Scene> scene, const std::string& detector,
                    const std::string& controller, std::uint64_t seed, double max_time,
                    double latency, int threads, bool continue_after_collision,
                    double odometry_noise, const std::string& sensor,
                    const std::optional<std::string>& model, const py::dict& options,
                    const py::dict& controller_options, const py::dict& planner_options,
                    const py::dict& render_options) {
  const sim::Agent agent{detector, controller};
  sim::CheckAgent(agent);
  if (model) detector::CheckRewardModelGiven(detector, "model=");
  const sim::EpisodeOptions o =
      EpisodeOptionsFrom(max_time, latency, threads, continue_after_collision, odometry_noise,
                         sensor, model, options, controller_options, planner_options,
                         render_options);
  sim::EpisodeResult result;
  {
    py::gil_scoped_release release;
    result = sim::RunEpisode(*scene, agent, seed, o);
  }
  return EpisodeToDict(result);
}

// Episode `id` of a sweep file exactly as the sweep ran it (`glassbot run --sweep --episode`).
py::dict ReplaySweepEpisode(const std::string& path, int id,
                            const std::vector<std::string>& detectors,
                            const std::vector<std::string>& controllers) {
  sim::EpisodeResult result;
  {
    py::gil_scoped_release release;
    sim::Sweep sweep = sim::LoadSweep(path);
    sim::OverrideAgents(sweep, detectors, controllers);
    const sim::SweepEpisode episode = sim::MakeSweepEpisode(sweep, id);
    result = sim::RunEpisode(episode.scene, episode.agent, episode.seed, sweep.episode);
  }
  return EpisodeToDict(result);
}

py::dict RunSweep(const std::string& path, const std::string& out, int jobs, int threads,
                  std::pair<int, int> shard, bool resume, const std::vector<std::string>& detectors,
                  const std::vector<std::string>& controllers, bool progress) {
  sim::SweepRunOptions options;
  options.jobs = jobs;
  options.threads = threads;
  std::tie(options.shard_index, options.shard_count) = shard;
  options.resume = resume;
  options.progress = progress;
  options.Validate();
  sim::SweepRunSummary s;
  {
    py::gil_scoped_release release;
    sim::Sweep sweep = sim::LoadSweep(path);
    sim::OverrideAgents(sweep, detectors, controllers);
    // as `glassbot sweep`: each job renders in a thread of its own
    render::UseWorkerThreadRasterisation(
        sim::OverlapsFrames(sweep.base, sweep.episode) ? 2 * jobs : jobs);
    s = sim::RunSweep(sweep, out, options);
  }
  return py::dict(py::arg("episodes") = s.episodes, py::arg("skipped") = s.skipped,
                  py::arg("ran") = s.ran, py::arg("errors") = s.errors,
                  py::arg("outcomes") = s.outcomes, py::arg("wall_s") = s.wall_s,
                  py::arg("episodes_per_hour") = s.EpisodesPerHour(),
                  py::arg("episodes_jsonl") = out + "/episodes.jsonl");
}

// Sample i of a datagen spec, rendered in memory: what `glassbot datagen` writes as image i.
class DatagenSampler {
 public:
  DatagenSampler(const std::string& spec, std::uint64_t seed) : seed_(seed) {
    py::gil_scoped_release release;
    spec_ = std::make_unique<scenes::DatagenSpec>(scenes::LoadDatagenSpec(spec));
  }

  py::dict Sample(int index) {
    if (index < 0) throw Error("datagen: index " + std::to_string(index) + " must be >= 0");
    sim::DatagenView view;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      view = renderer_.RenderView(scenes::SampleDatagen(*spec_, seed_, index));
      cv::cvtColor(view.bgr, view.bgr, cv::COLOR_BGR2RGB);  // in place: now RGB
    }
    return py::dict(py::arg("index") = index, py::arg("image") = MatToArray(std::move(view.bgr)),
                    py::arg("mask") = MatToArray(std::move(view.mask)),
                    py::arg("labels") = MatToArray(std::move(view.labels)),
                    py::arg("depth") = MatToArray(std::move(view.depth)),
                    py::arg("meta") = FromJson(view.meta_line));
  }

  std::uint64_t seed() const { return seed_; }
  const std::string& spec() const { return spec_->source; }

 private:
  std::uint64_t seed_;
  std::unique_ptr<scenes::DatagenSpec> spec_;
  sim::DatagenRenderer renderer_;
  std::mutex mutex_;
};

}  // namespace

void BindSim(py::module_& m) {
  const std::string run_doc =
      "One closed-loop episode, as `glassbot run`: {'summary': summary.json as a dict, "
      "'trajectory': trajectory.csv's columns as arrays}. Detector and controller by name "
      "(controllers: " +
      controller::ControllerChoices() + ").";
  m.def("run_episode", &RunEpisode, py::arg("scene"), py::arg("detector") = "crba",
        py::arg("controller") = "turn", py::arg("seed") = 1, py::arg("max_time") = 0.0,
        py::arg("latency") = 0.0, py::arg("threads") = 1,
        py::arg("continue_after_collision") = false, py::arg("odometry_noise") = 0.0,
        py::arg("sensor") = "clean", py::arg("model") = py::none(),
        py::arg("options") = py::dict(), py::arg("controller_options") = py::dict(),
        py::arg("planner_options") = py::dict(), py::arg("render_options") = py::dict(),
        run_doc.c_str());
  m.def("replay_sweep_episode", &ReplaySweepEpisode, py::arg("sweep"), py::arg("episode"),
        py::arg("detectors") = std::vector<std::string>{},
        py::arg("controllers") = std::vector<std::string>{},
        "Episode ID of a sweep file as the sweep ran it (`glassbot run --sweep --episode`).");
  m.def("run_sweep", &RunSweep, py::arg("sweep"), py::arg("out"), py::arg("jobs") = 1,
        py::arg("threads") = 1, py::arg("shard") = std::pair<int, int>{0, 1},
        py::arg("resume") = false, py::arg("detectors") = std::vector<std::string>{},
        py::arg("controllers") = std::vector<std::string>{}, py::arg("progress") = false,
        "Runs a sweep into OUT as `glassbot sweep` does (episodes.jsonl; read it with "
        "pandas.read_json(path, lines=True)); returns the run's summary.");
  py::class_<DatagenSampler>(m, "DatagenSampler",
                             "Samples of a datagen spec rendered in memory: sample(i) is a pure "
                             "function of (spec, seed, i), image i of `glassbot datagen`.")
      .def(py::init<const std::string&, std::uint64_t>(), py::arg("spec"), py::arg("seed") = 1)
      .def("sample", &DatagenSampler::Sample, py::arg("index"),
           "{'image': RGB uint8 HxWx3, 'mask': uint8 (255 = glass), 'labels', 'depth' float32 "
           "m, 'meta': the meta.jsonl line as a dict}")
      .def_property_readonly("seed", &DatagenSampler::seed)
      .def_property_readonly("spec", &DatagenSampler::spec);
}

}  // namespace glassbot::python
