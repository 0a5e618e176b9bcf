#include "urbanmvs/core/frame_sources.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace urbanmvs {

SubFrameSource::SubFrameSource(const FrameSource& base, int begin, int end)
    : base_(base), begin_(begin), end_(end) {
  if (begin < 0 || end < begin || end > base.size()) {
    throw std::invalid_argument("SubFrameSource: frames [" + std::to_string(begin) + ", " +
                                std::to_string(end) + ") of a source of " +
                                std::to_string(base.size()));
  }
}

CachedFrameSource::CachedFrameSource(const FrameSource& base, int capacity)
    : base_(base), capacity_(static_cast<size_t>(std::max(1, capacity))) {}

int64_t CachedFrameSource::base_loads() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return base_loads_;
}

Frame CachedFrameSource::Get(int64_t key) const {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = index_.find(key);
    if (it != index_.end()) {
      frames_.splice(frames_.begin(), frames_, it->second);
      return it->second->second;
    }
  }
  // Read outside the lock: other frames stay available while this one decodes.
  const int i = static_cast<int>(key / 2);
  Frame frame = key % 2 == 0 ? base_.Load(i) : base_.LoadRight(i);
  std::lock_guard<std::mutex> lock(mutex_);
  ++base_loads_;
  if (index_.count(key) == 0) {
    frames_.emplace_front(key, frame);
    index_[key] = frames_.begin();
    while (frames_.size() > capacity_) {
      index_.erase(frames_.back().first);
      frames_.pop_back();
    }
  }
  return frame;
}

}  // namespace urbanmvs
