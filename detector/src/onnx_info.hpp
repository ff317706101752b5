// What an ONNX model file declares without running it: its graph inputs and outputs with their
// shapes, and its metadata_props. OpenCV's dnn module reads the graph but not these, which the
// segmenter's input contract and provenance live in; a small protobuf wire-format reader does.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glassbot::detector::internal {

struct OnnxTensorInfo {
  std::string name;
  // one entry per axis: the fixed size, or -1 for a named (dynamic) or unknown one
  std::vector<std::int64_t> dims;
  bool has_shape = false;  // whether the file gives a shape at all
};

struct OnnxNodeInfo {
  std::string op_type;
  std::vector<std::string> inputs, outputs;  // tensor names; an empty input is an omitted one
};

struct OnnxInfo {
  std::vector<OnnxTensorInfo> inputs;   // graph inputs that are not initializers (weights)
  std::vector<OnnxTensorInfo> outputs;
  std::vector<std::string> initializers;  // the weights' names
  std::vector<OnnxNodeInfo> nodes;        // in file order, which ONNX wants topological
  std::vector<std::pair<std::string, std::string>> metadata;  // metadata_props, in file order
};

// Reads the model proto in `bytes`; throws Error naming `source` when it is not protobuf, has
// no graph, or holds a tensor (initializer, Constant value) whose data is not what its dims say.
OnnxInfo ReadOnnxInfo(std::string_view bytes, const std::string& source);

// Throws Error naming `source` when a node reads a tensor that no graph input, initializer or
// earlier node makes, or a graph output is made by nothing (ONNX's own well-formedness rule;
// OpenCV 4.6's importer dereferences a null layer on such a model instead of refusing it).
void CheckOnnxWiring(const OnnxInfo& info, const std::string& source);

// "1x3x120x160" ("?" for a dynamic axis), for messages.
std::string ShapeText(const std::vector<std::int64_t>& dims);

}  // namespace glassbot::detector::internal
