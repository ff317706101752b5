// Renders of small in-code scenes, checked on the pixels: geometry against the pinhole model,
// the glass cues the detector reads, ground-truth labels and depth, determinism.
#include "glassbot/render/renderer.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <opencv2/imgproc.hpp>
#include <string>
#include <thread>

#include "glassbot/error.hpp"
#include "glassbot/render/ground_truth.hpp"
#include "test_scenes.hpp"

namespace glassbot::render {
namespace {

using testing::AddBox;
using testing::AddMaterial;
using testing::CameraLookingAlongX;
using testing::StripedRoom;

constexpr int kPaneIndex = 25;  // floor + 24 stripes come first in StripedRoom

int CountEqual(const cv::Mat& image, int value) {
  cv::Mat hits;
  cv::compare(image, cv::Scalar(value), hits, cv::CMP_EQ);
  return cv::countNonZero(hits);
}

TEST(RendererTest, AKnownWorldPointLandsOnThePixelThePinholeModelPredicts) {
  scenes::Scene scene = StripedRoom(false);
  const Eigen::Vector3d p_W(2.0, 0.45, 1.15);
  const int marker = AddBox(scene, "marker", {0.02, 0.02, 0.02}, p_W, AddMaterial(scene, {1, 1, 0}),
                            scenes::Role::kObstacle);
  Renderer renderer(scene);
  // a tilted, turned camera, so that no axis of the image lines up with the world
  Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  X_WC.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
                  X_WC.linear() *
                  Eigen::AngleAxisd(-0.15, Eigen::Vector3d::UnitX()).toRotationMatrix();
  for (const CameraModel& camera :
       {CameraModel::FromFov(320, 240, 60.0), CameraModel::FromFov(640, 480, 75.0)}) {
    const Frame& frame = renderer.Render(camera, X_WC);
    cv::Mat hits;
    cv::compare(frame.instance, cv::Scalar(marker + 1), hits, cv::CMP_EQ);
    const cv::Moments m = cv::moments(hits, true);
    ASSERT_GT(m.m00, 0) << "the marker is not in view";
    const Eigen::Vector2d predicted = camera.Project(X_WC.inverse() * p_W);
    EXPECT_NEAR(m.m10 / m.m00, predicted.x(), 1.0) << camera.width;
    EXPECT_NEAR(m.m01 / m.m00, predicted.y(), 1.0) << camera.width;
  }
}

TEST(RendererTest, ThePaneMaskMatchesItsProjectedOutline) {
  const scenes::Scene scene = StripedRoom(true);
  Renderer renderer(scene);
  const CameraModel camera = CameraModel::FromFov(320, 240, 60.0);
  Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  X_WC.translation().y() = 0.3;
  const Frame& frame = renderer.Render(camera, X_WC);
  const cv::Mat mask = TransparentMask(frame.labels);

  // silhouette of the pane box: convex hull of its eight projected corners
  const scenes::Object& pane = scene.objects[kPaneIndex];
  std::vector<cv::Point2f> corners;
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d corner(i & 1 ? 0.5 : -0.5, i & 2 ? 0.5 : -0.5, i & 4 ? 0.5 : -0.5);
    const Eigen::Vector2d uv =
        camera.Project(X_WC.inverse() * (pane.pose.ToIsometry() * corner.cwiseProduct(pane.size)));
    corners.emplace_back(uv.x(), uv.y());
  }
  std::vector<cv::Point2f> hull;
  cv::convexHull(corners, hull);
  std::vector<cv::Point> polygon;
  for (const auto& p : hull) polygon.emplace_back(cvRound(p.x * 16), cvRound(p.y * 16));
  cv::Mat expected = cv::Mat::zeros(mask.size(), CV_8UC1);
  cv::fillConvexPoly(expected, polygon, 255, cv::LINE_8, 4);

  cv::Mat both, either, differ;
  cv::bitwise_and(mask, expected, both);
  cv::bitwise_or(mask, expected, either);
  const double iou = double(cv::countNonZero(both)) / cv::countNonZero(either);
  EXPECT_GT(iou, 0.97);
  // any disagreement is on the outline, never inside
  cv::bitwise_xor(mask, expected, differ);
  cv::Mat inner;
  cv::erode(expected, inner, cv::Mat(), cv::Point(-1, -1), 2);
  cv::bitwise_and(differ, inner, inner);
  EXPECT_EQ(cv::countNonZero(inner), 0);
}

TEST(RendererTest, OnlyTheOutputsAskedForAreFilledAndLabelsMatchAFullRender) {
  const scenes::Scene scene = StripedRoom(true, true);
  Renderer renderer(scene);
  const CameraModel camera = CameraModel::FromFov(160, 120, 60.0);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  const Frame full = [&] {
    const Frame& f = renderer.Render(camera, X_WC);
    return Frame{f.bgr.clone(),   f.labels.clone(),       f.instance.clone(),
                 f.depth.clone(), f.depth_opaque.clone(), f.timing};
  }();
  // labels alone are drawn flat, without shading, and agree pixel for pixel
  const Frame& labels = renderer.Render(camera, X_WC, {}, 0, Outputs::LabelsOnly());
  EXPECT_TRUE(labels.bgr.empty());
  EXPECT_TRUE(labels.depth.empty());
  ASSERT_FALSE(labels.labels.empty());
  EXPECT_EQ(cv::norm(labels.labels, full.labels, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(labels.instance, full.instance, cv::NORM_INF), 0.0);
  EXPECT_GT(CountEqual(labels.labels, kLabelTransparent), 0);
  EXPECT_GT(CountEqual(labels.labels, kLabelOpaque), 0);
  // colour alone is the same image
  const Frame& color = renderer.Render(camera, X_WC, {}, 0, Outputs::ColorOnly());
  EXPECT_TRUE(color.labels.empty());
  EXPECT_EQ(cv::norm(color.bgr, full.bgr, cv::NORM_INF), 0.0);
  const Frame& depth = renderer.Render(camera, X_WC, {}, 0, Outputs{false, false, true});
  EXPECT_EQ(cv::norm(depth.depth, full.depth, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(depth.depth_opaque, full.depth_opaque, cv::NORM_INF), 0.0);
  EXPECT_THROW(renderer.Render(camera, X_WC, {}, 0, Outputs{false, false, false}), Error);
}

struct RegionStats {
  double cr = 0, cb = 0, saturation = 0, michelson = 0;
};

// Means over `mask` of Cr, Cb, HSV saturation, and the local Michelson contrast of Y in 9x9
// patches (the detector's cues, paper section II).
RegionStats Stats(const cv::Mat& bgr, const cv::Mat& mask) {
  cv::Mat ycrcb, hsv, y, y_max, y_min;
  cv::cvtColor(bgr, ycrcb, cv::COLOR_BGR2YCrCb);
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  cv::extractChannel(ycrcb, y, 0);
  cv::Mat kernel = cv::Mat::ones(9, 9, CV_8UC1);
  cv::dilate(y, y_max, kernel);
  cv::erode(y, y_min, kernel);
  cv::Mat num, den, contrast;
  cv::subtract(y_max, y_min, num, cv::noArray(), CV_32F);
  cv::add(y_max, y_min, den, cv::noArray(), CV_32F);
  cv::divide(num, den + 1.0, contrast);
  const cv::Scalar c = cv::mean(ycrcb, mask), s = cv::mean(hsv, mask);
  return {c[1], c[2], s[1], cv::mean(contrast, mask)[0]};
}

TEST(RendererTest, BehindGlassTheDetectorCuesChangeButTheBackgroundStaysRecognisable) {
  const scenes::Scene with = StripedRoom(true), without = StripedRoom(false);
  Renderer glass_renderer(with), clear_renderer(without);
  const CameraModel camera = CameraModel::FromFov(320, 240, 60.0);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  const cv::Mat through = glass_renderer.Render(camera, X_WC).bgr.clone();
  const cv::Mat mask = TransparentMask(glass_renderer.Render(camera, X_WC).labels);
  const cv::Mat open = clear_renderer.Render(camera, X_WC).bgr.clone();
  cv::Mat inside;
  cv::erode(mask, inside, cv::Mat::ones(9, 9, CV_8UC1));
  ASSERT_GT(cv::countNonZero(inside), 2000);

  const RegionStats g = Stats(through, inside), b = Stats(open, inside);
  EXPECT_GT(std::hypot(g.cr - b.cr, g.cb - b.cb), 1.0) << "no Cr/Cb shift";
  EXPECT_LT(g.saturation, 0.85 * b.saturation);
  EXPECT_LT(g.michelson, 0.9 * b.michelson);

  // normalized cross-correlation of 15x15 luminance patches (the detector's NCC cue) inside
  // the pane against the unoccluded view, over the patches that have structure
  cv::Mat y_g, y_b;
  cv::cvtColor(through, y_g, cv::COLOR_BGR2GRAY);
  cv::cvtColor(open, y_b, cv::COLOR_BGR2GRAY);
  double ncc_sum = 0;
  int patches = 0;
  for (int v = 7; v + 8 < inside.rows; v += 4)
    for (int u = 7; u + 8 < inside.cols; u += 4) {
      if (!inside.at<std::uint8_t>(v, u)) continue;
      const cv::Rect patch(u - 7, v - 7, 15, 15);
      cv::Scalar mean, stddev;
      cv::meanStdDev(y_b(patch), mean, stddev);
      if (stddev[0] < 8) continue;
      cv::Mat ncc;
      cv::matchTemplate(y_g(patch), y_b(patch), ncc, cv::TM_CCOEFF_NORMED);
      ncc_sum += ncc.at<float>(0, 0);
      ++patches;
    }
  ASSERT_GT(patches, 50);
  const double mean_ncc = ncc_sum / patches;
  EXPECT_LT(mean_ncc, 0.95) << "the glass does not distort";
  EXPECT_GT(mean_ncc, 0.3) << "the glass destroys the background";
}

TEST(RendererTest, AHighlightAppearsWhereTheLightIsMirroredIntoTheCamera) {
  // camera at (0, 0, 1) facing the pane at x = 2; a lamp at (0, 0.4, 1.6) is mirrored by the
  // pane to (4, 0.4, 1.6), seen through the pane point (2, 0.2, 1.3)
  const auto render = [](const Eigen::Vector3d& lamp_position) {
    scenes::Scene scene = StripedRoom(true);
    scene.objects[kPaneIndex].pose.xyz.z() = 1.2;
    scenes::Light lamp;
    lamp.type = scenes::Light::Type::kPoint;
    lamp.position = lamp_position;
    lamp.intensity = 0.8f;
    scene.lights = {lamp};
    Renderer renderer(scene);
    const Frame& frame =
        renderer.Render(CameraModel::FromFov(320, 240, 60.0), CameraLookingAlongX(1.0));
    cv::Mat hsv, bright;
    cv::cvtColor(frame.bgr, hsv, cv::COLOR_BGR2HSV);
    // near white: bright and unsaturated, inside the pane
    cv::inRange(hsv, cv::Scalar(0, 0, 235), cv::Scalar(180, 40, 255), bright);
    cv::bitwise_and(bright, TransparentMask(frame.labels), bright);
    const cv::Moments m = cv::moments(bright, true);
    return std::pair{m.m00, m.m00 > 0 ? cv::Point2d(m.m10 / m.m00, m.m01 / m.m00) : cv::Point2d()};
  };
  const auto [mirrored_pixels, centre] = render({0.0, 0.4, 1.6});
  EXPECT_GT(mirrored_pixels, 4);
  const CameraModel camera = CameraModel::FromFov(320, 240, 60.0);
  const Eigen::Vector2d expected =
      camera.Project(CameraLookingAlongX(1.0).inverse() * Eigen::Vector3d(2.0, 0.2, 1.3));
  EXPECT_NEAR(centre.x, expected.x(), 6.0);
  EXPECT_NEAR(centre.y, expected.y(), 6.0);
  // the same lamp far to the side and behind the pane mirrors nowhere near the camera
  EXPECT_EQ(render({3.0, -3.0, 0.3}).first, 0);
}

TEST(RendererTest, AnOpaqueBoxIsLabelledOpaqueNeverTransparent) {
  const scenes::Scene scene = StripedRoom(false, /*with_box=*/true);
  const int box = static_cast<int>(scene.objects.size()) - 1;
  Renderer renderer(scene);
  const Frame& frame =
      renderer.Render(CameraModel::FromFov(320, 240, 60.0), CameraLookingAlongX(0.8));
  cv::Mat box_pixels;
  cv::compare(frame.instance, cv::Scalar(box + 1), box_pixels, cv::CMP_EQ);
  ASSERT_GT(cv::countNonZero(box_pixels), 200);
  cv::Mat labels_on_box;
  frame.labels.copyTo(labels_on_box, box_pixels);
  EXPECT_EQ(CountEqual(labels_on_box, kLabelOpaque), cv::countNonZero(box_pixels));
  EXPECT_EQ(CountEqual(frame.labels, kLabelTransparent), 0);
  // the striped wall and floor are structure: background
  EXPECT_EQ(CountEqual(frame.labels, kLabelOpaque), cv::countNonZero(box_pixels));
}

TEST(RendererTest, DepthSeesTheGlassAndDepthOpaqueSeesThroughIt) {
  const scenes::Scene scene = StripedRoom(true);
  Renderer renderer(scene);
  const CameraModel camera = CameraModel::FromFov(320, 240, 60.0);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  const Frame& frame = renderer.Render(camera, X_WC);
  // a pixel through the middle of the pane: glass front face at x = 1.995, the stripes' at 3.975
  const Eigen::Vector2d uv = camera.Project(X_WC.inverse() * Eigen::Vector3d(2.0, 0.0, 1.0));
  const int u = cvRound(uv.x()), v = cvRound(uv.y());
  EXPECT_EQ(frame.labels.at<std::uint8_t>(v, u), kLabelTransparent);
  EXPECT_EQ(frame.instance.at<std::uint16_t>(v, u), kPaneIndex + 1);
  EXPECT_NEAR(frame.depth.at<float>(v, u), 1.995, 2e-3);
  EXPECT_NEAR(frame.depth_opaque.at<float>(v, u), 3.975, 2e-3);
  // turned round, the camera sees the end of the floor and above it nothing: depth 0
  Eigen::Isometry3d X_WC_back = X_WC;
  X_WC_back.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()) * X_WC.linear();
  const Frame& back = renderer.Render(camera, X_WC_back);
  EXPECT_EQ(back.depth.at<float>(5, camera.width / 2), 0.0f);
  EXPECT_EQ(back.depth_opaque.at<float>(5, camera.width / 2), 0.0f);
  EXPECT_EQ(back.labels.at<std::uint8_t>(5, camera.width / 2), kLabelBackground);
  EXPECT_GT(back.depth.at<float>(camera.height - 5, camera.width / 2), 0.0f);
}

TEST(RendererTest, SameSceneAndPoseAndSeedGiveTheSameImageAndTheSeedMovesTheNoise) {
  const scenes::Scene scene = StripedRoom(true, true);
  const CameraModel camera = CameraModel::FromFov(160, 120, 60.0);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  Renderer a(scene, Options::Webcam()), b(scene, Options::Webcam());
  const cv::Mat first = a.Render(camera, X_WC, {}, 7).bgr.clone();
  const cv::Mat again = a.Render(camera, X_WC, {}, 7).bgr.clone();
  const cv::Mat other_renderer = b.Render(camera, X_WC, {}, 7).bgr.clone();
  const cv::Mat other_seed = b.Render(camera, X_WC, {}, 8).bgr.clone();
  EXPECT_EQ(cv::norm(first, again, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(first, other_renderer, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first, other_seed, cv::NORM_L1), 0.0);
}

TEST(RendererTest, RenderersInSeveralThreadsDrawWhatOneThreadDraws) {
  const scenes::Scene scene = StripedRoom(true, true);
  const CameraModel camera = CameraModel::FromFov(160, 120, 60.0);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  const cv::Mat reference = Renderer(scene).Render(camera, X_WC).bgr.clone();
  cv::Mat results[2];
  std::vector<std::thread> threads;
  for (cv::Mat& result : results)
    threads.emplace_back([&] {
      Renderer renderer(scene);
      for (int i = 0; i < 3; ++i) result = renderer.Render(camera, X_WC).bgr.clone();
    });
  for (auto& t : threads) t.join();
  for (const cv::Mat& result : results) EXPECT_EQ(cv::norm(result, reference, cv::NORM_INF), 0.0);
}

// Several rendering workers rasterise synchronously in their own threads (see
// UseWorkerThreadRasterisation); one worker keeps llvmpipe's threads; a user's value wins.
TEST(RendererTest, WorkersRasteriseInTheirOwnThreadUnlessTheUserChoseOtherwise) {
  const char* before = std::getenv("LP_NUM_THREADS");
  const std::string saved = before != nullptr ? before : "";
  unsetenv("LP_NUM_THREADS");
  UseWorkerThreadRasterisation(1);
  EXPECT_EQ(std::getenv("LP_NUM_THREADS"), nullptr);
  UseWorkerThreadRasterisation(2);
  ASSERT_NE(std::getenv("LP_NUM_THREADS"), nullptr);
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "0");
  setenv("LP_NUM_THREADS", "3", 1);
  UseWorkerThreadRasterisation(4);
  EXPECT_STREQ(std::getenv("LP_NUM_THREADS"), "3");
  if (before != nullptr)
    setenv("LP_NUM_THREADS", saved.c_str(), 1);
  else
    unsetenv("LP_NUM_THREADS");
}

TEST(RendererTest, SetSceneDrawsWhatAFreshRendererOfThatSceneDraws) {
  // a second scene that differs in its lights (values and layout), materials, glass and objects
  const scenes::Scene first = StripedRoom(true);
  scenes::Scene second = StripedRoom(true, true);
  second.objects[kPaneIndex].pose.xyz.y() += 0.3;
  second.materials[second.objects[kPaneIndex].material].glass.opacity = 0.4f;
  second.lights.push_back(second.lights.front());
  second.lights.back().intensity *= 0.5f;
  second.lights.front().color = {1.0f, 0.8f, 0.6f};
  second.ambient = {0.1f, 0.15f, 0.2f};
  const CameraModel camera = CameraModel::FromFov(160, 120, 60.0);
  const Eigen::Isometry3d X_WC = CameraLookingAlongX(0.8);
  Renderer reference(second, Options::Webcam());
  const Frame& f = reference.Render(camera, X_WC, {}, 3);
  const cv::Mat fresh = f.bgr.clone(), fresh_instance = f.instance.clone();
  Renderer renderer(first);
  const cv::Mat before = renderer.Render(camera, X_WC).bgr.clone();
  renderer.SetScene(second, Options::Webcam());
  const Frame& switched = renderer.Render(camera, X_WC, {}, 3);
  EXPECT_EQ(cv::norm(switched.bgr, fresh, cv::NORM_INF), 0.0);
  EXPECT_EQ(cv::norm(switched.instance, fresh_instance, cv::NORM_INF), 0.0);
  // lights as uniforms draw what baked lights draw, up to float rounding
  Options unbaked = Options::Webcam();
  unbaked.bake_lights = false;
  renderer.SetScene(second, unbaked);
  EXPECT_LE(cv::norm(renderer.Render(camera, X_WC, {}, 3).bgr, fresh, cv::NORM_INF), 2.0);
  // without options SetScene keeps those in use (the sensor model too), not the defaults
  renderer.SetScene(first);
  const cv::Mat kept = renderer.Render(camera, X_WC, {}, 3).bgr.clone();
  EXPECT_EQ(cv::norm(kept, Renderer(first, unbaked).Render(camera, X_WC, {}, 3).bgr, cv::NORM_INF),
            0.0);
  EXPECT_GT(cv::norm(kept, before, cv::NORM_INF), 0.0);
  // and back to the defaults: the cached programs of the first layout give the first image again
  renderer.SetScene(first, Options{});
  EXPECT_EQ(cv::norm(renderer.Render(camera, X_WC).bgr, before, cv::NORM_INF), 0.0);
  // a scene the renderer cannot draw is refused and the previous one stays drawable
  scenes::Scene broken = second;
  broken.objects.back().material = 99;
  EXPECT_THROW(renderer.SetScene(broken), Error);
  EXPECT_THROW(renderer.SetScene(broken, unbaked), Error);
  EXPECT_EQ(cv::norm(renderer.Render(camera, X_WC).bgr, before, cv::NORM_INF), 0.0);
}

TEST(RendererTest, PosesOverrideTheSceneAndTheirCountIsChecked) {
  const scenes::Scene scene = StripedRoom(false, true);
  Renderer renderer(scene);
  const CameraModel camera = CameraModel::FromFov(160, 120, 60.0);
  std::vector<Eigen::Isometry3d> X_WO;
  for (const auto& object : scene.objects) X_WO.push_back(object.pose.ToIsometry());
  X_WO.back().translation().y() = -0.9;  // move the box from the left to the right
  const Frame& frame = renderer.Render(camera, CameraLookingAlongX(0.8), X_WO);
  cv::Mat box;
  cv::compare(frame.instance, cv::Scalar(static_cast<int>(scene.objects.size())), box, cv::CMP_EQ);
  const cv::Moments m = cv::moments(box, true);
  ASSERT_GT(m.m00, 0);
  EXPECT_GT(m.m10 / m.m00, camera.width / 2.0);
  X_WO.pop_back();
  EXPECT_THROW(renderer.Render(camera, CameraLookingAlongX(0.8), X_WO), Error);
}

TEST(RendererTest, BadOptionsAndCamerasAreRefusedByName) {
  const scenes::Scene scene = StripedRoom(false);
  Options options;
  options.refraction_alpha = 1.5f;
  try {
    Renderer renderer(scene, options);
    FAIL() << "refraction_alpha 1.5 was accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("refraction_alpha"), std::string::npos) << e.what();
  }
  Renderer renderer(scene);
  CameraModel camera = CameraModel::FromFov(160, 120, 60.0);
  camera.width = 0;
  EXPECT_THROW(renderer.Render(camera, CameraLookingAlongX(0.8)), Error);
}

TEST(GroundTruthTest, MaskColoursAndMillimetres) {
  cv::Mat labels =
      (cv::Mat_<std::uint8_t>(1, 3) << kLabelBackground, kLabelOpaque, kLabelTransparent);
  const cv::Mat mask = TransparentMask(labels);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 2), 255);
  EXPECT_EQ(mask.at<std::uint8_t>(0, 1), 0);
  const cv::Mat colour = ColorizeLabels(labels);
  EXPECT_NE(colour.at<cv::Vec3b>(0, 1), colour.at<cv::Vec3b>(0, 2));
  cv::Mat depth = (cv::Mat_<float>(1, 3) << 0.0f, 1.2346f, 100.0f);
  const cv::Mat mm = DepthToMillimetres(depth);
  EXPECT_EQ(mm.type(), CV_16UC1);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 0), 0);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 1), 1235);
  EXPECT_EQ(mm.at<std::uint16_t>(0, 2), 65535);
}

}  // namespace
}  // namespace glassbot::render
