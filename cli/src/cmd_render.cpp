// `glassbot render SCENE.yaml`: one camera frame of a scene with its ground truth, written as
// rgb.png, mask.png, labels.png, depth.png, depth_opaque.png and meta.json.
#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "detector_flags.hpp"
#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"
#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/render/robot_view.hpp"
#include "glassbot/scenes/loader.hpp"

namespace glassbot::cli {
namespace {

struct RenderArgs {
  std::string scene;
  std::string pose;  // "x,y,yaw"; empty = the robot's start
  std::string size;  // "WxH"; empty = the scene's camera
  std::uint64_t seed = 0;
  std::string sensor = "clean";
  std::string out = "out/render";
  std::vector<std::string> overrides;  // --option NAME=VALUE
};

std::vector<double> ParseNumbers(const std::string& text, char separator, const char* flag) {
  std::vector<double> values;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, separator)) {
    std::size_t used = 0;
    double value = 0;
    try {
      value = std::stod(item, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !std::isfinite(value))
      throw Error(std::string(flag) + ": '" + text + "' is not a list of numbers");
    values.push_back(value);
  }
  return values;
}

std::string EncodePng(const cv::Mat& image, const std::string& name) {
  std::vector<std::uint8_t> bytes;
  if (!cv::imencode(".png", image, bytes))
    throw Error("render: cannot encode " + name, Error::Kind::kInternal);
  return std::string(bytes.begin(), bytes.end());
}

void Render(const RenderArgs& args) {
  const scenes::Scene scene = scenes::LoadScene(args.scene);

  scenes::Pose2 pose = scene.robot.start;
  if (!args.pose.empty()) {
    const std::vector<double> v = ParseNumbers(args.pose, ',', "--pose");
    if (v.size() != 3) throw Error("--pose: '" + args.pose + "' must be x,y,yaw (m, m, degrees)");
    pose = render::PoseFromDegrees(v[0], v[1], v[2]);
  }
  int width = scene.robot.camera.width, height = scene.robot.camera.height;
  if (!args.size.empty()) {
    const std::vector<double> v = ParseNumbers(args.size, 'x', "--size");
    if (v.size() != 2 || v[0] < 1 || v[1] < 1 || v[0] > render::kMaxImageSide ||
        v[1] > render::kMaxImageSide || v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]))
      throw Error("--size: '" + args.size + "' must be WxH, whole pixels in [1, " +
                  std::to_string(render::kMaxImageSide) + "]");
    width = static_cast<int>(v[0]);
    height = static_cast<int>(v[1]);
  }
  render::Options options;
  try {
    options = render::Options::ForSensor(args.sensor);
  } catch (const Error& e) {
    throw Error(std::string("--sensor: ") + e.what());
  }
  ApplyOverrides("--option", args.overrides, options);
  options.Validate();

  const render::RobotView view = render::ViewFromRobot(scene, pose, width, height);
  const render::CameraModel& camera = view.camera;
  const Eigen::Isometry3d& X_WC = view.X_WC;
  render::Renderer renderer(scene, options);
  const render::Frame& frame = renderer.Render(camera, X_WC, {}, args.seed);

  // encode everything first, so a failure leaves no partial set of files
  const std::filesystem::path out(args.out);
  std::vector<std::pair<std::string, std::string>> files = {
      {"rgb.png", EncodePng(frame.bgr, "rgb.png")},
      {"mask.png", EncodePng(render::TransparentMask(frame.labels), "mask.png")},
      {"labels.png", EncodePng(render::ColorizeLabels(frame.labels), "labels.png")},
      {"depth.png", EncodePng(render::DepthToMillimetres(frame.depth), "depth.png")},
      {"depth_opaque.png",
       EncodePng(render::DepthToMillimetres(frame.depth_opaque), "depth_opaque.png")},
  };
  nlohmann::json meta;
  meta["scene"] = args.scene;
  meta["size"] = {width, height};
  meta["intrinsics"] = {{"fx", camera.fx}, {"fy", camera.fy}, {"cx", camera.cx}, {"cy", camera.cy},
                        {"model", "pinhole, OpenCV convention, no distortion"}};
  meta["robot_pose"] = {{"x", pose.x}, {"y", pose.y}, {"yaw", pose.yaw}};
  std::vector<std::vector<double>> rows(4, std::vector<double>(4));
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) rows[r][c] = X_WC.matrix()(r, c);
  meta["X_WC"] = rows;
  meta["camera_frame"] = "x right, y down, z forward (OpenCV)";
  meta["depth"] = "depth.png: first surface, glass included; depth_opaque.png: first opaque "
                  "surface; z along the optical axis in millimetres (uint16), 0 = no surface";
  meta["mask"] = "255 = a glass surface lies in front of the opaque depth";
  meta["labels"] = "background/structure dark grey, opaque obstacle blue, transparent cyan";
  meta["sensor"] = args.sensor;
  meta["seed"] = args.seed;
  meta["gl"] = renderer.GlVersion();
  meta["timing_ms"] = {{"reflection", frame.timing.reflection_ms},
                       {"opaque", frame.timing.opaque_ms},
                       {"glass", frame.timing.glass_ms},
                       {"readback", frame.timing.readback_ms},
                       {"total", frame.timing.total_ms}};
  files.emplace_back("meta.json", meta.dump(2) + "\n");

  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) throw Error(args.out + ": cannot create the output directory: " + ec.message());
  for (const auto& [name, bytes] : files) WriteFileAtomically(out / name, bytes);
  std::cout << "rendered " << scene.name << " at " << width << "x" << height << " to " << args.out
            << " (" << cv::countNonZero(render::TransparentMask(frame.labels)) * 100.0 /
                           (width * height)
            << " % transparent)\n";
}

}  // namespace

void AddRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render one camera frame of a scene with ground truth");
  cmd->add_option("scene", args->scene, "Scene file (YAML)")->required();
  cmd->add_option("--pose", args->pose, "Robot pose x,y,yaw (m, m, degrees as in scene files); default: the scene's start");
  cmd->add_option("--size", args->size, "Image size WxH; default: the scene's camera");
  cmd->add_option("--seed", args->seed, "Seed of the sensor noise");
  cmd->add_option("--sensor", args->sensor, "Sensor model: clean (default) or webcam");
  cmd->add_option("--out", args->out, "Output directory (default out/render)");
  AddOverrideFlag<render::Options>(*cmd, "--option", "renderer",
                                   "render/include/glassbot/render/renderer.hpp", args->overrides);
  cmd->callback([args] { Render(*args); });
}

}  // namespace glassbot::cli
