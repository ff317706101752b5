// FrameWorker: one task at a time on a thread of its own, so that a camera frame's detection
// overlaps the physics and rendering of the next frame (see EpisodeOptions::overlap_frames).
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

namespace glassbot::sim::internal {

class FrameWorker {
 public:
  FrameWorker();
  // Waits for the task that is running, then ends the thread (what the task threw is dropped:
  // the owner is unwinding from an error of its own, or has already waited).
  ~FrameWorker();
  FrameWorker(const FrameWorker&) = delete;
  FrameWorker& operator=(const FrameWorker&) = delete;

  // Runs `task` on the worker thread; the task started before must have been waited for.
  void Start(std::function<void()> task);
  // Returns when the task has run; rethrows what it threw.
  void Wait();

 private:
  void Loop();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::function<void()> task_;  // set by Start, cleared by the worker when it has run
  std::exception_ptr error_;
  bool stop_ = false;
  std::thread thread_;  // last: starts once the members above exist
};

}  // namespace glassbot::sim::internal
