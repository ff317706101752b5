// Validation of the detector options: every field against its documented range.
#include "glassbot/detector/options.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/named_fields.hpp"

namespace glassbot::detector {

namespace {

template <typename T>
void Require(bool ok, const char* field, T value, const char* bound) {
  if (ok) return;
  std::ostringstream out;
  out << "detector option " << field << " = " << value << " violates " << bound;
  throw Error(out.str());
}

void RequirePositive(double value, const char* field) {
  Require(std::isfinite(value) && value > 0.0, field, value, "> 0");
}

// Every numeric field by name, for Set (mode has its own flag and parser).
#define GLASSBOT_FIELD(name) NamedField<Options>{#name, &Options::name}
constexpr std::array kFields{
    GLASSBOT_FIELD(threads),           GLASSBOT_FIELD(rows),
    GLASSBOT_FIELD(cols),              GLASSBOT_FIELD(detection_ratio_threshold),
    GLASSBOT_FIELD(reference_width_px), GLASSBOT_FIELD(analysis_width_px),
    GLASSBOT_FIELD(interior_stride_px),
    GLASSBOT_FIELD(exterior_stride_px), GLASSBOT_FIELD(clusters),
    GLASSBOT_FIELD(kmeans_iterations), GLASSBOT_FIELD(kmeans_subsample),
    GLASSBOT_FIELD(k),
    GLASSBOT_FIELD(sigma_c),           GLASSBOT_FIELD(sigma_d),
    GLASSBOT_FIELD(sigma_distance_px), GLASSBOT_FIELD(mask_offset_px),
    GLASSBOT_FIELD(min_candidates),    GLASSBOT_FIELD(mask_growth),
    GLASSBOT_FIELD(smoothing_px),      GLASSBOT_FIELD(patch_radius_px),
    GLASSBOT_FIELD(ncc_samples),       GLASSBOT_FIELD(highlight_min_intensity),
    GLASSBOT_FIELD(highlight_max_saturation), GLASSBOT_FIELD(highlight_min_excess),
    GLASSBOT_FIELD(highlight_window_px),
};
#undef GLASSBOT_FIELD

}  // namespace

void Options::Set(const std::string& name, const std::string& value) {
  SetNamedField(kFields, "detector", *this, name, value);
}

std::vector<std::string> Options::FieldNames() { return NamedFieldNames(kFields); }

void Options::Validate() const {
  Require(threads >= 1 && threads <= 64, "threads", threads, "[1, 64]");
  Require(rows >= 1 && rows <= 32, "rows", rows, "[1, 32]");
  Require(cols >= 1 && cols <= 32, "cols", cols, "[1, 32]");
  Require(detection_ratio_threshold >= 0.0 && detection_ratio_threshold < 1.0,
          "detection_ratio_threshold", detection_ratio_threshold, "[0, 1)");
  RequirePositive(reference_width_px, "reference_width_px");
  Require(analysis_width_px == 0 || (analysis_width_px >= 16 && analysis_width_px <= 16384),
          "analysis_width_px", analysis_width_px, "0 or [16, 16384]");
  RequirePositive(exterior_stride_px, "exterior_stride_px");
  Require(std::isfinite(interior_stride_px) && interior_stride_px >= exterior_stride_px,
          "interior_stride_px", interior_stride_px, ">= exterior_stride_px");
  Require(clusters >= 1 && clusters <= 64, "clusters", clusters, "[1, 64]");
  Require(kmeans_iterations >= 1 && kmeans_iterations <= 1000, "kmeans_iterations",
          kmeans_iterations, "[1, 1000]");
  Require(kmeans_subsample >= 1 && kmeans_subsample <= 8, "kmeans_subsample", kmeans_subsample,
          "[1, 8]");
  Require(k >= 1 && k <= 1024, "k", k, "[1, 1024]");
  RequirePositive(sigma_c, "sigma_c");
  RequirePositive(sigma_d, "sigma_d");
  RequirePositive(sigma_distance_px, "sigma_distance_px");
  Require(std::isfinite(mask_offset_px), "mask_offset_px", mask_offset_px, "finite");
  Require(min_candidates >= 1 && min_candidates <= 4096, "min_candidates", min_candidates,
          "[1, 4096]");
  Require(std::isfinite(mask_growth) && mask_growth > 1.0, "mask_growth", mask_growth, "> 1");
  RequirePositive(smoothing_px, "smoothing_px");
  RequirePositive(patch_radius_px, "patch_radius_px");
  Require(ncc_samples >= 2 && ncc_samples <= 15, "ncc_samples", ncc_samples, "[2, 15]");
  Require(highlight_min_intensity >= 0 && highlight_min_intensity <= 255,
          "highlight_min_intensity", highlight_min_intensity, "[0, 255]");
  Require(highlight_max_saturation >= 0 && highlight_max_saturation <= 255,
          "highlight_max_saturation", highlight_max_saturation, "[0, 255]");
  Require(highlight_min_excess >= 0 && highlight_min_excess <= 255, "highlight_min_excess",
          highlight_min_excess, "[0, 255]");
  RequirePositive(highlight_window_px, "highlight_window_px");
}

}  // namespace glassbot::detector
