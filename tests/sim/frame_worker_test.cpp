// The worker that detects a frame while the next one renders: tasks run one at a time on one
// thread of their own, in order, and what a task throws reaches the caller that waits for it.
#include "frame_worker.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace glassbot::sim::internal {
namespace {

TEST(FrameWorkerTest, RunsEachTaskOnItsOwnThreadOnceAndInOrder) {
  FrameWorker worker;
  std::vector<int> ran;
  std::thread::id first;
  for (int task = 0; task < 50; ++task) {
    worker.Start([&, task] {
      if (task == 0) first = std::this_thread::get_id();
      EXPECT_EQ(std::this_thread::get_id(), first);  // the same thread every time
      ran.push_back(task);
    });
    worker.Wait();
  }
  EXPECT_NE(first, std::this_thread::get_id());
  ASSERT_EQ(ran.size(), 50u);
  for (int task = 0; task < 50; ++task) EXPECT_EQ(ran[task], task);
}

TEST(FrameWorkerTest, WaitRethrowsWhatTheTaskThrewAndTheWorkerGoesOn) {
  FrameWorker worker;
  worker.Start([] { throw std::runtime_error("detector failed"); });
  EXPECT_THROW(
      {
        try {
          worker.Wait();
        } catch (const std::runtime_error& e) {
          EXPECT_STREQ(e.what(), "detector failed");
          throw;
        }
      },
      std::runtime_error);
  bool ran = false;
  worker.Start([&] { ran = true; });
  worker.Wait();  // the error was reported once
  EXPECT_TRUE(ran);
}

TEST(FrameWorkerTest, DestructionWaitsForTheRunningTask) {
  std::atomic<bool> finished = false;
  {
    FrameWorker worker;
    worker.Start([&] {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      finished = true;
    });
  }  // an owner unwinding from an error of its own does not wait first
  EXPECT_TRUE(finished);
}

}  // namespace
}  // namespace glassbot::sim::internal
