// "lidar": the frame's LiDAR scan as seeds (the paper's LiDAR initialization). The scan
// (Sequence::scans) is mapped into the camera with Sequence::T_camera_lidar and projected; per
// pixel the nearest point is kept; the occlusion filter of the ground-truth protocol
// (eval::OcclusionFilter: a point with a clearly nearer point in its window is hidden from the
// camera) drops what the camera cannot see; the survivors, at their exact sub-pixel projections,
// are Delaunay-triangulated into planes (TriangulateSamples) or densified. Where PatchMatch is
// unreliable it falls back to the planes, the gaps between them filled along the image's edges.
#pragma once

#include <memory>
#include <string>

#include "urbanmvs/sensors/edge_aware_fill.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/sensors/triangle_planes.h"

namespace urbanmvs::sensors {

enum class LidarSeedMode {
  kTriangles,  // Delaunay triangles -> planes (the paper)
  kDensify,    // windows around each point, like keypoints (for comparisons)
};
const char* ToString(LidarSeedMode mode);  // "triangles", "densify"
bool FromString(const std::string& text, LidarSeedMode* mode);

struct LidarSeedOptions {
  double min_depth = 0.5;   // metres (z-depth in the camera), points nearer are dropped, >= 0
  double max_depth = 80.0;  // metres, > min_depth (the KITTI cap)
  // Occlusion filter window, pixels, odd, >= 1 (1 = no filter); 0 =
  // eval::ScaledOcclusionWindow(camera.fx), the ground truth's 7 pixels at KITTI's focal length
  // scaled to the camera (the same angle at any resolution).
  int occlusion_window = 0;
  // A point is dropped when a point of its window is nearer than occlusion_ratio times its depth,
  // in (0, 1]. Looser than the ground truth's 0.9: the road far ahead changes depth fast from row
  // to row, and a lost road seed costs more than a background seed that PatchMatch corrects.
  double occlusion_ratio = 0.8;
  // Accumulated LiDAR: the scans of frames i - k .. i + k (known poses) join frame i's, as in any
  // mapping stack, so seeds densify over time. A neighbour's point is dropped where frame i's own
  // scan sees clearly farther along the same ray (free space: a car that has moved), then the
  // z-buffer and the occlusion filter treat all points alike. 0 = frame i's scan alone, >= 0.
  int accumulate_frames = 0;
  LidarSeedMode mode = LidarSeedMode::kTriangles;
  TrianglePlaneOptions triangles;  // section "triangles"
  int window = 5;                  // kDensify: window side, pixels, odd, >= 1
  // PatchMatch's fallback between the seed planes: the gaps filled along the frame's image edges
  // (fill.reach_deg 0: the seeds' linear interpolation, as SeedOnlyDepth).
  EdgeAwareFillOptions fill;  // section "fill"
  SeedQualityOptions quality;

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(LidarSeedOptions& o, V& v) {
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("occlusion_window", o.occlusion_window);
  v("occlusion_ratio", o.occlusion_ratio);
  v("accumulate_frames", o.accumulate_frames);
  v("mode", o.mode);
  v.Section("triangles", o.triangles);
  v("window", o.window);
  v.Section("fill", o.fill);
  v.Section("quality", o.quality);
}

// Throws std::invalid_argument with Check()'s message. Prepare() throws InputError(sequence.source,
// ...) when the sequence has no scans or no LiDAR extrinsic.
std::unique_ptr<SeedProvider> MakeLidarSeedProvider(const LidarSeedOptions& options = {});

// The scans of sequence.frames[frame - k .. frame + k] in frame's LiDAR frame (its own scan as it
// is, the neighbours' points without those in its free space; see accumulate_frames). Needs one
// scan per frame and the extrinsic.
LidarScan AccumulatedScan(const Sequence& sequence, int frame, int k,
                          const LidarSeedOptions& options = {});

// The visible LiDAR samples of one camera: nearest point per pixel at its sub-pixel projection,
// occlusion filtered. Exposed for tests and tools.
SparseDepth LidarSamples(const LidarScan& scan, const Pose& T_camera_lidar,
                         const PinholeCamera& camera, const LidarSeedOptions& options = {});

}  // namespace urbanmvs::sensors
