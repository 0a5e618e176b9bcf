// Multi-view fusion of per-frame depth/normal maps into one point cloud, streamed over a sequence
// (../shared/reference/ALGORITHM.md, "Fusion into a point cloud").
//
// Each frame in turn is the reference. A pixel is back-projected and checked against its source
// views (the frames within FusionOptions::window_radius): it is consistent in a source if the
// forward-backward reprojection error is below gamma, the relative depth difference below epsilon
// and the world-frame normals differ by less than theta. With at least N_min consistent sources the
// average of the reference point and its consistent source points (n + 1 points), of their normals
// and of their colours is emitted, and the consistent source pixels are marked used, so that the
// same surface point is not emitted again when their frame becomes the reference.
//
// Frames are pushed in sequence order (PatchMatch's ResultCallback order). Reference i is fused as
// soon as frame i + window_radius arrives, then frames no reference needs any more are dropped: at
// most 2 * window_radius + 1 frames are held, whatever the length of the sequence. A reconstruct
// loop:
//
//   fusion::StreamingFusion fusion(fusion_options);
//   patch_match.Run(frames, [&](int i, DepthNormalMaps&& maps) {
//     for (fusion::FusedBatch& b : fusion.Push(i, frames.Load(i), std::move(maps))) {
//       tile_map.Insert(b.cloud);
//     }
//   });
//   for (fusion::FusedBatch& b : fusion.Finish()) tile_map.Insert(b.cloud);
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/maps.h"
#include "urbanmvs/core/point_cloud.h"
#include "urbanmvs/fusion/fusion_options.h"

namespace urbanmvs::fusion {

// The points fused with one reference frame.
struct FusedBatch {
  int frame = 0;  // the reference frame (its position in the sequence, as pushed)
  // World frame. normals: unit, world frame; colors: the average over the views that had an image
  // (grey images give grey colours; black when no view had one). Both always filled.
  PointCloud cloud;
  std::vector<uint8_t> num_views;  // per point: n + 1, the reference and its consistent sources
};

struct FusionStats {
  int frames_pushed = 0;   // Push calls, corrupt frames included
  int frames_fused = 0;    // references done
  int corrupt_frames = 0;  // skipped with a warning (skip_corrupt_frames)
  // Over the frames that left the window (all of them after Finish): pixels with a usable depth
  // (inside the mask and the depth/cost limits), and those that ended up in a fused point, as the
  // reference pixel or as a consumed source pixel.
  int64_t input_pixels = 0;
  int64_t covered_pixels = 0;
  int64_t points = 0;   // fused points emitted
  double seconds = 0;   // wall clock spent fusing references
  int frames_held = 0;  // frames in the window now (at most 2 * window_radius)

  // covered_pixels / input_pixels: the share of the estimated pixels that the cloud represents.
  double Completeness() const {
    return input_pixels > 0 ? static_cast<double>(covered_pixels) / input_pixels : 0.0;
  }
};

class StreamingFusion {
 public:
  // Throws std::invalid_argument with Check()'s message on bad options.
  explicit StreamingFusion(const FusionOptions& options);
  ~StreamingFusion();
  StreamingFusion(const StreamingFusion&) = delete;
  StreamingFusion& operator=(const StreamingFusion&) = delete;

  // Adds frame `frame` (its position in the sequence, larger than every earlier one; gaps are
  // frames without maps) with the camera, pose, image (colours, optional) and mask (optional, 0 =
  // ignore) of `data` and its maps (depth > 0 and a unit camera-frame normal where estimated; the
  // cost map is optional; empty maps = a frame without estimates). Returns the batches of the
  // references that can gain no more sources, i.e. those <= frame - window_radius, in frame order
  // (one batch per reference, possibly empty). Throws InputError("frame <i> (<name>)", problem) for
  // corrupt maps unless skip_corrupt_frames, std::invalid_argument if `frame` does not increase,
  // std::logic_error after Finish().
  std::vector<FusedBatch> Push(int frame, const Frame& data, DepthNormalMaps&& maps);

  // Fuses the references still pending (the end of the sequence) and empties the window.
  std::vector<FusedBatch> Finish();

  // Everything needed to continue exactly where Push left off (the window's maps, their used-pixel
  // masks, the counters), as bytes for a checkpoint (map::TileMap::Checkpoint stores them). A
  // fusion restored from them emits the same points as one that never stopped.
  std::string SaveState() const;
  // Replaces this fusion's state. Throws InputError("fusion state", problem) if the bytes are
  // truncated or corrupt, or were saved with other options.
  void RestoreState(const std::string& state);

  // The last pushed frame, -1 before the first Push.
  int last_frame() const;
  const FusionStats& stats() const;
  const FusionOptions& options() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace urbanmvs::fusion
