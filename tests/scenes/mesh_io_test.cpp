// Meshes load through assimp from OBJ, STL, PLY, OFF and glTF; bad files are clear errors.
#include "glassbot/scenes/mesh_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "glassbot/error.hpp"
#include "glassbot/scenes/primitives.hpp"
#include "mesh_checks.hpp"
#include "temp_dir.hpp"

namespace glassbot::scenes {
namespace {

using ::testing::HasSubstr;
using testing::ClosedAndOriented;
using testing::SignedVolume;
using testing::TempDir;
using testing::WellFormed;
using testing::WindingMatchesNormals;

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

// the 12 triangles of a box as flat (a, b, c) position triples
std::vector<std::array<Eigen::Vector3f, 3>> Triangles(const Mesh& mesh) {
  std::vector<std::array<Eigen::Vector3f, 3>> out;
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    out.push_back({mesh.positions[mesh.indices[t]], mesh.positions[mesh.indices[t + 1]],
                   mesh.positions[mesh.indices[t + 2]]});
  return out;
}

std::string AsciiStl(const Mesh& mesh) {
  std::ostringstream out;
  out << "solid box\n";
  for (const auto& tri : Triangles(mesh)) {
    const Eigen::Vector3f n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized();
    out << " facet normal " << n.x() << " " << n.y() << " " << n.z() << "\n  outer loop\n";
    for (const auto& p : tri) out << "   vertex " << p.x() << " " << p.y() << " " << p.z() << "\n";
    out << "  endloop\n endfacet\n";
  }
  out << "endsolid box\n";
  return out.str();
}

// a PLY without normals: the loader has to generate them
std::string AsciiPly(const Mesh& mesh) {
  std::ostringstream out;
  out << "ply\nformat ascii 1.0\nelement vertex " << mesh.positions.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nelement face "
      << mesh.indices.size() / 3 << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& p : mesh.positions) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3)
    out << "3 " << mesh.indices[t] << " " << mesh.indices[t + 1] << " " << mesh.indices[t + 2]
        << "\n";
  return out.str();
}

void ExpectBoxOfSize(const Mesh& mesh, const Eigen::Vector3f& size) {
  ASSERT_TRUE(WellFormed(mesh));
  EXPECT_TRUE(ClosedAndOriented(mesh));
  EXPECT_TRUE(WindingMatchesNormals(mesh));
  EXPECT_TRUE(Bounds(mesh).sizes().isApprox(size, 1e-5f)) << Bounds(mesh).sizes().transpose();
  EXPECT_NEAR(SignedVolume(mesh), size.prod(), 1e-5);
}

std::string MeshErrorOf(const std::string& path) {
  try {
    LoadMesh(path);
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), Error::Kind::kBadInput);
    return e.what();
  }
  return "no error";
}

TEST(LoadMeshTest, ObjWrittenByWriteObjRoundTripsWithScale) {
  TempDir dir;
  const Mesh box = MakeBox({1.0, 2.0, 3.0});
  WriteObj(dir.File("box.obj"), box, "a test box\nsecond line");
  const Mesh loaded = LoadMesh(dir.File("box.obj"), {2.0, 1.0, 0.5});
  ExpectBoxOfSize(loaded, {2.0f, 2.0f, 1.5f});
  // uvs come from the file: the largest metre coordinate of the unscaled box is 3
  float max_uv = 0.0f;
  for (const auto& uv : loaded.uvs) max_uv = std::max(max_uv, uv.maxCoeff());
  EXPECT_NEAR(max_uv, 3.0f, 1e-5f);
}

TEST(LoadMeshTest, StlJoinsIdenticalVertices) {
  TempDir dir;
  WriteText(dir.File("box.stl"), AsciiStl(MakeBox({0.5, 0.5, 0.5})));
  const Mesh loaded = LoadMesh(dir.File("box.stl"));
  ExpectBoxOfSize(loaded, {0.5f, 0.5f, 0.5f});
  // STL repeats every corner per triangle (36); joined, a flat-shaded box keeps 4 per face
  EXPECT_LE(loaded.positions.size(), 24u);
}

TEST(LoadMeshTest, PlyWithoutNormalsGetsOutwardNormals) {
  TempDir dir;
  WriteText(dir.File("box.ply"), AsciiPly(MakeBox({0.4, 0.6, 0.8})));
  const Mesh loaded = LoadMesh(dir.File("box.ply"));
  ExpectBoxOfSize(loaded, {0.4f, 0.6f, 0.8f});
  for (std::size_t i = 0; i < loaded.positions.size(); ++i)
    EXPECT_GT(loaded.normals[i].dot(loaded.positions[i]), 0.0f);
}

TEST(LoadMeshTest, LatheBottleSurvivesTheObjRoundTrip) {
  TempDir dir;
  const Mesh bottle = MakeLathe({{0.04, 0.0}, {0.04, 0.16}, {0.015, 0.22}, {0.015, 0.25}}, 16);
  WriteObj(dir.File("bottle.obj"), bottle);
  const Mesh loaded = LoadMesh(dir.File("bottle.obj"));
  ASSERT_TRUE(WellFormed(loaded));
  EXPECT_TRUE(ClosedAndOriented(loaded));
  EXPECT_NEAR(SignedVolume(loaded), SignedVolume(bottle), 1e-6);
}

TEST(LoadMeshTest, MissingFileNamesThePath) {
  TempDir dir;
  const std::string path = dir.File("nope.obj");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(path + ": mesh file not found"));
}

TEST(LoadMeshTest, UnparsableFileIsAnErrorWithAssimpsReason) {
  TempDir dir;
  const std::string path = dir.File("broken.ply");
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex banana\nend_header\n1 2\n");
  const std::string message = MeshErrorOf(path);
  EXPECT_THAT(message, HasSubstr(path + ": cannot read mesh: "));
  EXPECT_GT(message.size(), (path + ": cannot read mesh: ").size() + 5);  // assimp said why
}

TEST(LoadMeshTest, TruncatedPlyHeaderIsAnErrorNotAHang) {
  TempDir dir;
  const std::string path = dir.File("truncated.ply");
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 8\n");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: PLY header has no end_header"));
  // found by fuzzing (tests/data/fuzz/mesh/ply_end_header_run_on.bin): text run on after
  // end_header on its line hung assimp as a missing one does
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 1\nproperty list uchar int vertex_indices\n"
                  "end_headervn \n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: PLY header has no end_header"));
  // and followed by a vertical tab (tests/data/fuzz/mesh/ply_end_header_vertical_tab.bin)
  WriteText(path,
            "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
            "property float z\nend_header\v0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: PLY header has no end_header"));
  // and joined to the line before it (tests/data/fuzz/mesh/ply_end_header_joined.bin)
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "propend_header\n0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: PLY header has no end_header"));
}

// found by fuzzing (tests/data/fuzz/mesh/ply_face_without_indices.bin): a face of no indices
// aborted the process in an assertion of assimp's triangulation; it is now assimp's validation
// error, named with the file
TEST(LoadMeshTest, AFaceWithoutIndicesIsAnErrorNotAnAbort) {
  TempDir dir;
  const std::string path = dir.File("empty_face.ply");
  WriteText(path, "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                  "property float z\nelement face 2\nproperty list uchar int vertex_indices\n"
                  "end_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(path + ": cannot read mesh: Validation failed: "
                                                  "aiMesh::mFaces[1].mNumIndices is 0"));
}

// OFF: a header line, vertex lines, face lines (count, then indices); comments and the edge count
TEST(LoadMeshTest, OffFileLoads) {
  TempDir dir;
  const std::string path = dir.File("quad.off");
  WriteText(path, "OFF\n# a unit square as one quad\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                  "4 0 1 2 3\n");
  const Mesh mesh = LoadMesh(path);
  EXPECT_EQ(mesh.indices.size(), 6u);  // two triangles
  EXPECT_TRUE(Bounds(mesh).sizes().isApprox(Eigen::Vector3f(1, 1, 0)));
}

// found by fuzzing (tests/data/fuzz/mesh/off_*.bin): assimp's OFF reader allocates what the
// header says (crash-0673: 3.3e9 faces, 53 GB) and drops a face line without a vertex count by
// decrementing its face count, which wrapped below zero and crashed ReadFile (SEGV); the file is
// now read against its header first and such lines refused, naming them
TEST(LoadMeshTest, AnOffFileThatDisagreesWithItsHeaderIsAnErrorNotACrash) {
  TempDir dir;
  const std::string path = dir.File("bad.off");
  const std::string triangle = "0 0 0\n1 0 0\n0 1 0\n";
  WriteText(path, "OFF\n3 1 0\n" + triangle + "usemtl a\n0\n3 0 1 2\n");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: OFF face 0 (line 6) does not "
                               "start with its number of vertices"));
  WriteText(path, "OFF\n3 11111111111 0\n" + triangle + "3 0 1 2\n");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: OFF header says 3 vertices and 11111111111 "
                               "faces, but the file has only 4 lines after it (truncated file?)"));
  WriteText(path, "OFF\n3 1 0\n" + triangle + "3 0 1 3\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(path + ": cannot read mesh: OFF face 0 (line 6) names "
                                                  "vertex 3, but the file has 3 (0 to 2)"));
  WriteText(path, "OFF\n3 1 0\n" + triangle + "3 0 1\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(": OFF face 0 (line 6) lists fewer vertex indices than "
                                           "the 3 it starts with"));
  WriteText(path, "OFF\n3 1 0\n" + triangle + "12 0 1 2 0 1 2 0 1 2 0 1 2\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(": OFF face 0 (line 6) has 12 vertices; 1 to 9 are"));
  WriteText(path, "OFF\n3 1 0\n" + triangle + "3 0 1 2" + std::string(5000, ' ') + "\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(": OFF line 6 is longer than 4095 characters"));
}

// glTF 2.0: one triangle, its buffer inline
constexpr const char* kTriangleGltf =
    R"({"asset":{"version":"2.0"},"scene":0,"scenes":[{"nodes":[0]}],"nodes":[{"mesh":0}],)"
    R"("meshes":[{"primitives":[{"attributes":{"POSITION":0},"indices":1}]}],)"
    R"("buffers":[{"byteLength":44,"uri":"data:application/octet-stream;base64,)"
    R"(AAAAAAAAAAAAAAAAAACAPwAAAAAAAAAAAAAAAAAAgD8AAAAAAAABAAIAAAA="}],)"
    R"("bufferViews":[{"buffer":0,"byteOffset":0,"byteLength":36},)"
    R"({"buffer":0,"byteOffset":36,"byteLength":6}],)"
    R"("accessors":[{"bufferView":0,"componentType":5126,"count":3,"type":"VEC3",)"
    R"("min":[0,0,0],"max":[1,1,0]},{"bufferView":1,"componentType":5123,"count":3,)"
    R"("type":"SCALAR"}]})";

// found by fuzzing (tests/data/fuzz/mesh/gltf_not_gltf_read_as_quick3d.bin): a .gltf that assimp's
// two glTF readers refuse went to whichever other reader found its signature in the data (there
// the Quick3D one, which reserved 1.7 TB); a file is read as what its extension says or not at all
TEST(LoadMeshTest, AGltfFileLoadsAndOneThatIsNotIsAnError) {
  TempDir dir;
  const std::string path = dir.File("triangle.gltf");
  WriteText(path, kTriangleGltf);
  EXPECT_EQ(LoadMesh(path).indices.size(), 3u);
  WriteText(path, "quick3ds\r\r\r\r-\r\r\r\r`\r\r\r\r\r\r\b");
  EXPECT_THAT(MeshErrorOf(path),
              HasSubstr(path + ": cannot read mesh: not a .gltf file (refused by "
                               "assimp's glTF Importer and glTF2 Importer)"));
}

TEST(LoadMeshTest, UnknownFormatIsAnError) {
  TempDir dir;
  const std::string path = dir.File("box.xyz123");
  WriteText(path, "this is not a mesh\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(path + ": cannot read mesh"));
}

TEST(LoadMeshTest, FileWithoutTrianglesIsAnError) {
  TempDir dir;
  const std::string path = dir.File("points.obj");
  WriteText(path, "v 0 0 0\nv 1 0 0\nl 1 2\n");
  EXPECT_THAT(MeshErrorOf(path), HasSubstr(path));
}

// what assimp passes on from the file unchecked: a zero-size mesh (every triangle on a line)
// and coordinates that are NaN or infinite, or become so with the scale
TEST(LoadMeshTest, AMeshWithoutAreaOrWithNonFiniteCoordinatesIsAnError) {
  TempDir dir;
  const std::string line = dir.File("line.obj");
  WriteText(line, "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n");
  EXPECT_THAT(MeshErrorOf(line), HasSubstr(line + ": mesh has no area"));
  const std::string nan = dir.File("nan.obj");
  WriteText(nan, "v 0 0 0\nv 1 0 0\nv 0 nan 1\nf 1 2 3\n");
  EXPECT_THAT(MeshErrorOf(nan), HasSubstr(nan + ": "));  // assimp's FindInvalidData or ours
  const std::string big = dir.File("big.obj");
  WriteText(big, "v 0 0 0\nv 3e38 0 0\nv 0 1 0\nf 1 2 3\n");
  EXPECT_NO_THROW(LoadMesh(big));
  EXPECT_THROW(LoadMesh(big, {10.0, 1.0, 1.0}), Error);
}

TEST(LoadMeshTest, NonPositiveScaleIsAnError) {
  TempDir dir;
  WriteObj(dir.File("box.obj"), MakeBox({1.0, 1.0, 1.0}));
  try {
    LoadMesh(dir.File("box.obj"), {1.0, -1.0, 1.0});
    FAIL();
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("scale"));
  }
}

}  // namespace
}  // namespace glassbot::scenes
