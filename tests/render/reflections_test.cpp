// Glass as real glass: the scene reflected (planar mirrors, environment maps, lamps), Fresnel,
// energy, edges, markings, dirt and scatter, checked as physics on small scenes written as YAML,
// not as golden pixels.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <string>

#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/scenes/loader.hpp"
#include "test_scenes.hpp"

namespace glassbot::render {
namespace {

using testing::CameraLookingAlongX;

const CameraModel kCamera = CameraModel::FromFov(320, 240, 60.0);

scenes::Scene Parse(const std::string& yaml) { return scenes::ParseScene(yaml, "test.yaml"); }

// A camera 0.8 m above the floor at the origin looking along +x, a 2 x 2 m pane 2 m ahead facing
// it (turned by `pane_yaw` deg), a dark backdrop 1.5 m behind the pane and walls along both sides
// of the camera's path; `extra` is appended to the objects list.
std::string PaneRoom(double pane_yaw, const std::string& extra = "",
                     const std::string& glass = "{name: clear, type: glass, opacity: 0.05, "
                                                "blur: 0.5, refraction: 4}",
                     const std::string& sky = "[0.85, 0.88, 0.9]") {
  return R"(
materials:
  - {name: floor, color: [0.5, 0.5, 0.5], specular: 0}
  - {name: wall, color: [0.45, 0.5, 0.55], specular: 0}
  - {name: dark, color: [0.05, 0.05, 0.05], specular: 0}
  - {name: red, color: [0.9, 0.05, 0.05], specular: 0}
  - )" + glass + R"(
floor: {material: floor, size: [12, 8], center: [1, 0]}
objects:
  - {name: pane, shape: pane, width: 2.0, height: 2.0, thickness: 0.012, pose: {xyz: [2, 0, 1], yaw: )" +
         std::to_string(pane_yaw) + R"(}, material: clear}
  - {name: backdrop, shape: box, size: [0.1, 6, 3], pose: {xyz: [3.5, 0, 1.5]}, material: dark}
  - {name: wall_left, shape: box, size: [2.5, 0.1, 3], pose: {xyz: [0.2, 1.6, 1.5]}, material: wall}
  - {name: wall_right, shape: box, size: [2.5, 0.1, 3], pose: {xyz: [0.2, -1.6, 1.5]}, material: wall}
)" + extra + R"(
lights: []
ambient: [0.6, 0.6, 0.6]
sky: )" + sky + "\n";
}

const std::string kRedBoxBehindCamera =
    "  - {name: red_box, shape: box, size: [0.8, 0.8, 1.2], pose: {xyz: [-1.5, 0, 0.8]}, "
    "material: red}\n";

Frame RenderOnce(const scenes::Scene& scene, Options options = {}) {
  Renderer renderer(scene, options);
  const Frame& frame = renderer.Render(kCamera, CameraLookingAlongX(0.8));
  Frame copy;
  copy.bgr = frame.bgr.clone();
  copy.labels = frame.labels.clone();
  copy.instance = frame.instance.clone();
  return copy;
}

// linear light of a gamma-2 encoded 8-bit channel value
double Linear(int value) { return (value / 255.0) * (value / 255.0); }

cv::Mat ChangedPixels(const cv::Mat& a, const cv::Mat& b, int threshold) {
  cv::Mat diff, gray;
  cv::absdiff(a, b, diff);
  cv::cvtColor(diff, gray, cv::COLOR_BGR2GRAY);
  return gray > threshold;
}

TEST(ReflectionsTest, AnObjectBehindTheCameraIsMirroredInThePaneAndNowhereElse) {
  const Frame without = RenderOnce(Parse(PaneRoom(0)));
  const Frame with = RenderOnce(Parse(PaneRoom(0, kRedBoxBehindCamera)));
  const cv::Mat glass = TransparentMask(with.labels);
  const cv::Mat changed = ChangedPixels(with.bgr, without.bgr, 2);
  // the box's mirror image stands 5.5 m ahead, centred: it covers a good part of the pane
  EXPECT_GT(cv::countNonZero(changed & glass), 2000);
  // the walls beside the path and the matte floor mirror nothing
  EXPECT_EQ(cv::countNonZero(changed & ~glass), 0);
  // and it is red where it shows: the centre of the image, seen in the pane
  const cv::Vec3b centre_with = with.bgr.at<cv::Vec3b>(120, 160);
  const cv::Vec3b centre_without = without.bgr.at<cv::Vec3b>(120, 160);
  EXPECT_GT(centre_with[2] - centre_with[1], centre_without[2] - centre_without[1] + 5);
}

TEST(ReflectionsTest, WithoutReflectionsThePaneMirrorsNoObject) {
  Options off;
  off.reflections = false;
  const Frame without = RenderOnce(Parse(PaneRoom(0)), off);
  const Frame with = RenderOnce(Parse(PaneRoom(0, kRedBoxBehindCamera)), off);
  EXPECT_EQ(cv::countNonZero(ChangedPixels(with.bgr, without.bgr, 0)), 0);
}

// The pane's reflectance at the image centre, from two skies: what the pane adds when the sky it
// mirrors goes from black to white is alpha * F of white. Behind the pane's centre stands a
// narrow dark post (what is transmitted is the same under both skies), and nothing else stands
// where the mirrored ray goes for these angles.
double ReflectanceAtCentre(double pane_yaw_deg) {
  const auto render = [&](const std::string& sky) {
    const std::string yaml = R"(
materials:
  - {name: dark, color: [0.05, 0.05, 0.05], specular: 0}
  - {name: clear, type: glass, opacity: 0.05, blur: 0.5, refraction: 0}
objects:
  - {name: pane, shape: pane, width: 2.0, height: 2.0, pose: {xyz: [2, 0, 0.8], yaw: )" +
                             std::to_string(pane_yaw_deg) + R"(}, material: clear}
  - {name: post, shape: box, size: [0.1, 0.3, 3], pose: {xyz: [3.5, 0, 0.8]}, material: dark}
lights: []
ambient: [0.6, 0.6, 0.6]
sky: )" + sky + "\n";
    return RenderOnce(Parse(yaml));
  };
  const Frame black = render("[0, 0, 0]"), white = render("[1, 1, 1]");
  EXPECT_EQ(TransparentMask(white.labels).at<std::uint8_t>(120, 160), 255);
  return Linear(white.bgr.at<cv::Vec3b>(120, 160)[1]) - Linear(black.bgr.at<cv::Vec3b>(120, 160)[1]);
}

TEST(ReflectionsTest, ReflectionGrowsTowardGrazingIncidenceAsFresnelSays) {
  // both faces of a pane of index 1.5: 2 R / (1 + R), with Schlick's R = 0.04 head-on, 0.07 at
  // 60 deg, 0.254 at 75 deg; the glass covers refraction_alpha = 0.85 of what lies behind it
  const auto expected = [](double r) { return 0.85 * 2 * r / (1 + r); };
  EXPECT_NEAR(ReflectanceAtCentre(0), expected(0.04), 0.01);
  EXPECT_NEAR(ReflectanceAtCentre(60), expected(0.04 + 0.96 * std::pow(0.5, 5)), 0.012);
  EXPECT_NEAR(ReflectanceAtCentre(75), expected(0.04 + 0.96 * std::pow(1 - 0.258819, 5)), 0.03);
}

TEST(ReflectionsTest, TransmittedPlusReflectedNeverExceedsWhatArrives) {
  // a white furnace: every surface white and lit by ambient light only, the sky as bright as
  // they are; whatever glass shows (haze, dirt, markings, edges, mirror images) cannot be brighter
  const std::string furnace = R"(
materials:
  - {name: white, color: [1, 1, 1], specular: 0}
  - name: dirty
    type: glass
    tint: [0.9, 0.97, 0.95]
    opacity: 0.3
    scatter: 8
    dirt: {dust: 0.8, fingerprints: 1.0, seed: 3}
    manifestation: {kind: dots, heights: [0.9, 1.3]}
floor: {material: white, size: [12, 8], center: [1, 0]}
room: {size: [10, 6], material: white, center: [1, 0], height: 3}
objects:
  - {name: pane, shape: pane, width: 2.0, height: 2.0, thickness: 0.05, pose: {xyz: [2, 0.3, 1], yaw: 35}, material: dirty}
  - {name: ball, shape: sphere, radius: 0.4, pose: {xyz: [1.5, -0.8, 0.6]}, material: dirty}
lights: []
ambient: [0.5, 0.5, 0.5]
sky: [0.5, 0.5, 0.5]
)";
  const Frame frame = RenderOnce(Parse(furnace));
  const cv::Mat glass = TransparentMask(frame.labels);
  ASSERT_GT(cv::countNonZero(glass), 5000);
  double brightest = 0;
  for (int y = 0; y < frame.bgr.rows; ++y)
    for (int x = 0; x < frame.bgr.cols; ++x)
      if (glass.at<std::uint8_t>(y, x))
        for (int c = 0; c < 3; ++c)
          brightest = std::max(brightest, Linear(frame.bgr.at<cv::Vec3b>(y, x)[c]));
  // 0.5 arrives from everywhere (one 8-bit level of rounding allowed)
  EXPECT_LE(brightest, Linear(static_cast<int>(std::lround(std::sqrt(0.5) * 255)) + 1));
}

TEST(ReflectionsTest, ALampBehindTheCameraIsMirroredAsAHighlightWhereOpticsPutsIt) {
  const std::string lamp = R"(
lights: [{type: point, position: [-1.0, 0.5, 1.4], intensity: 0.6, radius: 0.05}]
)";
  std::string yaml = PaneRoom(0);
  yaml.replace(yaml.find("lights: []"), 10, lamp);
  const Frame frame = RenderOnce(Parse(yaml));
  // the lamp's mirror image in the plane x = 2 (the pane's face towards the camera, 6 mm nearer)
  const Eigen::Vector3d lamp_W(-1.0, 0.5, 1.4);
  const double plane_x = 2.0 - 0.006;
  const Eigen::Vector3d image_W(2 * plane_x - lamp_W.x(), lamp_W.y(), lamp_W.z());
  const Eigen::Vector2d predicted = kCamera.Project(CameraLookingAlongX(0.8).inverse() * image_W);
  // the saturated spot: its centroid, and nothing else in the frame saturates
  cv::Mat gray;
  cv::cvtColor(frame.bgr, gray, cv::COLOR_BGR2GRAY);
  const cv::Moments spot = cv::moments(gray >= 250, true);
  ASSERT_GT(spot.m00, 0);
  EXPECT_LT(spot.m00, 40);
  EXPECT_NEAR(spot.m10 / spot.m00, predicted.x(), 1.5);
  EXPECT_NEAR(spot.m01 / spot.m00, predicted.y(), 1.5);
  const cv::Point centre(cvRound(spot.m10 / spot.m00), cvRound(spot.m01 / spot.m00));
  EXPECT_EQ(TransparentMask(frame.labels).at<std::uint8_t>(centre), 255);
}

TEST(ReflectionsTest, CurvedGlassReflectsWhatStandsAroundIt) {
  const std::string ball =
      "  - {name: ball, shape: sphere, radius: 0.35, pose: {xyz: [1.5, 0, 0.8]}, material: "
      "clear}\n";
  const std::string beside =
      "  - {name: red_box, shape: box, size: [0.4, 0.4, 1.5], pose: {xyz: [1.5, 1.3, 0.75]}, "
      "material: red}\n";
  // no pane: only the ball can mirror the box, which stands out of the camera's view
  const auto without_pane = [](std::string yaml) {
    const auto at = yaml.find("  - {name: pane");
    return yaml.erase(at, yaml.find('\n', at) + 1 - at);
  };
  const Frame without = RenderOnce(Parse(without_pane(PaneRoom(0, ball))));
  const Frame with = RenderOnce(Parse(without_pane(PaneRoom(0, ball + beside))));
  const cv::Mat glass = TransparentMask(with.labels);
  const cv::Mat changed = ChangedPixels(with.bgr, without.bgr, 2);
  EXPECT_GT(cv::countNonZero(changed & glass), 50);
  EXPECT_EQ(cv::countNonZero(changed & ~glass), 0);
}

TEST(ReflectionsTest, AGlossyFloorMirrorsWhatStandsOnItAndAMatteOneDoesNot) {
  const auto room = [](double reflectivity) {
    return R"(
materials:
  - {name: floor, color: [0.3, 0.3, 0.3], specular: 0, reflectivity: )" +
           std::to_string(reflectivity) + R"(}
  - {name: red, color: [0.9, 0.05, 0.05], specular: 0}
floor: {material: floor, size: [12, 8], center: [1, 0]}
objects:
  - {name: red_box, shape: box, size: [0.3, 1.0, 0.6], pose: {xyz: [3, 0, 0.3]}, material: red}
lights: []
ambient: [0.6, 0.6, 0.6]
)";
  };
  const Frame matte = RenderOnce(Parse(room(0)));
  const Frame glossy = RenderOnce(Parse(room(1)));
  // the floor just in front of the box's foot shows it mirrored: redder than the matte floor
  const Eigen::Vector2d foot =
      kCamera.Project(CameraLookingAlongX(0.8).inverse() * Eigen::Vector3d(2.8, 0, 0));
  const cv::Point below(static_cast<int>(foot.x()), static_cast<int>(foot.y()) + 3);
  const cv::Vec3b m = matte.bgr.at<cv::Vec3b>(below), g = glossy.bgr.at<cv::Vec3b>(below);
  EXPECT_GT(g[2] - g[1], m[2] - m[1] + 10);
  // the ground truth does not care how the floor shines
  EXPECT_EQ(cv::countNonZero(matte.labels != glossy.labels), 0);
}

// The glass pixels of a pane made with `material` (a glass material's YAML).
struct PaneView {
  cv::Mat bgr, glass;
};
PaneView ViewPane(const std::string& material, double yaw = 0, double thickness = 0.012,
                  const std::string& backdrop = "[0.05, 0.05, 0.05]") {
  std::string yaml = PaneRoom(yaw, "", material);
  yaml.replace(yaml.find("thickness: 0.012"), 16, "thickness: " + std::to_string(thickness));
  yaml.replace(yaml.find("[0.05, 0.05, 0.05]"), 18, backdrop);
  const Frame frame = RenderOnce(Parse(yaml));
  return {frame.bgr, TransparentMask(frame.labels)};
}

TEST(ReflectionsTest, APanesEdgeFaceLooksLikeEdgeOnGlassDarkAndTinted) {
  // a 10 cm slab turned 60 deg in front of a bright backdrop: its near edge face shows as a band
  // at the slab's left end
  const PaneView slab = ViewPane(
      "{name: clear, type: glass, tint: [0.85, 0.97, 0.92], opacity: 0.05, blur: 0.5}", 60, 0.1,
      "[0.8, 0.8, 0.8]");
  const Eigen::Isometry3d X_CW = CameraLookingAlongX(0.8).inverse();
  // the edge face at the slab's end y = +1 (in its frame), mid-height, and the face beside it
  const Eigen::Isometry3d X_WP = Eigen::Translation3d(2, 0, 1) *
                                 Eigen::AngleAxisd(60 * std::numbers::pi / 180,
                                                   Eigen::Vector3d::UnitZ());
  const Eigen::Vector2d edge = kCamera.Project(X_CW * (X_WP * Eigen::Vector3d(0.0, 1.0, -0.3)));
  const Eigen::Vector2d face = kCamera.Project(X_CW * (X_WP * Eigen::Vector3d(-0.05, 0.6, -0.3)));
  const cv::Point e(cvRound(edge.x()), cvRound(edge.y())), f(cvRound(face.x()), cvRound(face.y()));
  ASSERT_EQ(slab.glass.at<std::uint8_t>(e), 255);
  ASSERT_EQ(slab.glass.at<std::uint8_t>(f), 255);
  const cv::Vec3b ep = slab.bgr.at<cv::Vec3b>(e), fp = slab.bgr.at<cv::Vec3b>(f);
  EXPECT_LT(ep[0] + ep[1] + ep[2], fp[0] + fp[1] + fp[2]);
  // green over red grows: light that crossed the sheet's width is strongly tinted
  EXPECT_GT(static_cast<double>(ep[1]) / std::max(1, int(ep[2])),
            static_cast<double>(fp[1]) / std::max(1, int(fp[2])));
}

TEST(ReflectionsTest, MarkingsAreDrawnOnTheGlassAtTheirHeightsAndAreGlassInTheLabels) {
  const PaneView clean = ViewPane("{name: clear, type: glass, opacity: 0.05}");
  const PaneView marked = ViewPane(
      "{name: clear, type: glass, opacity: 0.05, manifestation: {kind: band, heights: [1.0], "
      "band: 0.1}}");
  EXPECT_EQ(cv::countNonZero(clean.glass != marked.glass), 0);
  const cv::Mat changed = ChangedPixels(marked.bgr, clean.bgr, 10);
  ASSERT_GT(cv::countNonZero(changed), 0);
  // every changed pixel is on the glass, between the band's projected edges (0.95 to 1.05 m)
  const Eigen::Isometry3d X_CW = CameraLookingAlongX(0.8).inverse();
  const double top = kCamera.Project(X_CW * Eigen::Vector3d(2, 0, 1.05)).y();
  const double bottom = kCamera.Project(X_CW * Eigen::Vector3d(2, 0, 0.95)).y();
  for (int y = 0; y < changed.rows; ++y)
    for (int x = 0; x < changed.cols; ++x)
      if (changed.at<std::uint8_t>(y, x)) {
        ASSERT_EQ(marked.glass.at<std::uint8_t>(y, x), 255) << x << "," << y;
        ASSERT_GE(y, top - 1.5);
        ASSERT_LE(y, bottom + 1.5);
      }
  // and the band spans the pane's width there
  const int row = cvRound(0.5 * (top + bottom));
  EXPECT_GT(cv::countNonZero(changed.row(row)), cv::countNonZero(marked.glass.row(row)) * 9 / 10);
}

TEST(ReflectionsTest, DirtHazesTheGlassUnevenlyAndRepeatsForItsSeed) {
  // a pane before a black backdrop under a black sky, lit from all round: clean, it shows almost
  // nothing; dust and fingerprints scatter the light towards the camera
  const auto view = [](const std::string& dirt) {
    const std::string yaml = R"(
materials:
  - {name: black, color: [0, 0, 0], specular: 0}
  - {name: glass, type: glass, opacity: 0.02, blur: 0.5)" + dirt + R"(}
objects:
  - {name: pane, shape: pane, width: 2.0, height: 2.0, pose: {xyz: [2, 0, 0.8]}, material: glass}
  - {name: backdrop, shape: box, size: [0.1, 6, 4], pose: {xyz: [3.5, 0, 0.8]}, material: black}
lights: []
ambient: [0.8, 0.8, 0.8]
sky: [0, 0, 0]
)";
    return RenderOnce(Parse(yaml));
  };
  const Frame clean = view("");
  const std::string dirt = ", dirt: {dust: 0.5, fingerprints: 1.0, seed: 5}";
  const Frame a = view(dirt), b = view(dirt);
  EXPECT_EQ(cv::countNonZero(ChangedPixels(a.bgr, b.bgr, 0)), 0);
  EXPECT_EQ(cv::countNonZero(clean.labels != a.labels), 0);
  const cv::Mat glass = TransparentMask(a.labels);
  cv::Mat gray_clean, gray_dirty;
  cv::cvtColor(clean.bgr, gray_clean, cv::COLOR_BGR2GRAY);
  cv::cvtColor(a.bgr, gray_dirty, cv::COLOR_BGR2GRAY);
  cv::Scalar mean_clean, std_clean, mean_dirty, std_dirty;
  cv::meanStdDev(gray_clean, mean_clean, std_clean, glass);
  cv::meanStdDev(gray_dirty, mean_dirty, std_dirty, glass);
  EXPECT_GT(mean_dirty[0], mean_clean[0] + 10);
  EXPECT_GT(std_dirty[0], std_clean[0] + 5);
  // another seed, another pattern
  const Frame other = view(", dirt: {dust: 0.5, fingerprints: 1.0, seed: 6}");
  EXPECT_GT(cv::countNonZero(ChangedPixels(other.bgr, a.bgr, 2)), 1000);
}

// Sharpness of the glass region: variance of the Laplacian of its grey levels.
double Sharpness(const PaneView& view) {
  cv::Mat gray, laplacian;
  cv::cvtColor(view.bgr, gray, cv::COLOR_BGR2GRAY);
  cv::Laplacian(gray, laplacian, CV_32F);
  cv::Mat inner;
  cv::erode(view.glass, inner, cv::Mat(), cv::Point(-1, -1), 3);
  cv::Scalar mean, stddev;
  cv::meanStdDev(laplacian, mean, stddev, inner);
  return stddev[0] * stddev[0];
}

TEST(ReflectionsTest, FrostedGlassBlursWhatLiesFartherBehindItMore) {
  // a striped backdrop (the walls' stripes) seen through frosted glass, 0.2 m and 2.5 m behind
  const std::string frosted = "{name: clear, type: glass, opacity: 0.05, blur: 0, scatter: 6}";
  const auto striped = [&](const std::string& x) {
    std::string yaml = PaneRoom(0, "", frosted);
    yaml.replace(yaml.find("{name: dark, color: [0.05, 0.05, 0.05], specular: 0}"), 52,
                 "{name: dark, texture: {kind: stripes, scale: 0.2}, specular: 0}");
    yaml.replace(yaml.find("xyz: [3.5, 0, 1.5]"), 18, "xyz: [" + x + ", 0, 1.5]");
    const Frame frame = RenderOnce(Parse(yaml));
    return PaneView{frame.bgr, TransparentMask(frame.labels)};
  };
  EXPECT_GT(Sharpness(striped("2.25")), 2.0 * Sharpness(striped("4.5")));
}

}  // namespace
}  // namespace glassbot::render

namespace glassbot::render {
namespace {

TEST(ReflectionsTest, AFrameIsTheSameFreshOrAfterOtherScenes) {
  // what a renderer keeps between scenes (mirror targets, environment maps, programs) never
  // shows in the next one: a scene with two bottles, drawn fresh and after a pane and a bottle
  const auto scene = [](const std::string& objects) {
    return Parse(R"(
materials:
  - {name: floor, texture: {kind: tiles, scale: 0.5}}
  - {name: wall, color: [0.5, 0.55, 0.5]}
  - {name: clear, type: glass, opacity: 0.05}
floor: {material: floor, size: [8, 8], center: [2, 0]}
room: {size: [8, 6], material: wall, center: [2, 0]}
objects:
)" + objects + R"(
lights:
  - {type: point, position: [0.5, 0.5, 1.8], intensity: 0.6, radius: 0.08}
  - {type: point, position: [3.5, -0.5, 1.5], intensity: 0.5}
)");
  };
  const std::string bottles =
      "  - {name: b1, mesh: " + std::string(GLASSBOT_SOURCE_DIR) +
      "/scenes/meshes/bottle.obj, scale: 2, pose: {xyz: [1.5, 0.2, 0]}, material: clear}\n"
      "  - {name: b2, mesh: " + std::string(GLASSBOT_SOURCE_DIR) +
      "/scenes/meshes/bottle.obj, scale: 2, pose: {xyz: [1.8, -0.3, 0]}, material: clear}\n";
  const std::string pane_and_bottle =
      "  - {name: p, shape: pane, width: 1, height: 1.5, pose: {xyz: [2.5, 0, 0.75]}, material: "
      "clear}\n  - {name: b1, mesh: " + std::string(GLASSBOT_SOURCE_DIR) +
      "/scenes/meshes/bottle.obj, scale: 2, pose: {xyz: [1.2, 0.5, 0]}, material: clear}\n";
  const scenes::Scene first = scene(pane_and_bottle), second = scene(bottles);
  Options options;
  options.bake_lights = false;  // as data generation draws: programs shared across scenes
  Renderer fresh(second, options);
  const cv::Mat expected = fresh.Render(kCamera, CameraLookingAlongX(0.8)).bgr.clone();
  Renderer reused(first, options);
  reused.Render(kCamera, CameraLookingAlongX(0.8));
  reused.SetScene(second);
  const cv::Mat got = reused.Render(kCamera, CameraLookingAlongX(0.8)).bgr;
  EXPECT_EQ(cv::countNonZero(ChangedPixels(got, expected, 0)), 0);
}

}  // namespace
}  // namespace glassbot::render
