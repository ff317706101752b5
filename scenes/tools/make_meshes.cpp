// Regenerates the lathed meshes shipped in scenes/meshes/ (bottles, vases, a puddle):
//   build/release/scenes/glassbot_make_meshes scenes/meshes
// Each is MakeLathe of the (radius, z) profile below, written by WriteObj; units are metres,
// z up, base at z = 0.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <vector>

#include "glassbot/scenes/mesh_io.hpp"
#include "glassbot/scenes/primitives.hpp"

namespace {

struct Shipped {
  const char* file;
  const char* what;
  int segments;
  std::vector<Eigen::Vector2d> profile;  // (radius, z) in m, outside upwards, inside downwards
};

const std::vector<Shipped>& Meshes() {
  static const std::vector<Shipped> kMeshes = {
      {"bottle.obj", "0.5 l clear plastic water bottle: solid outer skin, two ribs, neck, cap ring",
       32,
       {{0.028, 0.0}, {0.0325, 0.006}, {0.0325, 0.05}, {0.0300, 0.055}, {0.0325, 0.06},
        {0.0325, 0.10}, {0.0300, 0.105}, {0.0325, 0.11}, {0.0325, 0.13}, {0.0300, 0.15},
        {0.0200, 0.175}, {0.0135, 0.19}, {0.0135, 0.205}, {0.0150, 0.205}, {0.0150, 0.22}}},
      {"vase.obj", "tall glass flower vase, hollow: 4 mm wall, 12 mm base, flared lip", 32,
       {{0.055, 0.0}, {0.060, 0.005}, {0.085, 0.08}, {0.090, 0.13}, {0.075, 0.22},
        {0.050, 0.32}, {0.055, 0.37}, {0.065, 0.40}, {0.061, 0.40}, {0.051, 0.37},
        {0.046, 0.32}, {0.071, 0.22}, {0.086, 0.13}, {0.081, 0.08}, {0.056, 0.012},
        {0.0, 0.012}}},
      {"vase_cylinder.obj", "straight cylindrical glass vase, hollow: 4 mm wall, 10 mm base", 32,
       {{0.06, 0.0}, {0.06, 0.25}, {0.056, 0.25}, {0.056, 0.01}, {0.0, 0.01}}},
      {"puddle.obj", "water puddle, 1 m across, 4 mm high, slightly domed with a tapered edge", 40,
       {{0.5, 0.0}, {0.46, 0.0025}, {0.30, 0.0035}, {0.0, 0.004}}},
  };
  return kMeshes;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s OUT_DIR\n", argv[0]);
    return 2;
  }
  try {
    std::filesystem::create_directories(argv[1]);
    for (const Shipped& m : Meshes()) {
      const std::string path = (std::filesystem::path(argv[1]) / m.file).string();
      glassbot::scenes::WriteObj(
          path, glassbot::scenes::MakeLathe(m.profile, m.segments),
          std::string(m.what) +
              "\nmade by scenes/tools/make_meshes.cpp (MakeLathe + WriteObj); metres, z up");
      std::printf("%s\n", path.c_str());
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  return 0;
}
