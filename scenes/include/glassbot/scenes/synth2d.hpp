// Bootstrap training data for the detector without a renderer: photographs-like views of
// textured floors and walls with pasted "glass" patches that carry the cues of paper section II
// (tint, blur, refraction, lowered contrast and saturation, specular highlights) and opaque
// patches as negatives, with a per-pixel ground-truth mask.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "glassbot/scenes/scene.hpp"

namespace glassbot::scenes {

struct Synth2dOptions {
  int width = 320;   // image width (px), [32, 4096]
  int height = 240;  // image height (px), [32, 4096]
  // Texture families the floor and wall surfaces are drawn from (opaque textured objects too).
  // Non-empty, procedural kinds only (tiles, wood, carpet, brick, stripes, poster); use disjoint
  // lists for training and test sets.
  std::vector<TextureKind> families{TextureKind::kTiles,   TextureKind::kWood,
                                    TextureKind::kCarpet,  TextureKind::kBrick,
                                    TextureKind::kStripes, TextureKind::kPoster};
  double p_no_glass = 0.15;  // probability that an image holds no glass at all, [0, 1]
  int max_glass = 3;         // glass patches in a glass image: uniform in [1, max_glass], [1, 12]
  int max_opaque = 3;        // opaque patches per image: uniform in [0, max_opaque], [0, 12]
  double p_shadow = 0.5;     // probability of a soft shadow patch (a negative that darkens), [0, 1]
  // Relative frequency of the glass shapes (>= 0, not all zero): panes (windows, doors,
  // partitions), bottle-like lathe silhouettes (bottles, tumblers, vases), ellipses (bowls,
  // round table tops, lids), spill blobs on the floor.
  double weight_pane = 1.0, weight_bottle = 1.0, weight_ellipse = 0.6, weight_spill = 0.6;
  // Per-patch glass strength is uniform in [strength_min, strength_max], 0 < min <= max <= 1;
  // every cue below is scaled by strength times its own random factor in [0.25, 1], so patches
  // range from nearly invisible to clearly visible and the cues vary independently.
  double strength_min = 0.15;
  double strength_max = 1.0;
  double refraction_px = 9.0;  // background displacement at strength 1 (px at 640 width), [0, 40]
  double blur_px = 2.4;        // blur sigma of the seen-through background at strength 1 (px at
                               // 640 width), [0, 10]
  double tint = 0.10;          // largest relative colour change of the tint at strength 1, [0, 0.5]
  double veil = 0.30;          // blend toward the reflected veil at strength 1, [0, 0.9]:
                               // lowers Michelson contrast
  double desaturation = 0.35;  // fraction of chroma removed at strength 1, [0, 1]
  double p_highlight = 0.75;   // probability that a glass patch carries specular highlights, [0, 1]
  double p_opaque_highlight = 0.35;  // same for shiny opaque objects (so highlights alone do not
                                     // mean glass), [0, 1]
  // Probability that the background carries glints: small bright spots and short streaks that
  // are not glass (a lamp, a shiny fitting, sky between leaves, a white star on a flag), which
  // real photographs are full of. Without them a highlight-like spot is glass in almost every
  // training image, and the ensemble learns that a highlight alone means glass. [0, 1]
  double p_glints = 0.5;
  int max_glints = 8;  // glints in an image that has them: uniform in [1, max_glints], [1, 64]
  double noise_sigma = 2.5;  // largest sensor noise sigma (8-bit levels), per image uniform in
                             // [0.3, noise_sigma], [0, 20]
  double p_jpeg = 0.5;       // probability of a JPEG round trip (quality 55..95), [0, 1]
  // Also return the same image with the glass left out (everything else identical, same noise),
  // for tests and cue measurements. Costs about a third more time.
  bool keep_glass_free = false;

  // Throws Error naming the field and the violated bound.
  void Validate() const;
};

// One pasted patch, as listed in meta.jsonl.
struct Synth2dPatch {
  std::string kind;       // glass: pane, bottle, ellipse, spill; opaque: box, cylinder,
                          // textured, blob, frame (of a pane); shadow (neither)
  bool glass = false;     // in the mask
  double strength = 0.0;  // glass strength in [strength_min, strength_max]; 0 for others
  cv::Rect bbox;          // clipped to the image
  int visible_px = 0;     // pixels it owns in the final image (after occlusion)
  // the cue magnitudes actually applied (glass only; 0 otherwise)
  double refraction_px = 0, blur_px = 0, tint = 0, veil = 0, desaturation = 0;
  int highlights = 0;  // number of highlight strokes
};

struct Synth2dSample {
  cv::Mat bgr;             // CV_8UC3
  cv::Mat mask;            // CV_8UC1, 255 where glass is the front-most surface, else 0
  cv::Mat labels;          // CV_8UC1: 0 background, 1 opaque object, 2 glass (renderer's Label)
  cv::Mat bgr_glass_free;  // CV_8UC3, only with Synth2dOptions::keep_glass_free
  int index = 0;
  std::string layout;                 // floor, wall, floor_wall or corner
  std::vector<TextureKind> surfaces;  // family of each background surface
  std::vector<Synth2dPatch> patches;  // in painting order (far to near)
  int glints = 0;                     // background glints (Synth2dOptions::p_glints)
};

// Parses "tiles,wood,..." into families; throws Error naming any unknown or non-procedural name.
std::vector<TextureKind> ParseTextureFamilies(const std::string& list);

// One image of the data set. A pure function of (options, seed, index): the engine is a
// std::mt19937_64 seeded from a hash of seed and index, so samples can be made in any order or
// in parallel. Throws Error if the options are invalid.
Synth2dSample GenerateSynth2d(const Synth2dOptions& options, std::uint64_t seed, int index);

// The meta.jsonl line of a sample (no trailing newline): index, layout, family (of the first
// surface: the floor if there is one), surfaces, glass_px, glints, and the patches (kind, glass,
// bbox, visible_px, highlights; for glass also strength and the applied cue magnitudes).
std::string Synth2dMetaJson(const Synth2dSample& sample);

// Writes samples 0..count-1 as DIR/images/NNNNN.png, DIR/masks/NNNNN.png and DIR/meta.jsonl
// (one line per image). Files are written atomically; meta.jsonl last. Throws Error if count < 1,
// the options are invalid or DIR cannot be written.
void WriteSynth2dDataset(const std::string& dir, int count, std::uint64_t seed,
                         const Synth2dOptions& options);

}  // namespace glassbot::scenes
