// Fuzz harness: a mesh file through scenes::LoadMesh (assimp). The first byte picks the file's
// extension, which is how assimp chooses its importer; the rest is the file.
#include <array>

#include "fuzz_target.hpp"
#include "glassbot/scenes/mesh_io.hpp"

namespace {
// the formats scenes/README.md names for `mesh:` objects
constexpr std::array<const char*, 6> kExtensions = {"obj", "stl", "ply", "gltf", "glb", "off"};
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const std::string ext = kExtensions[data[0] % kExtensions.size()];
  const std::string path =
      glassbot::fuzz::WriteTempFile("mesh." + ext, glassbot::fuzz::AsText(data + 1, size - 1));
  return glassbot::fuzz::Run([&] { glassbot::scenes::LoadMesh(path); });
}
