// FrameSources over other FrameSources: a range of frames, and a cache of the frames last loaded
// so that stages which each load a frame (PatchMatch, then fusion for its colours) read and decode
// it once.
#pragma once

#include <cstdint>
#include <list>
#include <mutex>
#include <string>
#include <unordered_map>
#include <utility>

#include "urbanmvs/core/sequence.h"

namespace urbanmvs {

// Frames [begin, end) of `base` as frames 0 .. end - begin - 1 (`base` must outlive it).
class SubFrameSource : public FrameSource {
 public:
  SubFrameSource(const FrameSource& base, int begin, int end);
  int size() const override { return end_ - begin_; }
  Frame Info(int i) const override { return base_.Info(begin_ + i); }
  Frame Load(int i) const override { return base_.Load(begin_ + i); }
  bool HasRight() const override { return base_.HasRight(); }
  Frame RightInfo(int i) const override { return base_.RightInfo(begin_ + i); }
  Frame LoadRight(int i) const override { return base_.LoadRight(begin_ + i); }
  std::string Source() const override { return base_.Source(); }

 private:
  const FrameSource& base_;
  int begin_, end_;
};

// Keeps the `capacity` frames (and stereo partners) last loaded from `base` (which must outlive
// it), least recently used out first. Thread-safe where `base` is; two threads that miss the same
// frame at once both load it.
class CachedFrameSource : public FrameSource {
 public:
  CachedFrameSource(const FrameSource& base, int capacity);
  int size() const override { return base_.size(); }
  Frame Info(int i) const override { return base_.Info(i); }
  Frame Load(int i) const override { return Get(2 * int64_t{i}); }
  bool HasRight() const override { return base_.HasRight(); }
  Frame RightInfo(int i) const override { return base_.RightInfo(i); }
  Frame LoadRight(int i) const override { return Get(2 * int64_t{i} + 1); }
  std::string Source() const override { return base_.Source(); }

  // Loads that went to `base` (misses), for tests and reports.
  int64_t base_loads() const;

 private:
  Frame Get(int64_t key) const;

  const FrameSource& base_;
  size_t capacity_;
  mutable std::mutex mutex_;
  mutable std::list<std::pair<int64_t, Frame>> frames_;  // most recently used first
  mutable std::unordered_map<int64_t, std::list<std::pair<int64_t, Frame>>::iterator> index_;
  mutable int64_t base_loads_ = 0;
};

}  // namespace urbanmvs
