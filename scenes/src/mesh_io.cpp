// Mesh files through assimp (one importer per call, so concurrent loads are safe) and the OBJ
// writer used to generate scenes/meshes/.
#include "glassbot/scenes/mesh_io.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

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
// ("propend_header"; both found by fuzzing), so such headers are refused before assimp sees them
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
    if (line_start && after < head.size() && std::isspace(static_cast<unsigned char>(head[after])))
      return;
  }
  throw Error(path + ": cannot read mesh: PLY header has no end_header line (truncated file?)");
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
