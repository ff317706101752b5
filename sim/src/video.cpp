// The run video: detector overlay beside a top-down map (footprints, goal, path, robot, and for
// the planner its grid, its path and the arc it chose).
#include "glassbot/sim/video.hpp"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "footprint.hpp"
#include "glassbot/controller/planner.hpp"
#include "glassbot/detector/detector.hpp"
#include "glassbot/error.hpp"
#include "glassbot/render/renderer.hpp"

namespace glassbot::sim {
namespace {

constexpr double kMapMargin = 0.5;    // m around what the map shows

std::vector<Eigen::Vector3d> WorldVertices(const scenes::Object& object,
                                           const Eigen::Isometry3d& X_WO) {
  std::vector<Eigen::Vector3d> p_W;
  if (!object.mesh) return p_W;
  p_W.reserve(object.mesh->positions.size());
  for (const Eigen::Vector3f& p : object.mesh->positions) p_W.push_back(X_WO * p.cast<double>());
  return p_W;
}

bool IsFloor(const scenes::Object& object, const std::vector<Eigen::Vector3d>& p_W) {
  if (object.role != scenes::Role::kStructure) return false;
  double z_max = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : p_W) z_max = std::max(z_max, p.z());
  return z_max <= internal::kFloorLevel;
}

}  // namespace

struct EpisodeVideo::Impl {
  const scenes::Scene& scene;
  std::string path;
  double fps;
  cv::VideoWriter writer;
  std::vector<cv::Point2d> path_W;
  Eigen::AlignedBox2d bounds;
  int count = 0;

  Impl(const std::string& p, const scenes::Scene& s, double f) : scene(s), path(p), fps(f) {
    // the map shows every non-floor footprint, the start and the goal
    for (const scenes::Object& object : scene.objects) {
      const auto p_W = WorldVertices(object, object.pose.ToIsometry());
      if (object.physics == scenes::Physics::kNone && object.role == scenes::Role::kStructure)
        continue;
      if (IsFloor(object, p_W)) continue;
      for (const Eigen::Vector3d& q : p_W) bounds.extend(q.head<2>());
    }
    bounds.extend(Eigen::Vector2d(scene.robot.start.x, scene.robot.start.y));
    bounds.extend(scene.goal.position);
    bounds.min().array() -= kMapMargin;
    bounds.max().array() += kMapMargin;
  }

  // world (x, y) to map pixels: x right, y up
  cv::Point ToPixel(const Eigen::Vector2d& p_W, double scale, int height) const {
    return {static_cast<int>(std::lround((p_W.x() - bounds.min().x()) * scale)),
            static_cast<int>(std::lround(height - 1 - (p_W.y() - bounds.min().y()) * scale))};
  }

  cv::Mat Map(const FrameView& view, int height) const {
    const Eigen::Vector2d extent = bounds.sizes();
    const double scale = (height - 1) / extent.y();
    const int width = std::max(height / 2, static_cast<int>(std::ceil(extent.x() * scale)) + 1);
    const double fit = std::min(scale, (width - 1) / extent.x());
    cv::Mat map(height, width, CV_8UC3, cv::Scalar(245, 245, 245));
    const State& state = *view.state;
    // the planner's grid and plan are in its odometry frame: X_WO = X_WR X_OR^-1 (true pose
    // and odometry of this frame)
    const auto* planner = dynamic_cast<const controller::Planner*>(view.controller);
    const Eigen::Rotation2Dd R_WO(state.pose.yaw - state.odometry.yaw);
    const Eigen::Vector2d p_WR(state.pose.x, state.pose.y), p_OR(state.odometry.x, state.odometry.y);
    auto to_world = [&](const Eigen::Vector2d& p_O) { return Eigen::Vector2d(p_WR + R_WO * (p_O - p_OR)); };
    if (planner) DrawGrid(map, planner->grid(), to_world, fit, height, /*occupied=*/false);
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const scenes::Object& object = scene.objects[i];
      if (object.physics == scenes::Physics::kNone && object.role == scenes::Role::kStructure)
        continue;
      const Eigen::Isometry3d X_WO =
          i < state.X_WO.size() ? state.X_WO[i] : object.pose.ToIsometry();
      const auto p_W = WorldVertices(object, X_WO);
      if (p_W.empty() || IsFloor(object, p_W)) continue;
      std::vector<cv::Point> poly;
      for (const Eigen::Vector2d& q : internal::ConvexHull(p_W))
        poly.push_back(ToPixel(q, fit, height));
      cv::Scalar color(110, 110, 110);                                        // opaque
      if (object.role == scenes::Role::kStructure) color = cv::Scalar(60, 60, 60);
      if (scene.IsTransparent(object)) color = cv::Scalar(230, 170, 60);      // glass: blue
      if (object.physics == scenes::Physics::kHazard) color = cv::Scalar(200, 200, 0);  // cyan
      if (poly.size() >= 3) cv::fillConvexPoly(map, poly, color, cv::LINE_AA);
      else if (poly.size() == 2) cv::line(map, poly[0], poly[1], color, 2, cv::LINE_AA);
    }
    cv::circle(map, ToPixel(scene.goal.position, fit, height),
               std::max(2, static_cast<int>(scene.goal.radius * fit)), cv::Scalar(60, 170, 60), 2,
               cv::LINE_AA);
    for (std::size_t k = 1; k < path_W.size(); ++k)
      cv::line(map, ToPixel({path_W[k - 1].x, path_W[k - 1].y}, fit, height),
               ToPixel({path_W[k].x, path_W[k].y}, fit, height), cv::Scalar(40, 40, 220), 2,
               cv::LINE_AA);
    if (planner) {
      // marked cells over the true footprints; the path towards the goal; the chosen arc
      DrawGrid(map, planner->grid(), to_world, fit, height, /*occupied=*/true);
      auto polyline = [&](const std::vector<Eigen::Vector2d>& p_O, const cv::Scalar& color) {
        for (std::size_t k = 1; k < p_O.size(); ++k)
          cv::line(map, ToPixel(to_world(p_O[k - 1]), fit, height),
                   ToPixel(to_world(p_O[k]), fit, height), color, 1, cv::LINE_AA);
      };
      polyline(planner->path(), cv::Scalar(200, 60, 200));  // magenta
      std::vector<Eigen::Vector2d> arc{p_OR};
      for (const controller::Pose& pose : planner->arc()) arc.emplace_back(pose.x, pose.y);
      polyline(arc, cv::Scalar(0, 140, 255));  // orange
    }
    for (const CollisionEvent& e : state.collisions)
      cv::drawMarker(map, ToPixel(e.point.head<2>(), fit, height), cv::Scalar(0, 0, 255),
                     cv::MARKER_TILTED_CROSS, 12, 2);
    // the robot: its laser rays where it has a scanner, its footprint and heading
    const Eigen::Vector2d p(state.pose.x, state.pose.y);
    const Eigen::Vector2d h(std::cos(state.pose.yaw), std::sin(state.pose.yaw));
    const Eigen::Vector2d l(-h.y(), h.x());
    if (view.range) {
      const Eigen::Vector2d mount = p + scene.robot.range_sensor.mount_x * h;
      for (std::size_t i = 0; i < view.range->range_m.size(); ++i) {
        const double a = state.pose.yaw + view.range->bearing_rad[i];
        const Eigen::Vector2d end = mount + view.range->range_m[i] * Eigen::Vector2d(std::cos(a), std::sin(a));
        cv::line(map, ToPixel(mount, fit, height), ToPixel(end, fit, height), cv::Scalar(60, 170, 60), 1,
                 cv::LINE_AA);
      }
    }
    const double half_l = scene.robot.chassis_size.x() / 2, half_w = scene.robot.track_width / 2;
    std::vector<cv::Point> robot;
    for (auto [a, b] : {std::pair{1, 1}, std::pair{1, -1}, std::pair{-1, -1}, std::pair{-1, 1}})
      robot.push_back(ToPixel(p + a * half_l * h + b * half_w * l, fit, height));
    cv::polylines(map, robot, true, cv::Scalar(20, 20, 20), 2, cv::LINE_AA);
    cv::line(map, ToPixel(p, fit, height), ToPixel(p + 2 * half_l * h, fit, height),
             cv::Scalar(20, 20, 20), 2, cv::LINE_AA);
    return map;
  }

  // The grid's free cells (a light tint), or its occupied ones (glass dark blue, laser black),
  // each a square at its centre.
  template <typename ToWorld>
  void DrawGrid(cv::Mat& map, const controller::OccupancyGrid& grid, const ToWorld& to_world,
                double scale, int height, bool occupied) const {
    const int half = std::max(1, static_cast<int>(std::lround(grid.resolution() * scale / 2)));
    for (int j = 0; j < grid.cells(); ++j)
      for (int i = 0; i < grid.cells(); ++i) {
        const controller::CellState cell = grid.State(i, j);
        if (cell != (occupied ? controller::CellState::kOccupied : controller::CellState::kFree))
          continue;
        cv::Scalar color(225, 240, 225);  // free: a pale green
        if (occupied) {
          const bool glass = grid.LogOdds(controller::Layer::kGlass, i, j) >=
                             grid.LogOdds(controller::Layer::kLaser, i, j);
          color = glass ? cv::Scalar(140, 50, 0) : cv::Scalar(0, 0, 0);
        }
        const cv::Point c = ToPixel(to_world(grid.CellCentre(i, j)), scale, height);
        cv::rectangle(map, c - cv::Point(half, half), c + cv::Point(half - 1, half - 1), color,
                      cv::FILLED);
      }
  }

  void Add(const FrameView& view) {
    GLASSBOT_CHECK(view.bgr != nullptr && !view.bgr->empty() && view.state != nullptr);
    path_W.emplace_back(view.state->pose.x, view.state->pose.y);
    cv::Mat camera = view.detection ? detector::DrawOverlay(*view.bgr, *view.detection)
                                    : view.bgr->clone();
    // small frames are scaled up so the video is readable
    const int zoom = std::max(1, 480 / camera.rows);
    if (zoom > 1) cv::resize(camera, camera, {}, zoom, zoom, cv::INTER_NEAREST);
    char text[160];
    std::snprintf(text, sizeof text, "t %.1f s  %s  v %.2f  w %+.2f", view.t,
                  view.controller ? view.controller->StateName().c_str() : "", view.command.v,
                  view.command.omega);
    cv::putText(camera, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(0, 0, 0), 3,
                cv::LINE_AA);
    cv::putText(camera, text, {8, 22}, cv::FONT_HERSHEY_SIMPLEX, 0.6, cv::Scalar(255, 255, 255), 1,
                cv::LINE_AA);
    cv::Mat map = Map(view, camera.rows);
    cv::Mat picture;
    cv::hconcat(camera, map, picture);
    // codecs want even dimensions
    if (picture.cols % 2) cv::copyMakeBorder(picture, picture, 0, 0, 0, 1, cv::BORDER_REPLICATE);
    if (!writer.isOpened()) Open(picture.size());
    writer.write(picture);
    ++count;
  }

  void Open(const cv::Size& size) {
    for (const char* codec : {"avc1", "mp4v"}) {
      writer.open(path, cv::CAP_FFMPEG,
                  cv::VideoWriter::fourcc(codec[0], codec[1], codec[2], codec[3]), fps, size);
      if (writer.isOpened()) return;
    }
    throw Error(path + ": cannot open a video writer (tried avc1 and mp4v through FFmpeg)",
                Error::Kind::kInternal);
  }
};

EpisodeVideo::EpisodeVideo(const std::string& path, const scenes::Scene& scene, double fps)
    : impl_(std::make_unique<Impl>(path, scene, fps)) {
  GLASSBOT_CHECK(fps > 0);
  // fail before the episode runs when the directory is not writable
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty() && !std::filesystem::is_directory(parent, ec))
    throw Error(path + ": the directory does not exist");
}

EpisodeVideo::~EpisodeVideo() { Close(); }

void EpisodeVideo::Add(const FrameView& view) { impl_->Add(view); }
void EpisodeVideo::Close() {
  if (impl_ && impl_->writer.isOpened()) impl_->writer.release();
}
int EpisodeVideo::frames() const { return impl_->count; }

void WriteFrameImages(const std::string& dir, const FrameView& view) {
  GLASSBOT_CHECK(view.bgr != nullptr && view.labels != nullptr);
  const std::filesystem::path root(dir);
  std::error_code ec;
  std::filesystem::create_directories(root / "images", ec);
  std::filesystem::create_directories(root / "masks", ec);
  if (ec) throw Error(dir + ": cannot create the frame directories: " + ec.message());
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", view.index);
  const cv::Mat mask = *view.labels == render::kLabelTransparent;  // 255 where glass
  if (!cv::imwrite((root / "images" / name).string(), *view.bgr) ||
      !cv::imwrite((root / "masks" / name).string(), mask))
    throw Error((root / name).string() + ": cannot write the frame images");
}

}  // namespace glassbot::sim
