// The Python module `glassbot` (pybind11): scenes, the renderer and the detectors, thin over
// the C++ API the CLI calls; episodes, sweeps and data generation are in sim_bindings.cpp.
// Long calls release the GIL, so Python threads overlap them; each object serialises its own
// calls, since a renderer or a detector is used from one thread at a time.
#include <pybind11/stl.h>

#include <memory>
#include <mutex>
#include <optional>
#include <opencv2/imgproc.hpp>

#include "arrays.hpp"
#include "bindings.hpp"
#include "glassbot/detector/glass_detector.hpp"
#include "glassbot/render/ground_truth.hpp"
#include "glassbot/render/renderer.hpp"
#include "glassbot/render/robot_view.hpp"
#include "glassbot/scenes/loader.hpp"

namespace glassbot::python {
namespace {

using ScenePtr = std::shared_ptr<const scenes::Scene>;

// Renders a scene from its robot's camera; holds the scene it draws.
class PyRenderer {
 public:
  PyRenderer(ScenePtr scene, int width, int height, const std::string& sensor,
             const py::dict& options)
      : scene_(std::move(scene)),
        width_(width != 0 ? width : scene_->robot.camera.width),
        height_(height != 0 ? height : scene_->robot.camera.height) {
    render::Options o = render::Options::ForSensor(sensor);
    SetOptions(options, o);
    o.Validate();
    render::CheckImageSize(width_, height_);
    py::gil_scoped_release release;
    renderer_ = std::make_unique<render::Renderer>(*scene_, o);
  }

  // pose (x m, y m, yaw degrees), as `glassbot render --pose`; None = the robot's start.
  py::dict Render(const std::optional<std::array<double, 3>>& pose, std::uint64_t seed) {
    const scenes::Pose2 p = pose ? render::PoseFromDegrees((*pose)[0], (*pose)[1], (*pose)[2])
                                 : scene_->robot.start;
    const render::RobotView view = render::ViewFromRobot(*scene_, p, width_, height_);
    render::Frame frame;
    cv::Mat mask;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      renderer_->Render(view.camera, view.X_WC, {}, seed);
      frame = renderer_->ReleaseFrame();
      cv::cvtColor(frame.bgr, frame.bgr, cv::COLOR_BGR2RGB);  // in place: now RGB
      mask = render::TransparentMask(frame.labels);
    }
    py::dict out;
    out["rgb"] = MatToArray(std::move(frame.bgr));
    out["mask"] = MatToArray(std::move(mask));
    out["labels"] = MatToArray(std::move(frame.labels));
    out["instance"] = MatToArray(std::move(frame.instance));
    out["depth"] = MatToArray(std::move(frame.depth));
    out["depth_opaque"] = MatToArray(std::move(frame.depth_opaque));
    const render::CameraModel& c = view.camera;
    out["intrinsics"] = py::dict(py::arg("fx") = c.fx, py::arg("fy") = c.fy,
                                 py::arg("cx") = c.cx, py::arg("cy") = c.cy);
    py::array_t<double> X_WC({4, 4});
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 4; ++k) X_WC.mutable_at(r, k) = view.X_WC.matrix()(r, k);
    out["X_WC"] = X_WC;
    out["timing_ms"] = py::dict(py::arg("total") = frame.timing.total_ms);
    return out;
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::string GlVersion() const { return renderer_->GlVersion(); }

 private:
  ScenePtr scene_;  // the renderer refers to it
  int width_, height_;
  std::unique_ptr<render::Renderer> renderer_;
  std::mutex mutex_;
};

py::dict DetectionToDict(const detector::Detection& d) {
  py::dict out;
  out["width"] = d.width;
  out["height"] = d.height;
  out["rows"] = d.rows;
  out["cols"] = d.cols;
  py::array_t<double> ratios({d.rows, d.cols});
  py::array_t<bool> highlighted({d.rows, d.cols});
  py::array_t<std::int32_t> boxes({d.rows, d.cols, 4});
  py::list regions;
  for (const detector::Region& r : d.regions) {
    ratios.mutable_at(r.row, r.col) = r.ratio;
    highlighted.mutable_at(r.row, r.col) = r.highlighted;
    const int box[4] = {r.x, r.y, r.w, r.h};
    for (int i = 0; i < 4; ++i) boxes.mutable_at(r.row, r.col, i) = box[i];
    // the keys of `glassbot detect`'s JSON regions
    regions.append(py::dict(py::arg("row") = r.row, py::arg("col") = r.col, py::arg("x") = r.x,
                            py::arg("y") = r.y, py::arg("w") = r.w, py::arg("h") = r.h,
                            py::arg("ratio") = r.ratio, py::arg("highlighted") = r.highlighted,
                            py::arg("interior_nodes") = r.interior_nodes,
                            py::arg("transparent_nodes") = r.transparent_nodes));
  }
  out["ratios"] = ratios;
  out["highlighted"] = highlighted;
  out["boxes"] = boxes;
  out["regions"] = regions;
  out["highlighted_count"] = d.HighlightedCount();
  const std::size_t n = d.nodes.size();
  py::array_t<std::int32_t> x(n), y(n), region(n);
  py::array_t<double> score(n);
  py::array_t<bool> transparent(n);
  for (std::size_t i = 0; i < n; ++i) {
    const detector::Node& node = d.nodes[i];
    x.mutable_at(i) = node.x, y.mutable_at(i) = node.y, region.mutable_at(i) = node.region;
    score.mutable_at(i) = node.score, transparent.mutable_at(i) = node.transparent;
  }
  out["nodes"] = py::dict(py::arg("x") = x, py::arg("y") = y, py::arg("region") = region,
                          py::arg("score") = score, py::arg("transparent") = transparent);
  out["timing_ms"] = py::dict(
      py::arg("features") = d.timing.features_ms, py::arg("clustering") = d.timing.clustering_ms,
      py::arg("rewards") = d.timing.rewards_ms, py::arg("total") = d.timing.total_ms);
  return out;
}

// A detector made by name, as `--detector NAME --model M --mode --threads --option` make it.
class PyDetector {
 public:
  PyDetector(const std::string& name, const std::optional<std::string>& model,
             const std::string& mode, int threads, const py::dict& options) {
    detector::DetectorConfig config;
    config.options.mode = detector::ModeFromString(mode);
    config.options.threads = threads;
    SetOptions(options, config.options);
    config.options.Validate();
    if (model) detector::CheckRewardModelGiven(name, "model=");
    config.reward_model_path = model.value_or(detector::DefaultModelPath());
    py::gil_scoped_release release;
    detector_ = detector::MakeDetector(name, config);
  }

  // image: RGB uint8 (h, w, 3); truth: uint8 (h, w), nonzero = glass (the truth detector).
  py::dict Detect(const std::optional<py::array_t<std::uint8_t, py::array::c_style>>& image,
                  const std::optional<py::array_t<std::uint8_t, py::array::c_style>>& truth,
                  std::uint64_t seed) {
    detector::DetectorInput input;
    cv::Mat rgb;
    if (image) rgb = ArrayToMat(*image, 3, "detect: image");
    if (truth) input.truth = ArrayToMat(*truth, 1, "detect: truth");
    if (!image && !truth) throw Error("detect: give an image (RGB) or a truth mask, or both");
    if (image && truth && rgb.size() != input.truth.size())
      throw Error("detect: the image and the truth mask differ in size");
    input.size = image ? rgb.size() : input.truth.size();
    detector::Detection detection;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      if (image) cv::cvtColor(rgb, input.bgr, cv::COLOR_RGB2BGR);
      detection = detector_->Detect(input, seed);
    }
    py::dict out = DetectionToDict(detection);
    const detector::ProbabilityMap& p = detection.probability;
    out["probability"] =
        p.empty() ? py::object(py::none())
                  : py::object(VectorToArray(std::move(detection.probability.values))
                                   .reshape({p.height, p.width}));
    return out;
  }

  const std::string& name() const { return detector_->name(); }
  py::dict Needs() const {
    const detector::DetectorNeeds n = detector_->needs();
    return py::dict(py::arg("image") = n.color, py::arg("truth") = n.truth);
  }
  py::dict Provenance() const {
    py::dict out;
    for (const auto& [key, value] : detector_->Provenance()) out[py::str(key)] = value;
    return out;
  }

 private:
  std::unique_ptr<detector::GlassDetector> detector_;
  std::mutex mutex_;
};

}  // namespace

void BindScenes(py::module_& m) {
  py::class_<scenes::Scene, std::shared_ptr<scenes::Scene>>(
      m, "Scene", "A loaded scene (scenes/README.md), shared by renderers and episodes.")
      .def_static(
          "load",
          [](const std::string& path) {
            py::gil_scoped_release release;
            return std::make_shared<scenes::Scene>(scenes::LoadScene(path));
          },
          py::arg("path"), "Loads a scene file; a bad file raises glassbot.Error naming it.")
      .def_static(
          "parse",
          [](const std::string& text, const std::string& source, const std::string& base_dir) {
            return std::make_shared<scenes::Scene>(scenes::ParseScene(text, source, base_dir));
          },
          py::arg("text"), py::arg("source") = "<string>", py::arg("base_dir") = ".",
          "Parses scene YAML text (meshes and images relative to base_dir).")
      .def_property_readonly("name", [](const scenes::Scene& s) { return s.name; })
      .def_property_readonly("objects",
                             [](const scenes::Scene& s) {
                               std::vector<std::string> names;
                               for (const scenes::Object& o : s.objects) names.push_back(o.name);
                               return names;
                             })
      .def_property_readonly(
          "start",
          [](const scenes::Scene& s) {
            return py::make_tuple(s.robot.start.x, s.robot.start.y,
                                  s.robot.start.yaw * 180.0 / 3.14159265358979323846);
          },
          "The robot's start (x m, y m, yaw degrees).")
      .def_property_readonly("camera_size", [](const scenes::Scene& s) {
        return py::make_tuple(s.robot.camera.width, s.robot.camera.height);
      });

  py::class_<PyRenderer>(m, "Renderer",
                         "The OSMesa renderer of a scene from its robot's camera (width, height "
                         "0 = the scene camera's; sensor clean or webcam; options: "
                         "render::Options fields by name).")
      .def(py::init<ScenePtr, int, int, const std::string&, const py::dict&>(), py::arg("scene"),
           py::arg("width") = 0, py::arg("height") = 0, py::arg("sensor") = "clean",
           py::arg("options") = py::dict())
      .def("render", &PyRenderer::Render, py::arg("pose") = py::none(), py::arg("seed") = 0,
           "One frame from pose (x m, y m, yaw degrees; None = the start) as a dict of arrays: "
           "rgb uint8 HxWx3 (RGB), mask uint8 (255 = glass), labels uint8 (0 background, 1 "
           "opaque, 2 glass), instance uint16, depth and depth_opaque float32 metres.")
      .def_property_readonly("width", &PyRenderer::width)
      .def_property_readonly("height", &PyRenderer::height)
      .def_property_readonly("gl_version", &PyRenderer::GlVersion);

  py::class_<PyDetector>(m, "Detector",
                         "A detector by name: crba, net, onnx:FILE, truth, none (model: crba's "
                         "reward model file; options: detector::Options fields by name).")
      .def(py::init<const std::string&, const std::optional<std::string>&, const std::string&,
                    int, const py::dict&>(),
           py::arg("name") = "crba", py::arg("model") = py::none(), py::arg("mode") = "fast",
           py::arg("threads") = 1, py::arg("options") = py::dict())
      .def("detect", &PyDetector::Detect, py::arg("image") = py::none(),
           py::arg("truth") = py::none(), py::arg("seed") = 1,
           "Regions (3x4 ratios, highlighted, boxes, the CLI's region dicts), nodes and the "
           "probability map (float32 HxW, or None) of an RGB uint8 image.")
      .def_property_readonly("name", &PyDetector::name)
      .def_property_readonly("needs", &PyDetector::Needs)
      .def_property_readonly("provenance", &PyDetector::Provenance);
}

}  // namespace glassbot::python

PYBIND11_MODULE(_glassbot, m) {
  namespace py = pybind11;
  m.doc() = "glassbot: glass scenes, renders, detections and episodes as NumPy arrays";
  // bad input and internal failures alike carry glassbot::Error's message
  py::register_exception<glassbot::Error>(m, "Error", PyExc_RuntimeError);
  glassbot::python::BindScenes(m);
  glassbot::python::BindSim(m);
}
