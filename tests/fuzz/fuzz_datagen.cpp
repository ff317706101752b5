// Fuzz harness: a datagen spec (scenes::ParseDatagenSpec, base scenes resolving against
// scenes/datagen/), then its first sample, as `glassbot datagen` draws it before rendering.
#include "fuzz_target.hpp"
#include "glassbot/scenes/datagen_spec.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return glassbot::fuzz::Run([&] {
    const glassbot::scenes::DatagenSpec spec = glassbot::scenes::ParseDatagenSpec(
        std::string(glassbot::fuzz::AsText(data, size)), "fuzz_datagen.yaml",
        glassbot::fuzz::SourcePath("scenes/datagen"));
    glassbot::scenes::SampleDatagen(spec, 1, 0);
  });
}
