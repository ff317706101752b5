// The episode summary as a JSON object: summary.json of `glassbot run` and one line of a
// sweep's episodes.jsonl carry the same fields.
#pragma once

#include <nlohmann/json.hpp>

#include "glassbot/sim/episode.hpp"

namespace glassbot::sim::internal {

nlohmann::ordered_json SummaryJson(const EpisodeSummary& summary);

}  // namespace glassbot::sim::internal
