// Procedural textures of opaque materials (tiles, wood, carpet, brick, stripes, posters) and image
// textures, made as one seamless tile that a renderer repeats over a surface.
#pragma once

#include <opencv2/core.hpp>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

// One repeat of `texture` as a size_px x size_px CV_8UC3 image in BGR order.
//
// Colour: Texture::color_a / color_b are linear RGB in [0, 1]; the tile is sRGB-encoded
// (IEC 61966-2-1 transfer function, rounded to 8 bits), i.e. what an image file holds. A renderer
// that shades in linear light uploads it as GL_SRGB8 (or applies SrgbToLinear per texel).
//
// Procedural kinds are seamless: the last column continues into the first and the last row
// into the first, so GL_REPEAT wrapping shows no seam. They are a pure function of
// (texture, size_px): `texture.seed` drives the variation (plank grain, tile shades, poster
// layout). kNone is flat color_a. kImage reads `texture.image` with cv::imread and resizes it to
// size_px (seamless only if the file is); colours are not applied to it.
//
// Throws Error if size_px is outside [8, 4096], or for kImage when the file is missing or not
// a readable image (the message names the file).
cv::Mat MakeTextureTile(const Texture& texture, int size_px);

}  // namespace glassbot::scenes
