// What every fuzz harness shares: bad input must end in glassbot::Error of kind kBadInput (the
// CLI's exit 2); any other exception, an internal check, a crash or a sanitizer report is a bug.
#pragma once

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "glassbot/error.hpp"

namespace glassbot::fuzz {

// Runs one input through `body`: a kBadInput Error is the expected end of bad input; a
// kInternal one means our own invariant broke on input we should have refused, so it aborts
// (libFuzzer keeps the input). Other exceptions escape and terminate, which libFuzzer reports.
template <typename Body>
int Run(Body&& body) {
  try {
    body();
  } catch (const Error& e) {
    if (e.kind() != Error::Kind::kBadInput) {
      std::fprintf(stderr, "fuzz: internal error on this input: %s\n", e.what());
      std::abort();
    }
  }
  return 0;
}

inline std::string_view AsText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

// A file of this process's own under the temporary folder, rewritten per input, for readers
// that only take paths (assimp, cv::imread).
inline std::string WriteTempFile(const std::string& name, std::string_view bytes) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("glassbot_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return path.string();
}

// The source tree, compiled in: scenes name meshes and sweeps name scenes relative to it.
inline std::string SourcePath(const std::string& relative) {
  return std::string(GLASSBOT_SOURCE_DIR) + "/" + relative;
}

}  // namespace glassbot::fuzz
