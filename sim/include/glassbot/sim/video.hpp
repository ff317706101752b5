// What a run looks like: each camera frame with its shaded regions beside a top-down map of the
// scene with the path so far, written as an mp4 video; and the raw frames as a data set.
#pragma once

#include <memory>
#include <string>

#include "glassbot/scenes/scene.hpp"
#include "glassbot/sim/episode.hpp"

namespace glassbot::sim {

// Composes the picture of one frame: camera view (regions shaded as in the paper's Fig. 5) on
// the left, the map on the right. The path is the robot positions of the frames added so far.
class EpisodeVideo {
 public:
  // Opens `path` for writing (H.264 'avc1' through FFmpeg, else 'mp4v'); throws Error if neither
  // codec can be opened. The scene must outlive the video.
  EpisodeVideo(const std::string& path, const scenes::Scene& scene, double fps);
  ~EpisodeVideo();
  EpisodeVideo(const EpisodeVideo&) = delete;
  EpisodeVideo& operator=(const EpisodeVideo&) = delete;

  void Add(const FrameView& view);  // the view must carry a rendered bgr image
  void Close();                     // finishes the file; also done by the destructor
  int frames() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Writes the rendered image and the ground-truth mask of a frame as DIR/images/NNNNNN.png and
// DIR/masks/NNNNNN.png (255 = transparent): the data-set layout every tool reads.
void WriteFrameImages(const std::string& dir, const FrameView& view);

}  // namespace glassbot::sim
