// A reader of the few ONNX ModelProto fields the segmenter needs (onnx.proto3 field numbers):
// ModelProto.graph = 7, .metadata_props = 14 {key = 1, value = 2}; GraphProto.node = 1
// {NodeProto.input = 1, .output = 2, .op_type = 4}, .initializer = 5 {TensorProto.name = 8},
// .input = 11, .output = 12; ValueInfoProto {name = 1, type = 2};
// TypeProto.tensor_type = 1 {shape = 2}; TensorShapeProto.dim = 1 {dim_value = 1, dim_param = 2};
// TensorProto {dims = 1, data_type = 2, float_data = 4, int32_data = 5, string_data = 6,
// int64_data = 7, name = 8, raw_data = 9, double_data = 10, uint64_data = 11}, in NodeProto
// .attribute = 5 {AttributeProto.t = 5, .tensors = 11}.
#include "onnx_info.hpp"

#include <limits>
#include <set>

#include "glassbot/error.hpp"

namespace glassbot::detector::internal {
namespace {

// One message's fields, walked in order; a malformed buffer throws Error naming `source`.
class Reader {
 public:
  Reader(std::string_view bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  bool AtEnd() const { return at_ >= bytes_.size(); }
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

// The bytes one value of TensorProto.data_type takes in raw_data; 0 for a type without a fixed
// size (string) or one this reader does not know.
std::size_t ElementBytes(std::uint64_t type) {
  switch (type) {
    case 2: case 3: case 9: return 1;             // uint8, int8, bool
    case 4: case 5: case 10: case 16: return 2;   // uint16, int16, float16, bfloat16
    case 1: case 6: case 12: return 4;            // float, int32, uint32
    case 7: case 11: case 13: case 14: return 8;  // int64, double, uint64, complex64
    case 15: return 16;                           // complex128
    default: return 0;
  }
}

// Varints in a packed repeated field's payload.
std::uint64_t PackedVarints(std::string_view payload, const std::string& source) {
  std::uint64_t n = 0;
  Reader r(payload, source);
  for (; !r.AtEnd(); ++n) r.Varint();
  return n;
}

// Throws Error unless the tensor's data holds exactly the values its dims say: OpenCV 4.6's
// importer copies dims' worth of bytes out of raw_data without looking at its size.
void CheckTensor(std::string_view bytes, const std::string& source) {
  std::string name;
  std::vector<std::uint64_t> dims;
  std::uint64_t type = 0, values = 0;
  std::size_t raw = 0;
  bool has_raw = false;
  Reader r(bytes, source);
  for (int field, wire; r.Next(field, wire);) {
    if (field == 1 && wire == 0) {
      dims.push_back(r.Varint());
    } else if (field == 1 && wire == 2) {
      Reader packed(r.Bytes(), source);
      while (!packed.AtEnd()) dims.push_back(packed.Varint());
    } else if (field == 2 && wire == 0) {
      type = r.Varint();
    } else if (field == 8 && wire == 2) {
      name = std::string(r.Bytes());
    } else if (field == 9 && wire == 2) {
      raw = r.Bytes().size();
      has_raw = true;
    } else if ((field == 4 && wire == 5) || (field == 10 && wire == 1) ||
               ((field == 5 || field == 7 || field == 11) && wire == 0) ||
               (field == 6 && wire == 2)) {
      r.Skip(wire);  // one value unpacked (float, double, int32, int64, uint64) or one string
      ++values;
    } else if ((field == 4 || field == 10) && wire == 2) {
      values += r.Bytes().size() / (field == 4 ? 4 : 8);  // packed floats, doubles
    } else if ((field == 5 || field == 7 || field == 11) && wire == 2) {
      values += PackedVarints(r.Bytes(), source);  // packed int32, int64, uint64
    } else {
      r.Skip(wire);
    }
  }
  const std::string what = "tensor '" + name + "'";
  std::uint64_t count = 1;
  std::string shape;
  for (std::uint64_t d : dims) {
    // a negative dim reads as a huge varint; 2^31 values is beyond any model we could run
    if (d > (1ull << 31) || count * d > (1ull << 31))
      throw Error(source + ": " + what + " has a dimension of " +
                  std::to_string(static_cast<std::int64_t>(d)) + " or more values than 2^31");
    count *= d;
    if (!shape.empty()) shape += 'x';  // appended piece by piece: "x" + string trips GCC 12's
    shape += std::to_string(d);        // -Wrestrict false positive (GCC bug 105329)
  }
  if (shape.empty()) shape = "(scalar)";
  if (has_raw) {
    const std::size_t element = ElementBytes(type);
    if (element == 0)
      throw Error(source + ": " + what + " has raw data of data type " + std::to_string(type) +
                  ", which has no fixed size");
    if (raw != count * element)
      throw Error(source + ": " + what + " of shape " + shape + " needs " +
                  std::to_string(count * element) + " bytes of raw data and has " +
                  std::to_string(raw));
  } else if (values != count) {
    throw Error(source + ": " + what + " of shape " + shape + " needs " + std::to_string(count) +
                " values and has " + std::to_string(values));
  }
}

// A node attribute: its tensors (a Constant's value) are checked.
void CheckAttribute(std::string_view bytes, const std::string& source) {
  Reader r(bytes, source);
  for (int field, wire; r.Next(field, wire);) {
    if ((field == 5 || field == 11) && wire == 2)
      CheckTensor(r.Bytes(), source);
    else
      r.Skip(wire);
  }
}

OnnxNodeInfo Node(std::string_view bytes, const std::string& source) {
  OnnxNodeInfo node;
  Reader r(bytes, source);
  for (int field, wire; r.Next(field, wire);) {
    if (field == 5 && wire == 2)
      CheckAttribute(r.Bytes(), source);
    else if (field == 1 && wire == 2)
      node.inputs.emplace_back(r.Bytes());
    else if (field == 2 && wire == 2)
      node.outputs.emplace_back(r.Bytes());
    else if (field == 4 && wire == 2)
      node.op_type = std::string(r.Bytes());
    else
      r.Skip(wire);
  }
  return node;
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
  std::vector<OnnxTensorInfo> inputs;
  Reader g(graph, source);
  for (int field, wire; g.Next(field, wire);) {
    if (field == 1 && wire == 2) {
      info.nodes.push_back(Node(g.Bytes(), source));
    } else if (field == 5 && wire == 2) {
      const std::string_view tensor = g.Bytes();
      CheckTensor(tensor, source);
      info.initializers.push_back(StringField(tensor, 8, source));
    } else if (field == 11 && wire == 2) {
      inputs.push_back(ValueInfo(g.Bytes(), source));
    } else if (field == 12 && wire == 2) {
      info.outputs.push_back(ValueInfo(g.Bytes(), source));
    } else {
      g.Skip(wire);
    }
  }
  // exports of old list the weights among the inputs too
  const std::set<std::string> initializers(info.initializers.begin(), info.initializers.end());
  for (OnnxTensorInfo& input : inputs)
    if (!initializers.count(input.name)) info.inputs.push_back(std::move(input));
  return info;
}

void CheckOnnxWiring(const OnnxInfo& info, const std::string& source) {
  std::set<std::string> made(info.initializers.begin(), info.initializers.end());
  for (const OnnxTensorInfo& input : info.inputs) made.insert(input.name);
  for (std::size_t i = 0; i < info.nodes.size(); ++i) {
    const OnnxNodeInfo& node = info.nodes[i];
    for (const std::string& input : node.inputs)
      if (!input.empty() && !made.count(input))
        throw Error(source + ": node " + std::to_string(i) + " (" + node.op_type + ") reads '" +
                    input + "', which no graph input, initializer or earlier node makes");
    made.insert(node.outputs.begin(), node.outputs.end());
  }
  for (const OnnxTensorInfo& output : info.outputs)
    if (!made.count(output.name))
      throw Error(source + ": graph output '" + output.name + "' is made by no node");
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
