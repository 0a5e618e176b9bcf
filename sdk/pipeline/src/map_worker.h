// The map side of a run (fusion, the tile map, checkpoints) on a thread of its own: PatchMatch's
// workers hand each finished frame to a bounded queue and go on with the next stage instead of
// waiting for fusion and the disk. Frames are handled one at a time and in the order they were
// pushed. An exception of the handler stops the map side: the next Push or Finish rethrows it (so
// PatchMatch stops at its next frame), and the frames still queued are dropped.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

#include "urbanmvs/core/maps.h"

namespace urbanmvs::pipeline::internal {

class MapWorker {
 public:
  using Handler = std::function<void(int frame, DepthNormalMaps&& maps)>;

  // `capacity` frames may wait in the queue (each holds its depth, normal and cost maps); Push
  // blocks beyond that.
  MapWorker(Handler handler, int capacity);
  // Drops what is queued and joins (after Finish, or when the run unwinds).
  ~MapWorker();
  MapWorker(const MapWorker&) = delete;
  MapWorker& operator=(const MapWorker&) = delete;

  void Push(int frame, DepthNormalMaps&& maps);
  // Waits until every pushed frame is handled; rethrows the handler's exception.
  void Finish();

 private:
  void Loop();
  void RethrowIfFailed();  // with mutex_ held

  Handler handler_;
  const size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<int, DepthNormalMaps>> queue_;
  bool busy_ = false;     // the handler is running
  bool closing_ = false;  // no more frames: the thread ends once the queue is empty
  std::exception_ptr error_;
  std::thread thread_;
};

}  // namespace urbanmvs::pipeline::internal
