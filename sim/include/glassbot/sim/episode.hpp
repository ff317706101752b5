// One closed-loop episode: the camera renders at its own rate from the robot, a detector finds
// the glass, a controller turns away, Bullet moves the robot; the result is a summary (outcome,
// collisions, clearances, timing) and a per-frame trajectory.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "glassbot/controller/controller.hpp"
#include "glassbot/controller/planner_options.hpp"
#include "glassbot/controller/turn.hpp"
#include "glassbot/detector/detection.hpp"
#include "glassbot/detector/options.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/scene.hpp"
#include "glassbot/sim/world.hpp"

namespace glassbot::sim {

enum class Outcome {
  kGoal,       // the robot origin came within the goal radius
  kCollision,  // it touched an obstacle or entered a hazard (first event ends the episode
               // unless continue_after_collision)
  kTimeout,    // the time limit passed first (or the run was aborted by an anomaly, see message)
};
std::string ToString(Outcome outcome);
Outcome OutcomeFromString(const std::string& text);  // throws Error naming the value

// What drives an episode, perception and control named apart: any detector with any controller.
struct Agent {
  std::string detector = "crba";    // a detector name (detector::ParseDetectorName)
  std::string controller = "turn";  // a controller name (controller::ControllerChoices)
};
// Both names of `agent`, as controller::CheckControllerName and detector::ParseDetectorName
// check them.
void CheckAgent(const Agent& agent);

struct EpisodeOptions {
  double max_time_s = 0.0;        // s, >= 0: simulated time limit; 0 = the scene's time_limit_s
  bool continue_after_collision = false;  // keep going after the first collision (to the goal/limit)
  double camera_rate_hz = 0.0;    // Hz, >= 0: camera and control rate; 0 = the scene's camera rate
  double latency_s = 0.0;         // s, [0, 1]: capture-to-actuation delay of each command
  // With a latency of at least one camera period, detect each frame and decide its command on
  // a thread of its own while the physics and the next frame's rendering go on (the results are
  // the same either way; off, or with a frame callback, every frame runs in order on the
  // calling thread).
  bool overlap_frames = true;
  int width = 0, height = 0;      // px, >= 0: camera resolution; 0 = the scene's camera
  int threads = 1;                // [1, 64]: detector threads (results identical for any value)
  std::string model_path;         // reward model for crba; empty = detector::DefaultModelPath()
  WorldOptions world;             // physics
  controller::TurnOptions controller;  // the turn maneuver
  // The local planner. Its footprint fields are set from the scene's robot (the chassis and
  // the wheels) when an episode runs: the planner plans for the robot it drives.
  controller::PlannerOptions planner;
  detector::Options detector;     // region grid and detector; `threads` above overrides its threads
  render::Options render;         // sensor model of the camera

  void Validate() const;  // throws Error naming the field and the bound it breaks
};

// One row per camera frame, written as trajectory.csv.
struct TrajectoryRow {
  double t = 0.0;                  // s
  double x = 0.0, y = 0.0, yaw = 0.0;  // true robot pose (m, rad)
  double v = 0.0, omega = 0.0;     // the command issued at this frame (m/s, rad/s)
  std::string state;               // the controller's state after this frame (StateName)
  int highlighted = 0;             // highlighted regions in this frame
  // the pose the controller was given: odometry, dead reckoning from the start pose in the same
  // frame as x, y, yaw (equal to them without odometry noise or wheel slip; m, rad)
  double odom_x = 0.0, odom_y = 0.0, odom_yaw = 0.0;
};

struct ObstacleClearance {
  std::string obstacle;            // Scene::objects name (role obstacle, colliders only)
  double min_clearance_m = 0.0;    // smallest footprint distance over the episode (0 = touched)
};

// Mean wall-clock milliseconds per camera frame.
struct StageTiming {
  double physics = 0.0, render = 0.0, detect = 0.0, control = 0.0;
};

struct EpisodeSummary {
  std::string scene;
  std::string detector;
  std::string controller;
  std::uint64_t seed = 0;
  Outcome outcome = Outcome::kTimeout;
  std::string message;             // a sentence on how it ended
  double time_s = 0.0;             // simulated time at the end
  double path_length_m = 0.0;      // true distance driven
  std::vector<CollisionEvent> collisions;
  std::vector<ObstacleClearance> min_clearance;
  int frames = 0;
  int highlighted_frames = 0;      // frames with at least one highlighted region
  StageTiming timing_ms;
  double wall_s = 0.0;             // wall-clock seconds of the whole episode
  double real_time_factor = 0.0;   // time_s / wall_s
  Anomalies anomalies;
};

struct EpisodeResult {
  EpisodeSummary summary;
  std::vector<TrajectoryRow> trajectory;
};

// What one camera frame saw and did, for video and frame writers. Pointers are valid during
// the callback only; `bgr` is null when nothing was rendered.
struct FrameView {
  int index = 0;
  double t = 0.0;
  const cv::Mat* bgr = nullptr;
  const cv::Mat* labels = nullptr;    // render::Label per pixel (CV_8UC1), with bgr
  const cv::Mat* instance = nullptr;  // 0 = none, else 1 + Scene::objects index (CV_16UC1)
  const detector::Detection* detection = nullptr;
  const controller::RangeScan* range = nullptr;    // null without a range sensor
  const State* state = nullptr;
  // the controller after this frame's Step (its state, and for the planner its grid and path)
  const controller::Controller* controller = nullptr;
  controller::Command command;
};
using FrameCallback = std::function<void(const FrameView&)>;

// Runs one episode. A pure function of (scene, agent, seed, options): the trajectory and every
// summary field except the timings are the same on every call. With `on_frame`, every frame is
// rendered (also for a detector that reads no image) and handed to it; it does not change the
// result. Throws Error for a bad agent name, invalid options, a model that does not load or a
// scene the world cannot build. Makes a fresh EpisodeRunner: for many episodes in a row, keep
// one runner instead.
EpisodeResult RunEpisode(const scenes::Scene& scene, const Agent& agent, std::uint64_t seed,
                         const EpisodeOptions& options = {}, const FrameCallback& on_frame = {});

// Whether an episode of `scene` with `options` detects each frame while the next one renders
// (EpisodeOptions::overlap_frames) when no frame callback is given. Throws Error as Run does for
// a camera rate or time limit that is not positive.
bool OverlapsFrames(const scenes::Scene& scene, const EpisodeOptions& options);

// Runs episodes one after another on what they can share: the renderer's GL context, shaders,
// textures and framebuffers (switched to each episode's scene with Renderer::SetScene) and the
// loaded detectors. Each Run gives exactly what RunEpisode gives for the same arguments.
// A runner is used from one thread at a time; one per worker thread.
class EpisodeRunner {
 public:
  EpisodeRunner();
  ~EpisodeRunner();
  EpisodeRunner(const EpisodeRunner&) = delete;
  EpisodeRunner& operator=(const EpisodeRunner&) = delete;

  // As RunEpisode. The scene must stay alive until the next Run (the renderer refers to it).
  EpisodeResult Run(const scenes::Scene& scene, const Agent& agent, std::uint64_t seed,
                    const EpisodeOptions& options = {}, const FrameCallback& on_frame = {});

  // Wall-clock milliseconds the last Run spent before its first frame (world, renderer and
  // detector set-up): what reuse saves shows here.
  double last_setup_ms() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// summary.json as issue 4 lists it (plus message, anomalies, highlighted_frames, wall_s).
std::string SummaryToJson(const EpisodeSummary& summary);
// trajectory.csv: header t,x,y,yaw,v,omega,state,highlighted,odom_x,odom_y,odom_yaw then one
// row per frame.
std::string TrajectoryToCsv(const std::vector<TrajectoryRow>& trajectory);
// Writes DIR/summary.json and DIR/trajectory.csv atomically (creates DIR).
void WriteEpisode(const std::string& dir, const EpisodeResult& result);

}  // namespace glassbot::sim
