// The episode loop: camera frames at their own rate, perception, the controller, fixed-step
// physics in between; outcome, clearances and timing; summary.json and trajectory.csv.
#include "glassbot/sim/episode.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <sstream>
#include <utility>

#include "frame_worker.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/enum_names.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/named_fields.hpp"
#include "glassbot/render/camera.hpp"
#include "summary_json.hpp"

namespace glassbot::sim {
namespace {

using Clock = std::chrono::steady_clock;

double MsSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// SplitMix64: independent streams (world noise, frame k's render and detector seeds) from one seed
std::uint64_t Mix(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL * (stream + 1);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// What a runner keeps from one episode to the next.
struct Shared {
  std::unique_ptr<render::Renderer> renderer;
  // the detectors made so far, by name and configuration (a model loads once)
  struct Made {
    std::string name;
    detector::DetectorConfig config;
    std::unique_ptr<detector::GlassDetector> detector;
  };
  std::vector<Made> detectors;

  // The renderer switched to `scene` and this episode's render options (sensor model): SetScene
  // keeps the context and the cached programs and textures whatever the options.
  render::Renderer& RendererFor(const scenes::Scene& scene, const render::Options& options) {
    if (renderer)
      renderer->SetScene(scene, options);
    else
      renderer = std::make_unique<render::Renderer>(scene, options);
    return *renderer;
  }

  detector::GlassDetector& Detector(const std::string& name,
                                    const detector::DetectorConfig& config) {
    for (Made& made : detectors)
      if (made.name == name && made.config.options == config.options &&
          made.config.reward_model_path == config.reward_model_path)
        return *made.detector;
    detectors.push_back({name, config, detector::MakeDetector(name, config)});
    return *detectors.back().detector;
  }
};

// The camera and the detector that turns its frames into detections. Renders only the buffers
// the detector reads: colour for crba, labels for truth, nothing for none; colour and labels
// for everything when a frame callback wants to see the frames. A frame is captured into one of
// two input slots and detected from there: with `double_buffered`, a slot holds a copy of what
// the detector reads, so the next frame can be rendered into the other while this one is
// detected.
class Perception {
 public:
  Perception(const scenes::Scene& scene, const std::string& detector_name,
             const EpisodeOptions& options, bool render_always, bool double_buffered,
             Shared& shared)
      : double_buffered_(double_buffered) {
    const scenes::CameraSpec& spec = scene.robot.camera;
    camera_ = render::CameraModel::FromFov(options.width > 0 ? options.width : spec.width,
                                           options.height > 0 ? options.height : spec.height,
                                           spec.hfov_deg);
    detector::DetectorConfig config;
    config.options = options.detector;
    config.options.threads = options.threads;
    config.reward_model_path = options.model_path;
    detector_ = &shared.Detector(detector_name, config);
    needs_ = detector_->needs();
    outputs_.color = needs_.color || render_always;
    outputs_.labels = needs_.truth || render_always;
    outputs_.depth = false;
    if (outputs_.Any()) renderer_ = &shared.RendererFor(scene, options.render);
    for (detector::DetectorInput& input : input_) input.size = {camera_.width, camera_.height};
  }

  bool renders() const { return renderer_ != nullptr; }
  const render::CameraModel& camera() const { return camera_; }

  // Renders the frame at X_WR (when this perception renders) into input `slot`; `view` points
  // at the renderer's buffers, valid until the next Capture.
  void Capture(const Eigen::Isometry3d& X_WR, const scenes::CameraSpec& spec, const State& state,
               std::uint64_t frame_seed, int slot, FrameView& view, double& render_ms) {
    if (!renderer_) return;
    const auto start = Clock::now();
    const render::Frame& frame =
        renderer_->Render(camera_, X_WR * spec.X_RC(), state.X_WO, Mix(frame_seed, 0), outputs_);
    detector::DetectorInput& input = input_[slot];
    if (needs_.color) {
      if (double_buffered_)
        frame.bgr.copyTo(input.bgr);
      else
        input.bgr = frame.bgr;  // read before the next frame is rendered over it
    }
    if (needs_.truth) cv::compare(frame.labels, render::kLabelTransparent, input.truth, cv::CMP_EQ);
    render_ms += MsSince(start);
    if (outputs_.color) view.bgr = &frame.bgr;
    if (outputs_.labels) {
      view.labels = &frame.labels;
      view.instance = &frame.instance;
    }
  }

  // Detects in the frame captured in `slot`. The detection is valid until the next Detect.
  const detector::Detection* Detect(int slot, std::uint64_t frame_seed, double& detect_ms) {
    const auto start = Clock::now();
    detection_ = detector_->Detect(input_[slot], Mix(frame_seed, 1));
    detect_ms += MsSince(start);
    return &detection_;
  }

 private:
  bool double_buffered_;
  render::CameraModel camera_;
  render::Outputs outputs_;
  detector::GlassDetector* detector_ = nullptr;
  detector::DetectorNeeds needs_;
  render::Renderer* renderer_ = nullptr;
  detector::DetectorInput input_[2];
  detector::Detection detection_;
};

// What the controller reads of one camera frame besides the detection: the robot at the
// shutter (for the trajectory), its odometry and the range sensor's scan taken with the frame.
struct Shot {
  long step = 0;  // physics steps before the shutter
  double t = 0.0;
  scenes::Pose2 pose;
  controller::Pose odometry;
  Eigen::Vector2d goal = Eigen::Vector2d::Zero();  // in the odometry frame
  controller::RangeScan range;
};

// An episode's clock in physics steps.
struct Steps {
  long per_frame = 1;  // between camera frames
  long latency = 0;    // from a frame's capture to its command taking effect
  long max = 1;        // the time limit
  double limit_s = 0;  // the time limit in seconds, as given
};

Steps StepsOf(const scenes::Scene& scene, const EpisodeOptions& options) {
  const double rate =
      options.camera_rate_hz > 0 ? options.camera_rate_hz : scene.robot.camera.rate_hz;
  const double t_max = options.max_time_s > 0 ? options.max_time_s : scene.time_limit_s;
  if (!(rate > 0) || !std::isfinite(rate))
    throw Error(scene.source_path + ": robot.camera.rate_hz = " + std::to_string(rate) +
                " must be > 0");
  if (!(t_max > 0) || !std::isfinite(t_max))
    throw Error(scene.source_path + ": time_limit_s = " + std::to_string(t_max) + " must be > 0");
  const double dt = 1.0 / options.world.step_hz;
  return {std::max(1L, std::lround(1.0 / (rate * dt))), std::lround(options.latency_s / dt),
          std::max(1L, std::lround(t_max / dt)), t_max};
}

constexpr EnumNames<Outcome, 3> kOutcomes{{
    {Outcome::kGoal, "goal"},
    {Outcome::kCollision, "collision"},
    {Outcome::kTimeout, "timeout"},
}};

std::string Fixed(double value, int digits) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*f", digits, value);
  return buffer;
}

}  // namespace

std::string ToString(Outcome outcome) { return EnumName(kOutcomes, outcome); }

void CheckAgent(const Agent& agent) {
  detector::ParseDetectorName(agent.detector);
  controller::CheckControllerName(agent.controller);
}

Outcome OutcomeFromString(const std::string& text) {
  return EnumFromName(kOutcomes, text, "outcome");
}

void EpisodeOptions::Validate() const {
  const OptionCheck require{"episode"};
  require(std::isfinite(max_time_s) && max_time_s >= 0, "max_time_s", ">= 0", max_time_s);
  require(std::isfinite(camera_rate_hz) && camera_rate_hz >= 0, "camera_rate_hz", ">= 0",
          camera_rate_hz);
  require(std::isfinite(latency_s) && latency_s >= 0 && latency_s <= 1, "latency_s", "in [0, 1]",
          latency_s);
  require(width >= 0 && width <= 8192, "width", "in [0, 8192]", width);
  require(height >= 0 && height <= 8192, "height", "in [0, 8192]", height);
  require(threads >= 1 && threads <= 64, "threads", "in [1, 64]", threads);
  world.Validate();
  controller.Validate();
  planner.Validate();
  detector::Options used = detector;  // as the episode runs it: `threads` above wins
  used.threads = threads;
  used.Validate();
  render.Validate();
}

EpisodeResult RunEpisode(const scenes::Scene& scene, const Agent& agent, std::uint64_t seed,
                         const EpisodeOptions& options, const FrameCallback& on_frame) {
  return EpisodeRunner().Run(scene, agent, seed, options, on_frame);
}

bool OverlapsFrames(const scenes::Scene& scene, const EpisodeOptions& options) {
  // A command that takes effect no sooner than the next frame is not needed by the physics
  // before it, so its frame's detection can run while the world moves on and the next frame
  // renders.
  const Steps steps = StepsOf(scene, options);
  return options.overlap_frames && steps.latency >= steps.per_frame;
}

struct EpisodeRunner::Impl {
  Shared shared;
  double setup_ms = 0.0;
};

EpisodeRunner::EpisodeRunner() : impl_(std::make_unique<Impl>()) {}
EpisodeRunner::~EpisodeRunner() = default;
double EpisodeRunner::last_setup_ms() const { return impl_->setup_ms; }

EpisodeResult EpisodeRunner::Run(const scenes::Scene& scene, const Agent& agent, std::uint64_t seed,
                                 const EpisodeOptions& options, const FrameCallback& on_frame) {
  CheckAgent(agent);
  options.Validate();
  const auto wall_start = Clock::now();
  const scenes::CameraSpec& camera = scene.robot.camera;
  const Steps steps = StepsOf(scene, options);
  const long steps_per_frame = steps.per_frame, latency_steps = steps.latency,
             max_steps = steps.max;
  const double t_max = steps.limit_s;

  World world(scene, options.world, Mix(seed, 100));
  // the planner plans for the robot it drives: the footprint of its chassis and wheels
  controller::PlannerOptions planner = options.planner;
  {
    double front = 0, rear = 0, half_width = 0;
    for (const Eigen::Vector2d& p : world.RobotFootprint()) {
      front = std::max(front, p.x());
      rear = std::max(rear, -p.x());
      half_width = std::max(half_width, std::abs(p.y()));
    }
    planner.footprint_front_m = front;
    planner.footprint_rear_m = rear;
    planner.footprint_half_width_m = half_width;
  }
  const std::unique_ptr<controller::Controller> control =
      controller::MakeController(agent.controller, options.controller, planner);
  const bool overlap = !on_frame && OverlapsFrames(scene, options);
  Perception perception(scene, agent.detector, options, static_cast<bool>(on_frame), overlap,
                        impl_->shared);
  impl_->setup_ms = MsSince(wall_start);

  EpisodeResult result;
  result.trajectory.reserve(static_cast<std::size_t>(max_steps / steps_per_frame + 2));
  EpisodeSummary& summary = result.summary;
  summary.scene = scene.name;
  summary.detector = agent.detector;
  summary.controller = agent.controller;
  summary.seed = seed;

  // clearance is tracked for the placed obstacles (and hazards), not for walls
  std::vector<int> tracked;
  for (int i = 0; i < static_cast<int>(scene.objects.size()); ++i)
    if (scene.objects[i].role == scenes::Role::kObstacle && world.IsCollider(i)) {
      tracked.push_back(i);
      summary.min_clearance.push_back(
          {scene.objects[i].name, std::numeric_limits<double>::infinity()});
    }
  auto update_clearance = [&] {
    for (std::size_t k = 0; k < tracked.size(); ++k)
      summary.min_clearance[k].min_clearance_m =
          std::min(summary.min_clearance[k].min_clearance_m, world.Clearance(tracked[k]));
  };
  update_clearance();

  double physics_ms = 0, render_ms = 0, detect_ms = 0, control_ms = 0;
  std::deque<std::pair<long, controller::Command>> pending;  // (step it takes effect, command)
  long step = 0;
  bool done = false;
  std::size_t collisions_seen = 0;
  const Eigen::Vector2d goal = scene.goal.position;

  auto finish = [&](Outcome outcome, std::string message) {
    summary.outcome = outcome;
    summary.message = std::move(message);
    done = true;
  };

  // the range sensor reads with every camera frame (bearings fixed, ranges per frame)
  const scenes::RangeSensorSpec& sensor = scene.robot.range_sensor;
  // what the controller knows of its sensors: the camera model and mount, the laser's mount
  controller::Observation observation;
  {
    const render::CameraModel& model = perception.camera();
    controller::CameraGeometry& geometry = observation.camera;
    geometry.width = model.width;
    geometry.height = model.height;
    geometry.fx = model.fx;
    geometry.fy = model.fy;
    geometry.cx = model.cx;
    geometry.cy = model.cy;
    geometry.X_RC = camera.X_RC();
    observation.laser.p_RL = {sensor.mount_x, 0.0};
    observation.laser.max_range_m = sensor.max_range_m;
  }
  Shot shots[2];
  for (Shot& shot : shots)
    for (int ray = 0; sensor.enabled && ray < sensor.rays; ++ray)
      shot.range.bearing_rad.push_back(sensor.Bearing(ray));

  // frame n: captured (rendered, scanned) at t_n, detected, turned into a command; then the
  // physics runs to t_(n+1). Overlapped, frame n is detected and its command decided on the
  // worker while the physics runs and frame n+1 is captured, and the command is queued after
  // that (it takes effect at t_(n+1) or later either way).
  const detector::Detection* detection = nullptr;
  FrameView view;
  auto capture = [&](int frame) {
    Shot& shot = shots[frame % 2];
    const State& state = world.state();
    shot.step = step;
    shot.t = state.t;
    shot.pose = state.pose;
    shot.odometry = {state.odometry.x, state.odometry.y, state.odometry.yaw};
    // the goal in the odometry frame, as a localised robot knows it: X_OW = X_OR X_RW
    const Eigen::Rotation2Dd R_OW(state.odometry.yaw - state.pose.yaw);
    shot.goal = Eigen::Vector2d(state.odometry.x, state.odometry.y) +
                R_OW * (goal - Eigen::Vector2d(state.pose.x, state.pose.y));
    view = FrameView{};
    view.index = frame;
    view.t = state.t;
    view.state = &state;
    perception.Capture(state.X_WR, camera, state, Mix(seed, 1000 + frame), frame % 2, view,
                       render_ms);
    const auto start = Clock::now();
    if (sensor.enabled) shot.range.range_m = world.RangeScan();  // Bullet ray casts: physics time
    physics_ms += MsSince(start);
  };
  auto detect = [&](int frame) {
    detection = perception.Detect(frame % 2, Mix(seed, 1000 + frame), detect_ms);
  };
  // the controller's command for a frame's shot and detection; reads nothing the physics or the
  // next capture writes, so overlapped it runs on the worker after the detection
  controller::Command command;
  auto decide = [&](const Shot& shot) {
    const auto start = Clock::now();
    observation.t = shot.t;
    observation.odometry = shot.odometry;
    observation.goal = shot.goal;
    observation.detection = detection;
    observation.scan = sensor.enabled ? &shot.range : nullptr;
    command = control->Step(observation);
    control_ms += MsSince(start);
  };
  // the command queued to take effect after the latency, and the frame's record
  auto issue_command = [&](const Shot& shot) {
    pending.emplace_back(shot.step + latency_steps, command);

    TrajectoryRow row;
    row.t = shot.t;
    row.x = shot.pose.x;
    row.y = shot.pose.y;
    row.yaw = shot.pose.yaw;
    row.v = command.v;
    row.omega = command.omega;
    row.state = control->StateName();
    row.highlighted = detection ? detection->HighlightedCount() : 0;
    row.odom_x = shot.odometry.x;
    row.odom_y = shot.odometry.y;
    row.odom_yaw = shot.odometry.yaw;
    if (row.highlighted > 0) ++summary.highlighted_frames;
    result.trajectory.push_back(row);
    ++summary.frames;
    if (on_frame) {
      view.detection = detection;
      view.range = sensor.enabled ? &shot.range : nullptr;
      view.controller = control.get();
      view.command = command;
      on_frame(view);
    }
  };

  // declared last: whatever ends the episode (an error too), it first waits for the frame it
  // may be detecting, while everything that detection reads still exists
  std::optional<internal::FrameWorker> worker;
  if (overlap && perception.renders()) worker.emplace();
  capture(0);
  for (int frame = 0; !done; ++frame) {
    const Shot& shot = shots[frame % 2];
    if (worker) {
      worker->Start([&detect, &decide, &shot, frame] {
        detect(frame);
        decide(shot);
      });
    } else {
      detect(frame);
      decide(shot);
      issue_command(shot);
    }

    auto start = Clock::now();
    for (long i = 0; i < steps_per_frame && !done; ++i) {
      while (!pending.empty() && pending.front().first <= step) {
        world.SetCommand(pending.front().second.v, pending.front().second.omega);
        pending.pop_front();
      }
      const Eigen::Vector2d before(world.state().pose.x, world.state().pose.y);
      world.Step();
      ++step;
      const State& now = world.state();
      summary.path_length_m += (Eigen::Vector2d(now.pose.x, now.pose.y) - before).norm();
      update_clearance();

      if (now.collisions.size() > collisions_seen) {
        collisions_seen = now.collisions.size();
        if (!options.continue_after_collision) {
          const CollisionEvent& e = now.collisions.back();
          finish(Outcome::kCollision, std::string(e.hazard ? "entered " : "hit ") + e.obstacle);
          break;
        }
      }
      if ((Eigen::Vector2d(now.pose.x, now.pose.y) - goal).norm() <= scene.goal.radius) {
        finish(Outcome::kGoal, now.collisions.empty()
                                   ? "reached the goal"
                                   : "reached the goal after " +
                                         std::to_string(now.collisions.size()) + " collision(s)");
      } else if (now.anomalies.nan_state > 0) {
        finish(Outcome::kTimeout, "aborted: the robot state became NaN");
      } else if (step >= max_steps) {
        finish(Outcome::kTimeout, "time limit of " + Fixed(t_max, 1) + " s reached");
      }
    }
    physics_ms += MsSince(start);

    if (!done) capture(frame + 1);
    if (worker) {
      worker->Wait();
      issue_command(shot);
    }
  }

  const State& final_state = world.state();
  summary.time_s = final_state.t;
  summary.collisions = final_state.collisions;
  summary.anomalies = final_state.anomalies;
  const double frames = std::max(1, summary.frames);
  summary.timing_ms = {physics_ms / frames, render_ms / frames, detect_ms / frames,
                       control_ms / frames};
  summary.wall_s = std::chrono::duration<double>(Clock::now() - wall_start).count();
  summary.real_time_factor = summary.wall_s > 0 ? summary.time_s / summary.wall_s : 0.0;
  return result;
}

nlohmann::ordered_json internal::SummaryJson(const EpisodeSummary& s) {
  using json = nlohmann::ordered_json;
  json collisions = json::array();
  for (const CollisionEvent& e : s.collisions)
    collisions.push_back({{"t", e.t},
                          {"obstacle", e.obstacle},
                          {"x", e.point.x()},
                          {"y", e.point.y()},
                          {"impulse", e.impulse},
                          {"hazard", e.hazard}});
  json clearance = json::object();
  for (const ObstacleClearance& c : s.min_clearance)
    clearance[c.obstacle] = std::isfinite(c.min_clearance_m) ? json(c.min_clearance_m) : json();
  json j = {{"scene", s.scene},
            {"detector", s.detector},
            {"controller", s.controller},
            {"seed", s.seed},
            {"outcome", ToString(s.outcome)},
            {"message", s.message},
            {"time_s", s.time_s},
            {"path_length_m", s.path_length_m},
            {"collisions", collisions},
            {"min_clearance_m", clearance},
            {"frames", s.frames},
            {"highlighted_frames", s.highlighted_frames},
            {"timing_ms",
             {{"physics", s.timing_ms.physics},
              {"render", s.timing_ms.render},
              {"detect", s.timing_ms.detect},
              {"control", s.timing_ms.control}}},
            {"wall_s", s.wall_s},
            {"real_time_factor", s.real_time_factor},
            {"anomalies",
             {{"left_world", s.anomalies.left_world}, {"nan_state", s.anomalies.nan_state}}}};
  return j;
}

std::string SummaryToJson(const EpisodeSummary& s) {
  return internal::SummaryJson(s).dump(2) + "\n";
}

std::string TrajectoryToCsv(const std::vector<TrajectoryRow>& trajectory) {
  std::string out = "t,x,y,yaw,v,omega,state,highlighted,odom_x,odom_y,odom_yaw\n";
  for (const TrajectoryRow& r : trajectory) {
    out += Fixed(r.t, 4) + "," + Fixed(r.x, 5) + "," + Fixed(r.y, 5) + "," + Fixed(r.yaw, 5) + "," +
           Fixed(r.v, 4) + "," + Fixed(r.omega, 4) + "," + r.state + "," +
           std::to_string(r.highlighted) + "," + Fixed(r.odom_x, 5) + "," + Fixed(r.odom_y, 5) +
           "," + Fixed(r.odom_yaw, 5) + "\n";
  }
  return out;
}

void WriteEpisode(const std::string& dir, const EpisodeResult& result) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error(dir + ": cannot create the output directory: " + ec.message());
  WriteFileAtomically(std::filesystem::path(dir) / "trajectory.csv",
                      TrajectoryToCsv(result.trajectory));
  WriteFileAtomically(std::filesystem::path(dir) / "summary.json", SummaryToJson(result.summary));
}

}  // namespace glassbot::sim
