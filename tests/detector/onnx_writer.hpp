// Hand-built ONNX models for the tests: the protobuf wire format of the few ModelProto fields a
// small graph needs, so that a test makes exactly the (good or broken) model it is about.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

namespace glassbot::testing::onnx {

// protobuf encoding
inline std::string Varint(std::uint64_t v) {
  std::string out;
  do {
    unsigned char byte = v & 0x7f;
    v >>= 7;
    if (v) byte |= 0x80;
    out += static_cast<char>(byte);
  } while (v);
  return out;
}
inline std::string Key(int field, int wire) { return Varint(static_cast<std::uint64_t>(field) << 3 | wire); }
inline std::string Int(int field, std::int64_t v) { return Key(field, 0) + Varint(static_cast<std::uint64_t>(v)); }
inline std::string Bytes(int field, const std::string& payload) {
  return Key(field, 2) + Varint(payload.size()) + payload;
}

// A tensor's value info: name and shape (a negative size is a named, dynamic axis).
inline std::string ValueInfo(const std::string& name, const std::vector<std::int64_t>& dims) {
  std::string shape;
  for (std::int64_t d : dims) shape += Bytes(1, d >= 0 ? Int(1, d) : Bytes(2, "batch"));
  const std::string tensor = Int(1, 1) + Bytes(2, shape);  // elem_type FLOAT
  return Bytes(1, name) + Bytes(2, Bytes(1, tensor));
}

inline std::string FloatTensor(const std::string& name, const std::vector<std::int64_t>& dims,
                               const std::vector<float>& values) {
  std::string out;
  for (std::int64_t d : dims) out += Int(1, d);
  out += Int(2, 1);  // FLOAT
  std::string raw(values.size() * sizeof(float), '\0');
  std::memcpy(raw.data(), values.data(), raw.size());
  return out + Bytes(8, name) + Bytes(9, raw);
}

inline std::string Node(const std::string& op, const std::vector<std::string>& inputs,
                        const std::vector<std::string>& outputs, const std::string& attributes = "") {
  std::string out;
  for (const std::string& i : inputs) out += Bytes(1, i);
  for (const std::string& o : outputs) out += Bytes(2, o);
  return out + Bytes(3, op + "_node") + Bytes(4, op) + attributes;
}

// An INTS attribute (type 7).
inline std::string IntsAttribute(const std::string& name, const std::vector<std::int64_t>& values) {
  std::string out = Bytes(1, name) + Int(20, 7);
  for (std::int64_t v : values) out += Int(8, v);
  return Bytes(5, out);
}

struct Model {
  std::string nodes, initializers, inputs, outputs;
  std::vector<std::pair<std::string, std::string>> metadata;

  std::string Serialise() const {
    const std::string graph = nodes + Bytes(2, "test") + initializers + inputs + outputs;
    std::string out = Int(1, 7) + Bytes(2, "glassbot test") + Bytes(7, graph) +
                      Bytes(8, Bytes(1, "") + Int(2, 11));  // opset_import: default domain, 11
    for (const auto& [k, v] : metadata) out += Bytes(14, Bytes(1, k) + Bytes(2, v));
    return out;
  }
};

// 1 x 3 x h x w in, 1 x 1 x h x w glass logits out: gain * (mean of the three channels - 0.5),
// a 1x1 convolution. On 0..1 input (the default scaling) bright pixels are glass, dark are not.
inline Model BrightIsGlass(int w, int h, float gain = 10.0f) {
  Model m;
  m.initializers = Bytes(5, FloatTensor("weight", {1, 3, 1, 1}, {gain / 3, gain / 3, gain / 3})) +
                   Bytes(5, FloatTensor("bias", {1}, {-gain / 2}));
  m.nodes = Bytes(1, Node("Conv", {"image", "weight", "bias"}, {"logits"},
                          IntsAttribute("kernel_shape", {1, 1})));
  m.inputs = Bytes(11, ValueInfo("image", {1, 3, h, w}));
  m.outputs = Bytes(12, ValueInfo("logits", {1, 1, h, w}));
  return m;
}

// The input passed through unchanged: an output of 3 channels, as no segmenter has.
inline Model Passthrough(const std::vector<std::int64_t>& input_dims) {
  Model m;
  m.nodes = Bytes(1, Node("Identity", {"image"}, {"out"}));
  m.inputs = Bytes(11, ValueInfo("image", input_dims));
  m.outputs = Bytes(12, ValueInfo("out", input_dims));
  return m;
}

}  // namespace glassbot::testing::onnx
