#include "frame_worker.hpp"

#include <utility>

namespace glassbot::sim::internal {

FrameWorker::FrameWorker() : thread_([this] { Loop(); }) {}

FrameWorker::~FrameWorker() {
  {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return !task_; });
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void FrameWorker::Start(std::function<void()> task) {
  {
    std::lock_guard lock(mutex_);
    task_ = std::move(task);
    error_ = nullptr;
  }
  changed_.notify_all();
}

void FrameWorker::Wait() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [&] { return !task_; });
  if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
}

void FrameWorker::Loop() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return stop_ || task_; });
    if (stop_) return;
    lock.unlock();
    std::exception_ptr error;
    try {
      task_();
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    error_ = error;
    task_ = nullptr;
    changed_.notify_all();
  }
}

}  // namespace glassbot::sim::internal
