// Enum conversions and small queries on the detector's result types.
#include "glassbot/detector/detection.hpp"

#include "glassbot/enum_names.hpp"

namespace glassbot::detector {
namespace {

constexpr EnumNames<Mode, 2> kModes{{{Mode::kFast, "fast"}, {Mode::kNative, "native"}}};

}  // namespace

std::string ToString(Mode mode) { return EnumName(kModes, mode); }

Mode ModeFromString(const std::string& text) { return EnumFromName(kModes, text, "mode"); }

int Detection::HighlightedCount() const {
  int count = 0;
  for (const Region& region : regions) count += region.highlighted ? 1 : 0;
  return count;
}

}  // namespace glassbot::detector
