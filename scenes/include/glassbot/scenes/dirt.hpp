// The dirt layer of a glass surface (scenes::Dirt): dust, dried streaks and fingerprint smudges
// as one seamless tile of densities that a renderer repeats over the glass.
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// One repeat of `dirt` (covering dirt.scale_m of surface) as a size_px x size_px CV_8UC3 image:
// channel 0 the density of dust and streaks, channel 1 that of fingerprint smudges (0 = clean,
// 255 = fully covered), channel 2 zero. Seamless (wraps at every edge) and a pure function of
// (dirt, size_px). Streaks run along the rows' direction, the surface's v (up on a pane).
// Throws Error if size_px is outside [8, 4096].
cv::Mat MakeDirtTile(const Dirt& dirt, int size_px);

}  // namespace glassbot::scenes
