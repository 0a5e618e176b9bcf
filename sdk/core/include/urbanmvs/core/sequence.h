// A recorded sequence: what every reader returns and every pipeline stage consumes.
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs {

struct Sequence {
  std::string source;         // where it was read from (a path, or "synthetic")
  std::vector<Frame> frames;  // the reference camera (KITTI: camera 2), in time order
  // Optional: the second camera of a stereo rig, one per frame (KITTI: camera 3). Empty if not
  // loaded.
  std::vector<Frame> right_frames;
  // Optional: one LiDAR scan per frame (same order as frames). Empty if not loaded.
  std::vector<LidarScan> scans;
  // Extrinsic of the LiDAR: maps LiDAR points into the reference camera (KITTI: P2 offset * Tr).
  Pose T_camera_lidar = Pose::Identity();
  bool has_lidar_extrinsic = false;

  int size() const { return static_cast<int>(frames.size()); }
  bool HasScans() const { return !scans.empty(); }
  bool HasRight() const { return !right_frames.empty(); }
};

}  // namespace urbanmvs

namespace urbanmvs {

// Random access to the frames of a sequence, so that long recordings can be streamed: stages that
// keep a sliding window of frames call Load() when a frame enters the window and drop it when it
// leaves.
class FrameSource {
 public:
  virtual ~FrameSource() = default;
  virtual int size() const = 0;
  // Camera and pose of frame i without its image (cheap; used to plan source views).
  virtual Frame Info(int i) const = 0;
  // The whole frame, image (and mask) included. Throws InputError if the frame cannot be read.
  virtual Frame Load(int i) const = 0;
  // The stereo partner of every frame (the rig's second camera at the same instant), if the source
  // has one: its camera and pose, and the whole frame.
  virtual bool HasRight() const { return false; }
  virtual Frame RightInfo(int i) const;
  virtual Frame LoadRight(int i) const;
  // Where the frames come from (a dataset folder), for messages; "" if nothing to name.
  virtual std::string Source() const { return ""; }
};

// A FrameSource over frames already in memory (does not copy the sequence; it must outlive the
// source).
class SequenceFrameSource : public FrameSource {
 public:
  explicit SequenceFrameSource(const Sequence& sequence) : sequence_(sequence) {}
  int size() const override { return sequence_.size(); }
  Frame Info(int i) const override { return InfoOf(sequence_.frames[i]); }
  Frame Load(int i) const override { return sequence_.frames[i]; }
  bool HasRight() const override { return sequence_.HasRight(); }
  Frame RightInfo(int i) const override { return InfoOf(sequence_.right_frames.at(i)); }
  Frame LoadRight(int i) const override { return sequence_.right_frames.at(i); }
  std::string Source() const override { return sequence_.source; }

 private:
  static Frame InfoOf(const Frame& f) {
    Frame info;
    info.index = f.index;
    info.name = f.name;
    info.timestamp = f.timestamp;
    info.camera = f.camera;
    info.T_world_camera = f.T_world_camera;
    return info;
  }

  const Sequence& sequence_;
};

}  // namespace urbanmvs
