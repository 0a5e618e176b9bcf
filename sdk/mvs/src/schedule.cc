#include "schedule.h"

#include <algorithm>
#include <cstdlib>
#include <thread>

namespace urbanmvs::mvs::internal {

StageScheduler::StageScheduler(const StagePlan& plan, int num_workers, Callbacks callbacks)
    : plan_(plan),
      num_frames_(static_cast<int>(plan.sources.size())),
      num_stages_(static_cast<int>(plan.stages.size())),
      num_workers_(num_workers < 1 ? 1 : num_workers),
      callbacks_(std::move(callbacks)),
      users_(num_frames_),
      done_(num_frames_, 0),
      running_(num_frames_, false),
      retired_(num_frames_, false),
      published_low_(num_frames_, 0) {
  int reach = 0, geometric = 0;
  for (int f = 0; f < num_frames_; ++f) {
    if (plan_.skipped[f]) done_[f] = num_stages_;
    for (int s : plan_.sources[f]) {
      users_[s].push_back(f);
      reach = std::max(reach, std::abs(s - f));
    }
  }
  for (const Stage& stage : plan_.stages) geometric += stage.kind == Stage::kGeometric ? 1 : 0;
  window_ = reach * (geometric + 1) + num_workers_;
}

bool StageScheduler::Ready(int f) const {
  if (running_[f] || done_[f] >= num_stages_) return false;
  const Stage& stage = plan_.stages[done_[f]];
  switch (stage.kind) {
    case Stage::kLoad:
      return true;
    case Stage::kPhotometric:
      // Needs the sources' images.
      for (int s : plan_.sources[f]) {
        if (s >= admitted_ || (done_[s] < 1 && !plan_.skipped[s])) return false;
      }
      return true;
    case Stage::kGeometric:
      // Needs the sources' depth of the previous stage.
      for (int s : plan_.sources[f]) {
        if (s >= admitted_ || done_[s] < done_[f]) return false;
      }
      return true;
  }
  return false;
}

void StageScheduler::Run() {
  std::vector<std::thread> threads;
  for (int w = 1; w < num_workers_; ++w) threads.emplace_back([this, w] { Worker(w); });
  Worker(0);
  for (auto& t : threads) t.join();
  if (error_) std::rethrow_exception(error_);
}

void StageScheduler::Worker(int worker) {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    if (error_ || next_retire_ >= num_frames_) {
      cv_.notify_all();
      return;
    }
    // The lowest ready frame first: frames advance as a wavefront and finish roughly in order.
    int pick = -1;
    for (int f = next_retire_; f < admitted_; ++f) {
      if (Ready(f)) {
        pick = f;
        break;
      }
    }
    if (pick < 0) {
      if (admitted_ < num_frames_ && (admitted_ - next_retire_ < window_ || num_running_ == 0)) {
        ++admitted_;
        continue;
      }
      // Frames that run no stage (skipped: no usable source) retire here, as no stage end will
      // retire them when no other frame runs.
      const int before = next_retire_;
      RetireInOrder();
      if (error_ || next_retire_ != before) {
        cv_.notify_all();
        continue;
      }
      cv_.wait(lock);
      continue;
    }
    const int stage = done_[pick];
    running_[pick] = true;
    ++num_running_;
    lock.unlock();
    try {
      callbacks_.run(pick, stage, worker);
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      running_[pick] = false;
      --num_running_;
      cv_.notify_all();
      return;
    }
    lock.lock();
    running_[pick] = false;
    --num_running_;
    ++done_[pick];
    AfterStage(pick);
    cv_.notify_all();
  }
}

void StageScheduler::AfterStage(int frame) {
  // Publications of the sources of `frame` that no user reads anymore: a geometric stage k of user
  // u reads the source's publication of stage k - 1, so it is dead once every user has done stage
  // k.
  auto collect = [&](int s) {
    while (published_low_[s] < num_stages_) {
      const int p = published_low_[s];
      bool needed = false;
      if (plan_.stages[p].publish) {
        for (int u : users_[s]) {
          if (done_[u] <= p + 1) needed = true;
        }
        if (needed || done_[s] <= p) break;
        callbacks_.unpublish(s, p);
      } else if (done_[s] <= p) {
        break;
      }
      ++published_low_[s];
    }
  };
  collect(frame);
  for (int s : plan_.sources[frame]) collect(s);
  RetireInOrder();
}

void StageScheduler::RetireInOrder() {
  // Retire in frame order, one thread at a time, outside the lock.
  if (retiring_) return;
  retiring_ = true;
  for (;;) {
    const int f = next_retire_;
    if (f >= num_frames_ || f >= admitted_ || done_[f] < num_stages_) break;
    bool needed = false;
    for (int u : users_[f]) {
      if (done_[u] < num_stages_) needed = true;
    }
    if (needed) break;
    mutex_.unlock();
    try {
      callbacks_.retire(f);
    } catch (...) {
      mutex_.lock();
      if (!error_) error_ = std::current_exception();
      retiring_ = false;
      return;
    }
    mutex_.lock();
    retired_[f] = true;
    ++next_retire_;
  }
  retiring_ = false;
}

}  // namespace urbanmvs::mvs::internal
