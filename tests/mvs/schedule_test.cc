// The stage scheduler runs every stage once, respects the geometric dependency on the sources'
// previous stage, retires frames in order and keeps only a window of frames alive.
#include "schedule.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include <gtest/gtest.h>

namespace urbanmvs::mvs::internal {
namespace {

StagePlan MakePlan(int frames, int levels, int geom) {
  StagePlan plan;
  plan.stages.push_back({Stage::kLoad, 0, 0, false, false});
  for (int l = levels - 1; l >= 0; --l) {
    plan.stages.push_back({Stage::kPhotometric, l, 0, geom == 0, false});
    for (int g = 1; g <= geom; ++g)
      plan.stages.push_back({Stage::kGeometric, l, g, g == geom, false});
  }
  for (size_t i = 0; i + 1 < plan.stages.size(); ++i) {
    plan.stages[i].publish = plan.stages[i + 1].kind == Stage::kGeometric;
  }
  for (int f = 0; f < frames; ++f) {
    std::vector<int> s;
    for (int d : {-1, 1, -2, 2}) {
      if (f + d >= 0 && f + d < frames) s.push_back(f + d);
    }
    plan.sources.push_back(s);
    plan.skipped.push_back(false);
  }
  return plan;
}

// A run in which no frame can be reconstructed (one frame, a stopped car) retires every frame and
// returns; it used to wait forever, since only the end of a stage retired frames.
TEST(Schedule, FramesThatRunNoStageRetireAndTheRunReturns) {
  for (int frames : {1, 3}) {
    for (int workers : {1, 4}) {
      StagePlan plan = MakePlan(frames, 2, 1);
      plan.skipped.assign(frames, true);
      for (auto& s : plan.sources) s.clear();
      struct Shared {
        std::mutex m;
        std::vector<int> retired;
        int runs = 0;
        std::atomic<bool> finished{false};
      };
      // Heap-allocated and leaked if the run hangs, so that a detached hung thread stays valid.
      auto* shared = new Shared;
      auto* plan_copy = new StagePlan(plan);
      std::thread t([shared, plan_copy, workers] {
        StageScheduler::Callbacks cb;
        cb.run = [shared](int, int, int) {
          std::lock_guard<std::mutex> lock(shared->m);
          ++shared->runs;
        };
        cb.retire = [shared](int f) {
          std::lock_guard<std::mutex> lock(shared->m);
          shared->retired.push_back(f);
        };
        cb.unpublish = [](int, int) {};
        StageScheduler(*plan_copy, workers, cb).Run();
        shared->finished = true;
      });
      for (int i = 0; i < 200 && !shared->finished; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(25));
      }
      if (!shared->finished) {
        t.detach();
        ADD_FAILURE() << frames << " skipped frames, " << workers << " workers: Run() hangs";
        continue;
      }
      t.join();
      EXPECT_EQ(shared->runs, 0);
      std::vector<int> expected(frames);
      for (int f = 0; f < frames; ++f) expected[f] = f;
      EXPECT_EQ(shared->retired, expected);
      delete shared;
      delete plan_copy;
    }
  }
}

class ScheduleTest : public ::testing::TestWithParam<int> {};

TEST_P(ScheduleTest, DependenciesOrderAndWindow) {
  const int frames = 40, workers = GetParam();
  const StagePlan plan = MakePlan(frames, 3, 2);
  const int stages = static_cast<int>(plan.stages.size());
  std::mutex m;
  std::vector<int> done(frames, 0);
  std::vector<int> retired;
  std::set<std::pair<int, int>> published, unpublished;
  std::set<int> live;
  size_t max_live = 0;
  bool violation = false;
  StageScheduler::Callbacks cb;
  cb.run = [&](int f, int stage, int) {
    std::lock_guard<std::mutex> lock(m);
    if (done[f] != stage) violation = true;
    if (plan.stages[stage].kind == Stage::kGeometric) {
      for (int s : plan.sources[f]) {
        if (done[s] < stage) violation = true;  // the source's previous stage is not finished
        if (unpublished.count({s, stage - 1})) violation = true;  // read after it was released
      }
    }
    if (plan.stages[stage].kind == Stage::kPhotometric) {
      for (int s : plan.sources[f]) {
        if (done[s] < 1) violation = true;  // source images not loaded
      }
    }
    if (stage == 0) live.insert(f);
    max_live = std::max(max_live, live.size());
    done[f] = stage + 1;
    if (plan.stages[stage].publish) published.insert({f, stage});
  };
  cb.retire = [&](int f) {
    std::lock_guard<std::mutex> lock(m);
    retired.push_back(f);
    live.erase(f);
    for (int u = 0; u < frames; ++u) {
      for (int s : plan.sources[u]) {
        if (s == f && done[u] < stages) violation = true;  // retired while a user still needs it
      }
    }
  };
  cb.unpublish = [&](int f, int stage) {
    std::lock_guard<std::mutex> lock(m);
    if (!published.count({f, stage}) || unpublished.count({f, stage})) violation = true;
    unpublished.insert({f, stage});
  };
  StageScheduler(plan, workers, cb).Run();
  EXPECT_FALSE(violation);
  ASSERT_EQ(retired.size(), static_cast<size_t>(frames));
  for (int f = 0; f < frames; ++f) {
    EXPECT_EQ(retired[f], f);
    EXPECT_EQ(done[f], stages);
  }
  // The sliding window: with 6 geometric stages reaching 2 frames ahead, a frame needs at most ~12
  // frames ahead of it; the whole sequence (40) must never be alive at once.
  EXPECT_LE(max_live, 26u) << "frames alive at once";
  std::printf("workers %d: at most %zu frames alive, %zu publications released of %zu\n", workers,
              max_live, unpublished.size(), published.size());
}

INSTANTIATE_TEST_SUITE_P(Workers, ScheduleTest, ::testing::Values(1, 3, 8));

TEST(Schedule, PropagatesStageErrors) {
  StagePlan plan = MakePlan(5, 1, 1);
  StageScheduler::Callbacks cb;
  cb.run = [](int f, int stage, int) {
    if (f == 2 && stage == 1) throw std::runtime_error("frame 2 broke");
  };
  cb.retire = [](int) {};
  cb.unpublish = [](int, int) {};
  EXPECT_THROW(StageScheduler(plan, 2, cb).Run(), std::runtime_error);
}

}  // namespace
}  // namespace urbanmvs::mvs::internal
