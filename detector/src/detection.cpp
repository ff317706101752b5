// Enum conversions and small queries on the detector's result types.
#include "glassbot/detector/detection.hpp"

#include "glassbot/error.hpp"

namespace glassbot::detector {

std::string ToString(Mode mode) {
  switch (mode) {
    case Mode::kFast:
      return "fast";
    case Mode::kNative:
      return "native";
  }
  GLASSBOT_CHECK(false);
}

Mode ModeFromString(const std::string& text) {
  if (text == "fast") return Mode::kFast;
  if (text == "native") return Mode::kNative;
  throw Error("mode: '" + text + "' is not one of fast, native");
}

int Detection::HighlightedCount() const {
  int count = 0;
  for (const Region& region : regions) count += region.highlighted ? 1 : 0;
  return count;
}

}  // namespace glassbot::detector
