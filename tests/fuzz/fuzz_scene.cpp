// Fuzz harness: scene YAML through the loader (scenes::ParseScene), the meshes it names resolving
// against scenes/ so the shipped ones load through assimp.
#include "fuzz_target.hpp"
#include "glassbot/scenes/loader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return glassbot::fuzz::Run([&] {
    glassbot::scenes::ParseScene(std::string(glassbot::fuzz::AsText(data, size)), "fuzz.yaml",
                                 glassbot::fuzz::SourcePath("scenes"));
  });
}
