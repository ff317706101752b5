// What holds a glass pane (frame, mullions, transoms, floor channel, clamps, handle) turned into
// scene objects: ordinary opaque structure, so physics, renderer and ground truth need nothing new.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// A fitting that does not fit its pane: the key under the pane's entry in the scene file
// ("clamps.inset", "" for the pane itself) and what is wrong.
struct FittingProblem {
  std::string key;
  std::string what;
};

// A handle of `type` with that type's default sizes (scenes/README.md, "Fittings"): a pull bar
// 0.3 m long, 25 mm thick, 65 mm off the glass; a knob 60 mm across, 70 mm off it; a push plate
// 0.3 x 0.1 m, 3 mm thick.
HandleSpec HandleDefaults(HandleType type);

// The first of `pane`'s fittings (Object::fittings) that its shape, size, pose or physics cannot
// carry, or nullopt when all fit (also when it has none). Checked: fittings only on a static (not
// dynamic) pane; every depth more than the pane's thickness, so the glass ends inside the part
// that holds it; bars leave glass between them; clamps fit along their edge and clamp no framed or
// channelled edge; a floor channel only without a sill; the handle within the glass; a sill, a
// floor channel, jambs to the floor and a handle (heights above the floor) only on an upright
// pane (roll = pitch = 0) whose parts stay above the floor.
std::optional<FittingProblem> CheckFittings(const Object& pane);

// The parts of `pane`'s fittings as scene objects, in the order frame (head, jambs, sill),
// mullions, transoms, floor channel, clamps, handle: boxes, vertical cylinders and spheres named
// "PANE/PART" (e.g. "door/frame_head", "door/mullion_0", "door/clamp_bottom_1",
// "door/handle_front"), with role structure (background in the labels, like a wall), static
// physics, Object::fitting their kind and Object::fitted_to the pane's name. Each is placed in the
// pane's frame and turned with it: its pose has the pane's roll, pitch and yaw. Every part lies
// outside the glass or encloses the part of the glass it covers, so the glass mask loses exactly
// the pixels the parts hide, and a frame none seen head-on. Throws Error "PANE: KEY: what" when
// CheckFittings finds a problem.
std::vector<Object> MakeFittings(const Object& pane);

// Regenerates the parts of every pane with fittings from the pane's current pose and size (a
// sweep moved or resized it): each object MakeFittings names is replaced where it stands in
// Scene::objects. Throws Error as MakeFittings does when a part no longer fits.
void RefitFittings(Scene& scene);

}  // namespace glassbot::scenes
