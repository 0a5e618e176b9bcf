// The stage graph of a PatchMatch run. Every frame goes through the same list of stages; a stage
// may need other frames (its sources) to have reached a given stage first. The scheduler below runs
// the stages of all frames on W workers, admits frames in order only when no stage is ready (a
// sliding window), and retires frames in order once no other frame needs them. The window is
// bounded: beyond the frames that the dependencies can reach from the oldest live frame (source
// offset x (geometric stages + 1)) plus one per worker, a frame is admitted only when nothing runs
// and nothing is ready, so an idle worker waits for the running stages instead of loading frames
// far ahead.
#pragma once

#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <vector>

namespace urbanmvs::mvs::internal {

struct Stage {
  enum Kind { kLoad, kPhotometric, kGeometric };
  Kind kind = kLoad;
  int level = 0;            // pyramid level (0 = finest)
  int geom_index = 0;       // 1..N_geom for geometric stages
  bool ends_level = false;  // the refiner runs at the end of this stage
  bool publish = false;     // the next stage is geometric: publish the depth for the neighbours
};

struct StagePlan {
  std::vector<Stage> stages;
  std::vector<std::vector<int>> sources;  // per frame
  std::vector<bool> skipped;              // per frame: no usable sources, nothing to run
};

class StageScheduler {
 public:
  // run(frame, stage_index, worker): executes one stage. retire(frame): the frame is done and no
  // other frame needs it anymore (called in frame order, never concurrently). unpublish(frame,
  // stage): no frame reads the depth the frame published at that stage anymore.
  struct Callbacks {
    std::function<void(int frame, int stage, int worker)> run;
    std::function<void(int frame)> retire;
    std::function<void(int frame, int stage)> unpublish;
  };

  StageScheduler(const StagePlan& plan, int num_workers, Callbacks callbacks);
  // Runs everything; rethrows the first exception of a stage (after the workers have stopped).
  void Run();

 private:
  bool Ready(int frame) const;
  void Worker(int worker);
  void AfterStage(int frame);
  void RetireInOrder();

  const StagePlan& plan_;
  const int num_frames_;
  const int num_stages_;
  const int num_workers_;
  Callbacks callbacks_;
  std::vector<std::vector<int>> users_;  // frames that use frame i as a source
  std::vector<int> done_;                // stages completed per frame
  std::vector<bool> running_;
  std::vector<bool> retired_;
  std::vector<int> published_low_;  // lowest stage whose publication may still be alive
  int admitted_ = 0;                // frames [0, admitted_) may run
  int window_ = 1;                  // frames alive beyond which admission waits (see above)
  int num_running_ = 0;
  int next_retire_ = 0;
  bool retiring_ = false;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable cv_;
};

}  // namespace urbanmvs::mvs::internal
