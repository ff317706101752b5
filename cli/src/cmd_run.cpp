// `glassbot run SCENE.yaml`: one closed-loop episode; writes summary.json, trajectory.csv and
// optionally video.mp4 and the camera frames, and prints one line with the outcome.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/error.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"
#include "glassbot/sim/episode.hpp"
#include "glassbot/sim/sweep.hpp"
#include "glassbot/sim/video.hpp"

namespace glassbot::cli {
namespace {

struct RunArgs {
  std::string scene;
  std::vector<std::string> detectors;    // --detector (one, or with --sweep the sweep's list)
  std::vector<std::string> controllers;  // --controller (likewise)
  std::uint64_t seed = 1;
  double max_time = 0.0;
  std::string out = "out/run";
  bool video = false;
  bool frames = false;
  int threads = 1;
  bool continue_after_collision = false;
  double latency = 0.0;
  std::string sensor;           // --sensor: clean or webcam; empty = the sweep's, else clean
  double odometry_noise = -1;   // --odometry-noise; < 0 = the sweep's, else 0
  std::string model;
  std::vector<std::string> overrides;             // --option NAME=VALUE
  std::vector<std::string> controller_overrides;  // --controller-option NAME=VALUE
  std::vector<std::string> planner_overrides;     // --planner-option NAME=VALUE
  std::vector<std::string> render_overrides;      // --render-option NAME=VALUE
  std::string sweep;  // replay an episode of a sweep: its varied scene, controller and seed
  int episode = -1;
  bool seed_given = false;
  const CLI::Option* model_flag = nullptr;
};

// The one name of a repeatable flag outside a sweep replay (`fallback` when not given).
std::string OneName(const std::vector<std::string>& names, const std::string& flag,
                    const std::string& fallback) {
  if (names.size() > 1)
    throw Error(flag + ": given " + std::to_string(names.size()) +
                " times; one episode has one (several only with --sweep, as the sweep ran them)");
  return names.empty() ? fallback : names[0];
}

void Run(const RunArgs& args) {
  scenes::Scene scene;
  sim::Agent agent;
  std::uint64_t seed = args.seed;
  sim::EpisodeOptions options;
  if (!args.sweep.empty()) {
    if (!args.scene.empty()) throw Error("run: give a scene file or --sweep, not both");
    if (args.episode < 0) throw Error("run: --sweep needs --episode ID");
    if (args.seed_given) throw Error("run: --sweep --episode fixes the seed; drop --seed");
    // --detector and --controller replace the sweep's lists, as they did when it ran
    sim::Sweep sweep = sim::LoadSweep(args.sweep);
    sim::OverrideAgents(sweep, args.detectors, args.controllers);
    sim::SweepEpisode episode = sim::MakeSweepEpisode(sweep, args.episode);
    scene = std::move(episode.scene);
    agent = episode.agent;
    seed = episode.seed;
    options = sweep.episode;
  } else {
    if (args.scene.empty()) throw Error("run: give a scene file (or --sweep FILE --episode ID)");
    if (args.episode >= 0) throw Error("run: --episode needs --sweep FILE");
    agent.detector = OneName(args.detectors, "--detector", agent.detector);
    agent.controller = OneName(args.controllers, "--controller", agent.controller);
    try {
      detector::ParseDetectorName(agent.detector);
    } catch (const Error& e) {
      throw Error("--detector " + agent.detector + ": " + e.what());
    }
    try {
      controller::CheckControllerName(agent.controller);
    } catch (const Error& e) {
      throw Error("--controller " + agent.controller + ": " + e.what());
    }
    scene = scenes::LoadScene(args.scene);
  }
  DetectorFlags::CheckModelFlag(agent.detector, args.model_flag, "--model");
  if (args.max_time > 0) options.max_time_s = args.max_time;
  options.threads = args.threads;
  // flags add to what a replayed sweep episode sets, never undo it
  options.continue_after_collision |= args.continue_after_collision;
  if (args.latency > 0) options.latency_s = args.latency;
  if (!args.sensor.empty()) options.render = render::Options::ForSensor(args.sensor);
  ApplyOverrides("--render-option", args.render_overrides, options.render);  // over --sensor
  if (args.odometry_noise >= 0) options.world.odometry_noise = args.odometry_noise;
  if (!args.model.empty()) options.model_path = args.model;
  ApplyDetectorOptions(args.overrides, options.detector);
  ApplyOverrides("--controller-option", args.controller_overrides, options.controller);
  ApplyOverrides("--planner-option", args.planner_overrides, options.planner);
  options.Validate();

  const std::filesystem::path out(args.out);
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw Error(args.out + ": cannot create the output directory: " + ec.message());

  sim::FrameCallback on_frame;
  // the video is written under a temporary name and renamed once the episode has finished
  const std::filesystem::path video_path = out / "video.mp4";
  const std::filesystem::path partial = out / "video.partial.mp4";
  std::unique_ptr<sim::EpisodeVideo> video;
  if (args.video) {
    const double fps = scene.robot.camera.rate_hz;
    video = std::make_unique<sim::EpisodeVideo>(partial.string(), scene, fps);
  }
  if (args.video || args.frames) {
    on_frame = [&](const sim::FrameView& view) {
      if (video) video->Add(view);
      if (args.frames) sim::WriteFrameImages((out / "frames").string(), view);
    };
  }
  // overlapped, the detector works beside the renderer, whose rasteriser threads would only
  // compete with it: llvmpipe rasterises in the rendering thread then (measured faster)
  if (!on_frame && sim::OverlapsFrames(scene, options)) render::UseWorkerThreadRasterisation(2);
  const sim::EpisodeResult result = sim::RunEpisode(scene, agent, seed, options, on_frame);
  sim::WriteEpisode(out.string(), result);
  if (video) {
    video->Close();
    std::filesystem::rename(partial, video_path);
  }

  const sim::EpisodeSummary& s = result.summary;
  std::printf(
      "%s: %s %s/%s seed %llu, %s after %.1f s, %zu collision(s), path %.2f m, %d frames, "
      "%.1fx real time -> %s\n",
      sim::ToString(s.outcome).c_str(), s.scene.c_str(), s.detector.c_str(), s.controller.c_str(),
      static_cast<unsigned long long>(s.seed), s.message.c_str(), s.time_s, s.collisions.size(),
      s.path_length_m, s.frames, s.real_time_factor, args.out.c_str());
}

}  // namespace

void AddRunCommand(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run one closed-loop episode in a scene");
  cmd->add_option("scene", args->scene, "Scene file (YAML)");
  cmd->add_option("--detector", args->detectors,
                  DetectorFlagHelp() + "; default crba. With --sweep: replaces the sweep's list");
  cmd->add_option("--controller", args->controllers,
                  "Controller: " + controller::ControllerChoices() +
                      " (turn = Algorithm 1, the turn maneuver; planner = the local planner on a "
                      "floor grid from camera and laser); default turn. With --sweep: replaces "
                      "the sweep's list");
  CLI::Option* seed =
      cmd->add_option(
             "--seed", args->seed,
             "Seed of the episode: the camera's noise (--sensor webcam), the odometry's "
             "(--odometry-noise) and crba's random draws; without noise, net, truth and none "
             "drive every seed alike")
          ->capture_default_str();
  cmd->add_option("--sweep", args->sweep,
                  "Replay an episode of this sweep file (its scene, detector, controller, seed)");
  cmd->add_option("--episode", args->episode, "Episode id in the sweep (see its report)");
  cmd->add_option("--max-time", args->max_time,
                  "Simulated time limit in seconds (0 = the scene's time_limit_s)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--out", args->out, "Output directory")->capture_default_str();
  cmd->add_flag("--video", args->video, "Write video.mp4: camera view with regions beside the map");
  cmd->add_flag("--frames", args->frames,
                "Write the camera frames as frames/images/*.png and frames/masks/*.png");
  cmd->add_option("--threads", args->threads, "Detector threads")
      ->check(CLI::Range(1, 64))
      ->capture_default_str();
  cmd->add_flag("--continue-after-collision", args->continue_after_collision,
                "Keep driving after the first collision");
  cmd->add_option("--latency", args->latency,
                  "Capture-to-actuation delay of commands (s); from one camera period on, each "
                  "frame is detected while the next renders")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--sensor", args->sensor,
                  "Camera sensor model: clean (default: pixels as rendered) or webcam (noise, "
                  "lens blur, vignetting; seeded by --seed)")
      ->check(CLI::IsMember(render::Options::SensorNames()));
  cmd->add_option("--odometry-noise", args->odometry_noise,
                  "Relative std of each wheel-angle increment of the odometry, [0, 0.5] "
                  "(default 0: exact odometry; seeded by --seed)")
      ->check(CLI::Range(0.0, 0.5));
  args->model_flag = cmd->add_option("--model", args->model,
                                     "Reward model file for crba (default: the shipped one)");
  AddDetectorOptionFlag(*cmd, args->overrides);
  AddOverrideFlag<controller::TurnOptions>(*cmd, "--controller-option", "turn-maneuver",
                                           "controller/include/glassbot/controller/turn.hpp",
                                           args->controller_overrides);
  AddOverrideFlag<controller::PlannerOptions>(
      *cmd, "--planner-option", "local-planner",
      "controller/include/glassbot/controller/planner_options.hpp; the footprint is the scene "
      "robot's",
      args->planner_overrides);
  AddOverrideFlag<render::Options>(*cmd, "--render-option", "renderer",
                                   "render/include/glassbot/render/renderer.hpp; applied over "
                                   "--sensor",
                                   args->render_overrides);
  cmd->callback([args, seed] {
    args->seed_given = seed->count() > 0;
    Run(*args);
  });
}

}  // namespace glassbot::cli
