// What a detection says of the floor in each image column: its lowest glass pixel, the foot of
// what stands there (a pane, a bottle, a door) or the near edge of what lies there (a spill). The
// local planner projects these onto the floor; `glassbot eval` scores them against the masks.
#pragma once

#include <vector>

#include "glassbot/detector/detection.hpp"

namespace glassbot::detector {

// The lowest glass pixel of every column of a detection's image, in that image's pixels
// (width x height: the probability map's size where there is one, else the detection's).
// With a probability map: the lowest pixel >= glass_probability. Without one (the
// collective-reward detector classifies point nodes on a grid, not pixels): every transparent
// node stands for the stride x stride block of pixels around it, the stride being the smallest
// gap between two nodes of a row, so a column's lowest glass pixel is the bottom of the lowest
// transparent node's block that covers it. The region grid alone is not read: a highlighted
// bottom region spans the image's lower third and would put glass under the robot's nose.
struct GlassColumns {
  int width = 0, height = 0;
  std::vector<int> lowest_row;  // width entries; -1 = no glass in the column
};
GlassColumns LowestGlass(const Detection& detection, double glass_probability);

}  // namespace glassbot::detector
