// Checks of a parsed scene as a whole (where things are, not what a key holds), run by the
// loader after every section has parsed.
#pragma once

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes::internal {

// A point light inside an opaque solid (a wall, a box, the floor slab) is refused: lights cast no
// shadows here, so it would light the room through the wall as if the wall were not there.
// Throws Error "SOURCE: lights[I].position: [x, y, z] is inside 'NAME' ...".
void CheckLights(const Scene& scene);

}  // namespace glassbot::scenes::internal
