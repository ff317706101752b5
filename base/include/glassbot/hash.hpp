// FNV-1a, the one text hash of the project: fingerprints of spec and sweep files and seeds
// derived from names. Stable across platforms and runs (std::hash is not).
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace glassbot {

// 64-bit FNV-1a of `text`; `hash` chains several texts (pass the previous result).
inline std::uint64_t Fnv1a(std::string_view text, std::uint64_t hash = 0xcbf29ce484222325ULL) {
  for (unsigned char c : text) hash = (hash ^ c) * 0x100000001b3ULL;
  return hash;
}

// A hash as the 16 lowercase hex digits files record it with.
inline std::string Hex(std::uint64_t hash) {
  char buffer[17];
  std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(hash));
  return buffer;
}

}  // namespace glassbot
