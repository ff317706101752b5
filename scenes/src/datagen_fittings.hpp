// Data generation: what holds a pane or a door (DatagenSpec's glass.fittings), drawn from an
// engine of its own so that the rest of a view is drawn exactly as without fittings.
#pragma once

#include <nlohmann/json.hpp>
#include <random>

#include "glassbot/scenes/datagen_spec.hpp"

namespace glassbot::scenes::internal {

// Draws the fittings of `pane` (shape pane, upright, standing on or above the floor) from
// `engine` into pane.fittings, each with its probability in `spec`, all made of `material`. A door
// (`door`) keeps the frame it has and takes only bars and a handle; a pane takes a frame, or else
// a floor channel or clamps. Whatever the pane cannot carry (CheckFittings: a handle on a pane too
// small for it, too many bars) is left out. Returns what was drawn, for meta.jsonl.
nlohmann::json SampleFittings(const FittingsSample& spec, bool door, int material,
                              std::mt19937_64& engine, Object& pane);

// A pane's frame (also a glass-free view's empty frame): `spec.frame`'s sizes, a sill when drawn
// and the pane's foot stands `lift` high enough for it, else jambs down to the floor.
FrameSpec SampleFrame(const FittingsSample& spec, double lift, int material,
                           std::mt19937_64& engine);

// The fittings of a pane as meta.jsonl records them.
nlohmann::json FittingsJson(const Fittings& fittings);

}  // namespace glassbot::scenes::internal
