// NumPy arrays over OpenCV and std::vector buffers without copying them: a capsule owns the
// buffer, so it lives exactly as long as the array (and every view of it) does.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "glassbot/error.hpp"

namespace glassbot::python {

namespace py = pybind11;

// The array (rows, cols) or (rows, cols, channels) over `mat`'s buffer, which it then owns.
// `mat` must be continuous, of depth 8U, 16U or 32F. Needs the GIL.
inline py::array MatToArray(cv::Mat mat) {
  GLASSBOT_CHECK(mat.empty() || mat.isContinuous());
  py::dtype dtype;
  switch (mat.depth()) {
    case CV_8U: dtype = py::dtype::of<std::uint8_t>(); break;
    case CV_16U: dtype = py::dtype::of<std::uint16_t>(); break;
    case CV_32F: dtype = py::dtype::of<float>(); break;
    default: GLASSBOT_CHECK_MSG(false, "no NumPy type for OpenCV depth " << mat.depth());
  }
  const py::ssize_t item = static_cast<py::ssize_t>(mat.elemSize1());
  const py::ssize_t rows = mat.rows, cols = mat.cols, channels = mat.channels();
  std::vector<py::ssize_t> shape{rows, cols}, strides{cols * channels * item, channels * item};
  if (channels > 1) {
    shape.push_back(channels);
    strides.push_back(item);
  }
  auto* owner = new cv::Mat(std::move(mat));
  py::capsule capsule(owner, [](void* p) { delete static_cast<cv::Mat*>(p); });
  return py::array(dtype, shape, strides, owner->data, capsule);
}

// The 1-D array over `values`, which it then owns. Needs the GIL.
template <typename T>
py::array_t<T> VectorToArray(std::vector<T> values) {
  auto* owner = new std::vector<T>(std::move(values));
  py::capsule capsule(owner, [](void* p) { delete static_cast<std::vector<T>*>(p); });
  return py::array_t<T>({static_cast<py::ssize_t>(owner->size())}, owner->data(), capsule);
}

// A cv::Mat header over a C-contiguous uint8 array of shape (h, w) (channels 1) or (h, w, 3)
// (channels 3), no copy: valid while `array` lives. Throws Error naming `what` and the shape.
inline cv::Mat ArrayToMat(const py::array_t<std::uint8_t, py::array::c_style>& array,
                          int channels, const std::string& what) {
  const bool ok = channels == 1 ? array.ndim() == 2
                                : array.ndim() == 3 && array.shape(2) == channels;
  if (!ok || array.shape(0) < 1 || array.shape(1) < 1) {
    std::string shape;
    for (py::ssize_t i = 0; i < array.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(array.shape(i));
    throw Error(what + ": must be a uint8 array of shape " +
                (channels == 1 ? std::string("(height, width)")
                               : "(height, width, " + std::to_string(channels) + ")") +
                ", got shape (" + shape + ")");
  }
  return cv::Mat(static_cast<int>(array.shape(0)), static_cast<int>(array.shape(1)),
                 CV_8UC(channels), const_cast<std::uint8_t*>(array.data()));
}

// Sets each NAME: VALUE of `values` with Options::Set (bools as true/false, the rest as str()).
template <typename Options>
void SetOptions(const py::dict& values, Options& options) {
  for (const auto& [key, value] : values) {
    const std::string text = py::isinstance<py::bool_>(value)
                                 ? (py::cast<bool>(value) ? "true" : "false")
                                 : py::cast<std::string>(py::str(value));
    options.Set(py::cast<std::string>(py::str(key)), text);
  }
}

// JSON text as Python objects (json.loads).
inline py::object FromJson(const std::string& text) {
  return py::module_::import("json").attr("loads")(text);
}

}  // namespace glassbot::python
