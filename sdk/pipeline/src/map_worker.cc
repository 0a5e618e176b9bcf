#include "map_worker.h"

#include <algorithm>

namespace urbanmvs::pipeline::internal {

MapWorker::MapWorker(Handler handler, int capacity)
    : handler_(std::move(handler)), capacity_(static_cast<size_t>(std::max(1, capacity))) {
  thread_ = std::thread([this] { Loop(); });
}

MapWorker::~MapWorker() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    closing_ = true;
    queue_.clear();
  }
  changed_.notify_all();
  thread_.join();
}

void MapWorker::RethrowIfFailed() {
  if (error_) std::rethrow_exception(error_);
}

void MapWorker::Push(int frame, DepthNormalMaps&& maps) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || queue_.size() < capacity_; });
  RethrowIfFailed();
  queue_.emplace_back(frame, std::move(maps));
  lock.unlock();
  changed_.notify_all();
}

void MapWorker::Finish() {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return error_ || (queue_.empty() && !busy_); });
  RethrowIfFailed();
}

void MapWorker::Loop() {
  std::unique_lock<std::mutex> lock(mutex_);
  for (;;) {
    changed_.wait(lock, [&] { return closing_ || !queue_.empty(); });
    if (queue_.empty()) return;  // closing
    std::pair<int, DepthNormalMaps> item = std::move(queue_.front());
    queue_.pop_front();
    busy_ = true;
    lock.unlock();
    changed_.notify_all();  // room in the queue
    std::exception_ptr error;
    try {
      handler_(item.first, std::move(item.second));
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    busy_ = false;
    if (error) {
      error_ = error;
      queue_.clear();
    }
    changed_.notify_all();
    if (error_) {
      // Stopped: nothing more is handled; wait for the destructor.
      changed_.wait(lock, [&] { return closing_; });
      return;
    }
  }
}

}  // namespace urbanmvs::pipeline::internal
