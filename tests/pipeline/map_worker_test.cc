// The map worker of a run: frames handled in order on a thread of their own, a bounded queue, and
// the handler's exception stopping the producer at its next frame.
#include "map_worker.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace urbanmvs::pipeline::internal {
namespace {

DepthNormalMaps Maps(int width) {
  DepthNormalMaps m;
  m.depth = ImageF(width, 1, 1, 1.f);
  return m;
}

TEST(MapWorker, HandlesEveryFrameInOrderOnAThreadOfItsOwn) {
  std::vector<int> frames, widths;
  std::thread::id handler_thread;
  {
    MapWorker worker(
        [&](int frame, DepthNormalMaps&& maps) {
          frames.push_back(frame);
          widths.push_back(maps.depth.width());
          handler_thread = std::this_thread::get_id();
        },
        2);
    for (int i = 0; i < 20; ++i) worker.Push(i, Maps(i + 1));
    worker.Finish();
  }
  ASSERT_EQ(frames.size(), 20u);
  for (int i = 0; i < 20; ++i) {
    EXPECT_EQ(frames[i], i);
    EXPECT_EQ(widths[i], i + 1);
  }
  EXPECT_NE(handler_thread, std::this_thread::get_id());
}

TEST(MapWorker, PushWaitsWhileTheQueueIsFull) {
  std::atomic<bool> release{false};
  std::atomic<int> handled{0};
  MapWorker worker(
      [&](int, DepthNormalMaps&&) {
        while (!release) std::this_thread::sleep_for(std::chrono::milliseconds(1));
        ++handled;
      },
      2);
  worker.Push(0, Maps(1));  // taken by the handler, which waits
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  worker.Push(1, Maps(1));
  worker.Push(2, Maps(1));  // the queue holds 2
  std::atomic<bool> pushed{false};
  std::thread producer([&] {
    worker.Push(3, Maps(1));
    pushed = true;
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_FALSE(pushed);
  release = true;
  producer.join();
  EXPECT_TRUE(pushed);
  worker.Finish();
  EXPECT_EQ(handled, 4);
}

TEST(MapWorker, TheHandlersExceptionReachesTheNextPushAndFinish) {
  std::vector<int> frames;
  MapWorker worker(
      [&](int frame, DepthNormalMaps&&) {
        if (frame == 3) throw std::runtime_error("disk full");
        frames.push_back(frame);
      },
      1);
  bool thrown = false;
  for (int i = 0; i < 100 && !thrown; ++i) {
    try {
      worker.Push(i, Maps(1));
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "disk full");
      thrown = true;
    }
  }
  EXPECT_TRUE(thrown);
  EXPECT_THROW(worker.Finish(), std::runtime_error);
  EXPECT_EQ(frames, (std::vector<int>{0, 1, 2}));  // nothing after the failed frame
}

}  // namespace
}  // namespace urbanmvs::pipeline::internal
