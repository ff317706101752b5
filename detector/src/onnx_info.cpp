// A reader of the few ONNX ModelProto fields the segmenter needs (onnx.proto3 field numbers):
// ModelProto.graph = 7, .metadata_props = 14 {key = 1, value = 2}; GraphProto.initializer = 5
// {TensorProto.name = 8}, .input = 11, .output = 12; ValueInfoProto {name = 1, type = 2};
// TypeProto.tensor_type = 1 {shape = 2}; TensorShapeProto.dim = 1 {dim_value = 1, dim_param = 2}.
#include "onnx_info.hpp"

#include <set>

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {
namespace {

// One message's fields, walked in order; a malformed buffer throws Error naming `source`.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  // The next field's number and wire type; false at the end.
  bool Next(int& field, int& wire) {
    if (at_ >= bytes_.size()) return false;
    const std::uint64_t key = Varint();
    field = static_cast<int>(key >> 3);
    wire = static_cast<int>(key & 7);
    if (field <= 0) Fail();
    return true;
  }
  std::uint64_t Varint() {
    std::uint64_t value = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      if (at_ >= bytes_.size()) Fail();
      const auto byte = static_cast<unsigned char>(bytes_[at_++]);
      value |= static_cast<std::uint64_t>(byte & 0x7f) << shift;
      if ((byte & 0x80) == 0) return value;
    }
    Fail();
  }
  std::string_view Bytes() {  // a length-delimited field's payload
    const std::uint64_t length = Varint();
    if (length > bytes_.size() - at_) Fail();
    const std::string_view out = bytes_.substr(at_, length);
    at_ += length;
    return out;
  }
  void Skip(int wire) {
    switch (wire) {
      case 0: Varint(); return;
      case 1: Advance(8); return;
      case 2: Bytes(); return;
      case 5: Advance(4); return;
      default: Fail();
    }
  }

 private:
  void Advance(std::size_t n) {
    if (n > bytes_.size() - at_) Fail();
    at_ += n;
  }
  [[noreturn]] void Fail() const {
    throw Error(source_ + ": not an ONNX model (malformed protobuf at byte " +
                std::to_string(at_) + ")");
  }

  std::string_view bytes_;
  const std::string& source_;
  std::size_t at_ = 0;
};

std::vector<std::int64_t> Dims(std::string_view shape, const std::string& source) {
  std::vector<std::int64_t> dims;
  Reader r(shape, source);
  for (int field, wire; r.Next(field, wire);) {
    if (field != 1 || wire != 2) {
      r.Skip(wire);
      continue;
    }
    std::int64_t value = -1;
    Reader dim(r.Bytes(), source);
    for (int f, w; dim.Next(f, w);) {
      if (f == 1 && w == 0)
        value = static_cast<std::int64_t>(dim.Varint());
      else
        dim.Skip(w);  // dim_param: a named axis stays -1
    }
    dims.push_back(value > 0 ? value : -1);
  }
  return dims;
}

OnnxTensorInfo ValueInfo(std::string_view bytes, const std::string& source) {
  OnnxTensorInfo info;
  Reader r(bytes, source);
  for (int field, wire; r.Next(field, wire);) {
    if (field == 1 && wire == 2) {
      info.name = std::string(r.Bytes());
    } else if (field == 2 && wire == 2) {
      Reader type(r.Bytes(), source);
      for (int f, w; type.Next(f, w);) {
        if (f != 1 || w != 2) {
          type.Skip(w);
          continue;
        }
        Reader tensor(type.Bytes(), source);
        for (int tf, tw; tensor.Next(tf, tw);) {
          if (tf == 2 && tw == 2) {
            info.dims = Dims(tensor.Bytes(), source);
            info.has_shape = true;
          } else {
            tensor.Skip(tw);
          }
        }
      }
    } else {
      r.Skip(wire);
    }
  }
  return info;
}

std::string StringField(std::string_view bytes, int wanted, const std::string& source) {
  Reader r(bytes, source);
  for (int field, wire; r.Next(field, wire);) {
    if (field == wanted && wire == 2) return std::string(r.Bytes());
    r.Skip(wire);
  }
  return "";
}

}  // namespace

OnnxInfo ReadOnnxInfo(std::string_view bytes, const std::string& source) {
  OnnxInfo info;
  std::string_view graph;
  bool has_graph = false;
  Reader model(bytes, source);
  for (int field, wire; model.Next(field, wire);) {
    if (field == 7 && wire == 2) {
      graph = model.Bytes();
      has_graph = true;
    } else if (field == 14 && wire == 2) {
      const std::string_view entry = model.Bytes();
      info.metadata.emplace_back(StringField(entry, 1, source), StringField(entry, 2, source));
    } else {
      model.Skip(wire);
    }
  }
  if (!has_graph) throw Error(source + ": not an ONNX model (no graph)");
  std::set<std::string> initializers;
  std::vector<OnnxTensorInfo> inputs;
  Reader g(graph, source);
  for (int field, wire; g.Next(field, wire);) {
    if (field == 5 && wire == 2)
      initializers.insert(StringField(g.Bytes(), 8, source));
    else if (field == 11 && wire == 2)
      inputs.push_back(ValueInfo(g.Bytes(), source));
    else if (field == 12 && wire == 2)
      info.outputs.push_back(ValueInfo(g.Bytes(), source));
    else
      g.Skip(wire);
  }
  // exports of old list the weights among the inputs too
  for (OnnxTensorInfo& input : inputs)
    if (!initializers.count(input.name)) info.inputs.push_back(std::move(input));
  return info;
}

std::string ShapeText(const std::vector<std::int64_t>& dims) {
  std::string out;
  for (std::size_t i = 0; i < dims.size(); ++i) {
    if (i > 0) out += 'x';
    out += dims[i] < 0 ? std::string("?") : std::to_string(dims[i]);
  }
  return out.empty() ? "(scalar)" : out;
}

}  // namespace glassbot::detector::internal
