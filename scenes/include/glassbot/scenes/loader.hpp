// The YAML scene format (documented key by key in scenes/README.md): parsing, validation,
// shorthand expansion (floor, walls, room) and mesh generation or loading.
#pragma once

#include <string>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// Reads and parses the scene file at `path`; mesh and image paths resolve against its folder.
// The scene's name is the file stem. Throws Error (kBadInput) as ParseScene does, or naming the
// path when it cannot be read.
Scene LoadScene(const std::string& path);

// Parses scene text. `source_name` is used in messages and for the scene's name (its stem);
// relative mesh and image paths resolve against `base_dir`. Every object comes back with its
// mesh filled (primitives tessellated, files loaded through assimp, each file once). Throws
// Error "SOURCE:LINE:COLUMN: KEY.PATH: what is wrong, got VALUE" for malformed YAML, an unknown
// key (with the closest known key suggested), a wrong type, a non-finite number, a size <= 0, an
// unknown material, a duplicate name, or a mesh file that is missing or does not parse.
Scene ParseScene(const std::string& yaml_text, const std::string& source_name,
                 const std::string& base_dir = ".");

}  // namespace glassbot::scenes
