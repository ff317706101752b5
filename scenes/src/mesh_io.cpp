// Mesh files through assimp (one importer per call, so concurrent loads are safe) and the OBJ
// writer used to generate scenes/meshes/.
#include "glassbot/scenes/mesh_io.hpp"

#include <assimp/BaseImporter.h>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <set>
#include <sstream>
#include <string_view>
#include <vector>

#include "glassbot/error.hpp"
#include "glassbot/file_io.hpp"

namespace glassbot::scenes {
namespace internal {
namespace {

// uv for a vertex without texture coordinates: the two coordinates (m) across the dominant
// normal axis, so procedural textures keep their world scale on loaded meshes
Eigen::Vector2f BoxProjection(const Eigen::Vector3f& p, const Eigen::Vector3f& n) {
  Eigen::Index axis;
  n.cwiseAbs().maxCoeff(&axis);
  if (axis == 0) return {p.y(), p.z()};
  if (axis == 1) return {p.x(), p.z()};
  return {p.x(), p.y()};
}

// appends one assimp mesh (positions already in the file's root frame) to `out`
void AppendMesh(const aiMesh& in, const Eigen::Vector3f& scale, Mesh& out) {
  if (!in.HasFaces() || (in.mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) return;
  const std::uint32_t base = static_cast<std::uint32_t>(out.positions.size());
  // normals transform with the inverse scale, so a stretched sphere still shades correctly
  const Eigen::Vector3f inv_scale = scale.cwiseInverse();
  for (unsigned i = 0; i < in.mNumVertices; ++i) {
    const aiVector3D& v = in.mVertices[i];
    const Eigen::Vector3f p = Eigen::Vector3f(v.x, v.y, v.z).cwiseProduct(scale);
    Eigen::Vector3f n = Eigen::Vector3f::UnitZ();
    if (in.HasNormals()) {
      const aiVector3D& m = in.mNormals[i];
      const Eigen::Vector3f scaled = Eigen::Vector3f(m.x, m.y, m.z).cwiseProduct(inv_scale);
      // assimp leaves NaN normals on degenerate faces; keep something unit and finite
      if (scaled.allFinite() && scaled.norm() > 1e-12f) n = scaled.normalized();
    }
    Eigen::Vector2f uv;
    if (in.HasTextureCoords(0))
      uv = {in.mTextureCoords[0][i].x, in.mTextureCoords[0][i].y};
    else
      uv = BoxProjection(p, n);
    out.positions.push_back(p);
    out.normals.push_back(n);
    out.uvs.push_back(uv);
  }
  for (unsigned f = 0; f < in.mNumFaces; ++f) {
    const aiFace& face = in.mFaces[f];
    if (face.mNumIndices != 3) continue;  // stray points/lines
    for (unsigned k = 0; k < 3; ++k) out.indices.push_back(base + face.mIndices[k]);
  }
}

// assimp 5.2's PLY reader loops forever on a header without an `end_header` line: one cut off
// (a truncated file), run on into other text ("end_headervn ...") or joined to the line before
// ("propend_header"; both found by fuzzing), so such headers are refused before assimp sees them.
// What may follow the token is what assimp's TokenMatch takes as its end (a space, a tab or a line
// end: \r, \n, \f); a vertical tab, which isspace() also takes, hung it (found by fuzzing)
void RejectTruncatedPlyHeader(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string head(64 * 1024, '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  if (head.rfind("ply", 0) != 0) return;
  const std::string token = "end_header";
  for (std::size_t at = head.find(token); at != std::string::npos; at = head.find(token, at + 1)) {
    const std::size_t after = at + token.size();
    const bool line_start = head[at - 1] == '\n' || head[at - 1] == '\r';  // at > 0: "ply" first
    const std::string_view ends = " \t\r\n\f";
    if (line_start && after < head.size() && ends.find(head[after]) != std::string_view::npos)
      return;
  }
  throw Error(path + ": cannot read mesh: PLY header has no end_header line (truncated file?)");
}

std::string Lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

// the extension assimp 5.2 picks a reader by (BaseImporter::GetExtension): what follows the
// path's last dot, lowercased; "" where there is no dot
std::string AssimpExtension(const std::string& path) {
  const std::size_t dot = path.find_last_of('.');
  return dot == std::string::npos ? "" : Lowercase(path.substr(dot + 1));
}

// assimp 5.2 picks its reader by the file's extension. Where several claim the extension (.gltf
// and .glb: glTF 1 and glTF 2) each looks at the data, and where none takes it assimp tries every
// reader it has on the data, so a broken .gltf goes to whichever of 46 other formats' readers
// finds its signature in it (a .gltf starting "quick3ds" went to the Quick3D reader, which
// reserved what its header counts, 1.7 TB; found by fuzzing). Such a file is refused here instead:
// a file is read as what its extension says or not at all.
void RejectMisnamedFile(const std::string& path, const Assimp::Importer& importer) {
  const std::string extension = AssimpExtension(path);
  std::vector<Assimp::BaseImporter*> readers;  // as assimp gathers them
  for (std::size_t i = 0; i < importer.GetImporterCount(); ++i) {
    Assimp::BaseImporter* reader = importer.GetImporter(i);
    std::set<std::string> extensions;
    reader->GetExtensionList(extensions);
    if (extensions.count(extension) != 0) readers.push_back(reader);
  }
  // none: an extension assimp does not know, so it goes by the data; one: assimp takes that one
  if (readers.size() < 2) return;
  std::string names;
  for (std::size_t i = 0; i < readers.size(); ++i) {
    if (readers[i]->CanRead(path, importer.GetIOHandler(), true)) return;
    names += (i == 0 ? "" : i + 1 == readers.size() ? " and " : ", ");
    names += readers[i]->GetInfo()->mName;
  }
  throw Error(path + ": cannot read mesh: not a ." + extension + " file (refused by assimp's " +
              names + ")");
}

// whether assimp 5.2 reads `path` with its OFF reader: by the extension (any case), or, for an
// extension it does not know, by its signature check, "off" (any case) as the first three bytes
bool ReadAsOff(const std::string& path, const Assimp::Importer& importer) {
  const std::string ext = AssimpExtension(path);
  if (ext == "off") return true;
  if (!ext.empty() && importer.IsExtensionSupported(ext)) return false;
  std::ifstream in(path, std::ios::binary);
  char head[3] = {};
  in.read(head, sizeof head);
  return in.gcount() == 3 && Lowercase(std::string(head, 3)) == "off";
}

// assimp 5.2's OFF reader (code/AssetLib/OFF/OFFLoader.cpp) believes what the file says:
// - it allocates what the header's counts say (its strtoul10 wraps past 2^32, and 3.3e9 faces
//   is 53 GB);
// - a face line whose vertex count is 0, not a number or above 9 is dropped by decrementing the
//   mesh's face count without counting the line as a face, so where such lines outnumber the
//   header's faces the count wraps below zero and ReadFile's scene preprocessing walks four
//   billion faces off the array (a SEGV; found by fuzzing, tests/data/fuzz/mesh/off_*.bin);
// - a face without all its indices reads the missing ones as vertex 0, an index past the last
//   vertex silently becomes the last vertex;
// - it copies each line into a 4096-byte buffer, writing the terminator one past its end for a
//   line of 4096 characters or more.
// So a file the OFF reader takes is read here first the way it reads it (header tokens, then its
// lines, a run of line ends being one) and refused, naming the line, on any of these. Headers
// assimp refuses itself (no counts, a zero count, over 3 coordinates) are left to its message.
void RejectOffMisreads(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto fail = [&](const std::string& what) {
    throw Error(path + ": cannot read mesh: OFF " + what);
  };
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // assimp drops a UTF-8 BOM too
  if (text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0)
    fail("file is UTF-16 or UTF-32 text; it must be ASCII (or UTF-8)");
  if (text.find('\0') != std::string::npos) fail("file holds a NUL byte; it must be text");
  text.push_back('\0');  // as assimp's buffer ends
  const char* car = text.data();
  const char* const end = car + text.size();
  const auto line_of = [&](const char* at) {
    return std::to_string(1 + std::count(text.c_str(), at, '\n'));
  };
  // assimp's strtoul10: the digits at `at` (none: 0), wrapped to 32 bits as assimp has them;
  // `exact` saturates instead
  const auto digits = [](const char*& at, std::uint64_t* exact = nullptr) {
    constexpr std::uint64_t kBig = std::numeric_limits<std::uint64_t>::max() / 10 - 1;
    std::uint32_t wrapped = 0;
    std::uint64_t value = 0;
    for (; *at >= '0' && *at <= '9'; ++at) {
      const auto digit = static_cast<std::uint32_t>(*at - '0');
      wrapped = wrapped * 10u + digit;
      value = value > kBig ? value : value * 10 + digit;
    }
    if (exact != nullptr) *exact = value;
    return wrapped;
  };
  // assimp's NextToken: blanks, line ends and '#' comment lines
  const auto next_token = [&] {
    const auto blanks = [&] {
      while (*car == ' ' || *car == '\t' || *car == '\r' || *car == '\n') ++car;
    };
    blanks();
    while (car < end && (*car == '#' || *car == '\n' || *car == '\r')) {
      while (*car != '\r' && *car != '\n' && *car != '\0') ++car;
      while (*car == '\r' || *car == '\n') ++car;
      blanks();
    }
  };

  // the header: [ST][C][N][4][n]OFF (the keyword may be left out), [dimension], counts
  next_token();
  if (car < end - 2 && car[0] == 'S' && car[1] == 'T') car += 2;
  if (car < end - 1 && car[0] == 'C') ++car;
  if (car < end - 1 && car[0] == 'N') ++car;
  if (car < end - 1 && car[0] == '4') ++car;
  const bool has_dimension = car < end - 1 && car[0] == 'n';
  if (has_dimension) ++car;
  if (car < end - 3 && car[0] == 'O' && car[1] == 'F' && car[2] == 'F') {
    car += 3;
    next_token();
  } else {
    next_token();
    if (car >= end - 1 || *car < '0' || *car > '9') return;  // assimp: "Header is invalid"
  }
  if (has_dimension) {
    if (digits(car) > 3) return;  // assimp: "higher than 3 unsupported"
    next_token();
  }
  next_token();
  std::uint64_t vertices = 0, faces = 0;
  const char* const vertices_at = car;
  const bool no_vertices = digits(car, &vertices) == 0;
  const std::string vertex_count(vertices_at, car);
  next_token();
  const char* const faces_at = car;
  const bool no_faces = digits(car, &faces) == 0;
  const std::string face_count(faces_at, car);
  next_token();
  digits(car);  // the edge count, unused
  next_token();
  if (no_vertices || no_faces) return;  // assimp: "There are no valid vertices/faces"

  // the lines after it, as assimp's GetNextLine takes them
  const auto next_line = [&](const char*& start) {
    if (*car == '\0') return false;
    start = car;
    while (*car != '\r' && *car != '\n' && *car != '\f' && *car != '\0') ++car;
    if (car - start >= 4096) fail("line " + line_of(start) + " is longer than 4095 characters");
    while (*car == '\r' || *car == '\n' || *car == '\f') ++car;
    return true;
  };
  // first that the file holds the lines its header counts (assimp allocates for those)
  std::vector<const char*> lines;
  const char* line = nullptr;
  while (lines.size() < vertices + faces && next_line(line)) lines.push_back(line);
  if (lines.size() < vertices + faces)
    fail("header says " + vertex_count + " vertices and " + face_count +
         " faces, but the file has only " + std::to_string(lines.size()) +
         " lines after it (truncated file?)");
  for (std::uint64_t f = 0; f < faces; ++f) {
    line = lines[vertices + f];
    const auto face = [&] { return "face " + std::to_string(f) + " (line " + line_of(line) + ")"; };
    const char* at = line;
    while (*at == ' ' || *at == '\t') ++at;
    const char* const count_at = at;
    std::uint64_t count = 0;
    digits(at, &count);
    if (at == count_at) fail(face() + " does not start with its number of vertices");
    if (count == 0 || count > 9)
      fail(face() + " has " + std::string(count_at, at) + " vertices; 1 to 9 are supported");
    for (std::uint64_t k = 0; k < count; ++k) {
      while (*at == ' ' || *at == '\t') ++at;
      const char* const index_at = at;
      std::uint64_t index = 0;
      digits(at, &index);
      if (at == index_at)
        fail(face() + " lists fewer vertex indices than the " + std::to_string(count) +
             " it starts with");
      if (index >= vertices)
        fail(face() + " names vertex " + std::string(index_at, at) + ", but the file has " +
             vertex_count + " (0 to " + std::to_string(vertices - 1) + ")");
    }
  }
}

}  // namespace
}  // namespace internal

Mesh LoadMesh(const std::string& path, const Eigen::Vector3d& scale) {
  for (int k = 0; k < 3; ++k) {
    if (!std::isfinite(scale[k]) || scale[k] <= 0.0) {
      std::ostringstream out;
      out << path << ": mesh scale must be finite and > 0 on every axis, got [" << scale.x()
          << ", " << scale.y() << ", " << scale.z() << "]";
      throw Error(out.str());
    }
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec))
    throw Error(path + ": mesh file not found");

  internal::RejectTruncatedPlyHeader(path);
  Assimp::Importer importer;
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE, aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE, 80.0f);
  internal::RejectMisnamedFile(path, importer);
  if (internal::ReadAsOff(path, importer)) internal::RejectOffMisreads(path);
  // read, then post-process apart: ApplyPostProcessing validates the imported data before its
  // first step, where ReadFile with the steps ran them on it unchecked, and a PLY face without
  // indices then hit an assertion (abort) in assimp 5.2's triangulation (found by fuzzing)
  const aiScene* scene = importer.ReadFile(path, 0);
  if (scene != nullptr)
    scene = importer.ApplyPostProcessing(
        aiProcess_ValidateDataStructure | aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
        aiProcess_GenSmoothNormals | aiProcess_PreTransformVertices | aiProcess_SortByPType |
        aiProcess_FindInvalidData);
  if (scene == nullptr || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0) {
    const std::string why = importer.GetErrorString();
    throw Error(path + ": cannot read mesh: " + (why.empty() ? "incomplete scene" : why));
  }
  Mesh mesh;
  const Eigen::Vector3f s = scale.cast<float>();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) internal::AppendMesh(*scene->mMeshes[m], s, mesh);
  if (mesh.indices.empty()) throw Error(path + ": mesh file holds no triangles");
  // assimp passes on what the file says: a NaN or infinite coordinate (or one the scale makes
  // so) would poison the physics and the renderer, and a mesh without area has no surface
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const Eigen::Vector3f& p : mesh.positions) {
    if (!p.allFinite()) throw Error(path + ": mesh has a non-finite vertex coordinate (after scale)");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (((hi - lo).array() > 0.0f).count() < 2)
    throw Error(path + ": mesh has no area (its vertices lie on one line or at one point)");
  return mesh;
}

void WriteObj(const std::string& path, const Mesh& mesh, const std::string& comment) {
  GLASSBOT_CHECK(mesh.normals.size() == mesh.positions.size() &&
                 mesh.uvs.size() == mesh.positions.size() && mesh.indices.size() % 3 == 0);
  std::string text;
  std::istringstream lines(comment);
  for (std::string line; std::getline(lines, line);) text += "# " + line + "\n";
  char buf[128];
  for (const auto& p : mesh.positions) {
    std::snprintf(buf, sizeof buf, "v %.6g %.6g %.6g\n", p.x(), p.y(), p.z());
    text += buf;
  }
  for (const auto& uv : mesh.uvs) {
    std::snprintf(buf, sizeof buf, "vt %.6g %.6g\n", uv.x(), uv.y());
    text += buf;
  }
  for (const auto& n : mesh.normals) {
    std::snprintf(buf, sizeof buf, "vn %.6g %.6g %.6g\n", n.x(), n.y(), n.z());
    text += buf;
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    text += "f";
    for (int k = 0; k < 3; ++k) {
      const unsigned i = mesh.indices[t + k] + 1;
      std::snprintf(buf, sizeof buf, " %u/%u/%u", i, i, i);
      text += buf;
    }
    text += "\n";
  }
  WriteFileAtomically(path, text);
}

}  // namespace glassbot::scenes
