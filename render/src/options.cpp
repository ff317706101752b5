// Renderer options: the mild webcam preset and the bounds every field is checked against.
#include <array>
#include <cmath>
#include <sstream>

#include "glassbot/error.hpp"
#include "glassbot/named_fields.hpp"
#include "glassbot/render/renderer.hpp"

namespace glassbot::render {
namespace {

void CheckRange(const char* field, double value, double lo, double hi) {
  if (!(value >= lo && value <= hi)) {
    std::ostringstream out;
    out << "render options: " << field << " = " << value << " must be in [" << lo << ", " << hi
        << "]";
    throw Error(out.str());
  }
}

constexpr std::array kFields{
    NamedField<Options>{"near_m", &Options::near_m},
    NamedField<Options>{"far_m", &Options::far_m},
    NamedField<Options>{"refraction_alpha", &Options::refraction_alpha},
    NamedField<Options>{"highlight_gain", &Options::highlight_gain},
    NamedField<Options>{"ripple", &Options::ripple},
    NamedField<Options>{"texture_size_px", &Options::texture_size_px},
    NamedField<Options>{"reflections", &Options::reflections},
    NamedField<Options>{"mirror_scale", &Options::mirror_scale},
    NamedField<Options>{"max_mirrors", &Options::max_mirrors},
    NamedField<Options>{"environment_px", &Options::environment_px},
    NamedField<Options>{"sync_passes", &Options::sync_passes},
    NamedField<Options>{"bake_lights", &Options::bake_lights},
    NamedField<Options>{"noise_sigma", &Options::noise_sigma},
    NamedField<Options>{"blur_sigma_px", &Options::blur_sigma_px},
    NamedField<Options>{"vignetting", &Options::vignetting},
    NamedField<Options>{"jpeg_quality", &Options::jpeg_quality},
};

}  // namespace

void Options::Set(const std::string& name, const std::string& value) {
  SetNamedField(kFields, "render", *this, name, value);
}

std::vector<std::string> Options::FieldNames() { return NamedFieldNames(kFields); }

Options Options::Webcam() {
  Options options;
  options.noise_sigma = 2.0;
  options.blur_sigma_px = 0.5;
  options.vignetting = 0.25;
  return options;
}

namespace {

// The sensor models by name: the one table SensorNames and ForSensor read.
struct SensorPreset {
  const char* name;
  Options (*make)();
};
constexpr SensorPreset kSensors[] = {{"clean", [] { return Options(); }},
                                     {"webcam", &Options::Webcam}};

}  // namespace

std::vector<std::string> Options::SensorNames() {
  std::vector<std::string> names;
  for (const SensorPreset& preset : kSensors) names.emplace_back(preset.name);
  return names;
}

Options Options::ForSensor(const std::string& sensor) {
  for (const SensorPreset& preset : kSensors)
    if (sensor == preset.name) return preset.make();
  std::string names;
  for (const std::string& name : SensorNames()) names += (names.empty() ? "" : ", ") + name;
  throw Error("sensor '" + sensor + "' is not one of " + names);
}

void Options::Validate() const {
  if (!(near_m > 0.0) || !std::isfinite(near_m)) CheckRange("near_m", near_m, 1e-6, 1e6);
  if (!(far_m > near_m) || !std::isfinite(far_m)) {
    std::ostringstream out;
    out << "render options: far_m = " << far_m << " must be finite and > near_m = " << near_m;
    throw Error(out.str());
  }
  CheckRange("refraction_alpha", refraction_alpha, 0.0, 1.0);
  CheckRange("highlight_gain", highlight_gain, 0.0, 100.0);
  CheckRange("ripple", ripple, 0.0, 1.0);
  CheckRange("texture_size_px", texture_size_px, 8, 2048);
  CheckRange("mirror_scale", mirror_scale, 0.1, 1.0);
  CheckRange("max_mirrors", max_mirrors, 0, 8);
  CheckRange("environment_px", environment_px, 8, 512);
  CheckRange("noise_sigma", noise_sigma, 0.0, 50.0);
  CheckRange("blur_sigma_px", blur_sigma_px, 0.0, 10.0);
  CheckRange("vignetting", vignetting, 0.0, 0.9);
  if (jpeg_quality != 0) CheckRange("jpeg_quality", jpeg_quality, 1, 100);
}

}  // namespace glassbot::render
