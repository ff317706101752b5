// The draws the scene generators (datagen views, textures, dirt) make from their own
// std::mt19937_64, one definition each so that every generator draws alike.
#pragma once

#include <random>

namespace glassbot::scenes::internal {

// a real uniform in [lo, hi)
inline double Uniform(std::mt19937_64& engine, double lo, double hi) {
  return std::uniform_real_distribution<double>(lo, hi)(engine);
}

// an integer uniform in [lo, hi]
inline int UniformInt(std::mt19937_64& engine, int lo, int hi) {
  return std::uniform_int_distribution<int>(lo, hi)(engine);
}

// true with probability p
inline bool Chance(double p, std::mt19937_64& engine) { return Uniform(engine, 0.0, 1.0) < p; }

}  // namespace glassbot::scenes::internal
