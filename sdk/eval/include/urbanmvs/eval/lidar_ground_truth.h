// Ground-truth depth from a LiDAR scan, the protocol of docs/PROTOCOL.md: project the frame's own
// scan into the camera, keep the nearest point per pixel with z-depth in (min_depth, max_depth],
// then drop the points that the LiDAR saw but the camera cannot. The LiDAR sits above (and, on
// KITTI, behind) the camera, so it sees the ground behind a pole or a car that occludes it in the
// image; such background points land next to the foreground points of the occluder. The occlusion
// filter drops a point when some point of its window is clearly nearer: an erosion of the sparse
// depth image (min filter) followed by a ratio test.
#pragma once

#include <cstddef>
#include <string>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::eval {

struct LidarDepthOptions {
  // Points with z-depth in (min_depth, max_depth] metres are kept; 0 <= min_depth < max_depth.
  double min_depth = 0.1;
  double max_depth = 80.0;
  // Side of the square occlusion window, pixels, odd, >= 1 (1 disables the filter).
  int occlusion_window = 7;
  // A point is dropped if some point of its window has depth < occlusion_ratio * its depth; in (0,
  // 1]. 0.9 = "more than 10% closer".
  double occlusion_ratio = 0.9;

  bool Check(std::string* error) const;
};

// What happened to the points of a scan (for logs and tests).
struct LidarDepthStats {
  size_t num_points = 0;     // points in the scan
  size_t num_invalid = 0;    // points with a non-finite coordinate (skipped)
  size_t num_in_range = 0;   // finite, z-depth in (min_depth, max_depth]
  size_t num_in_image = 0;   // of those, the ones whose nearest pixel centre is inside the image
  size_t num_pixels = 0;     // pixels hit (several points may share one: the nearest wins)
  size_t num_occluded = 0;   // pixels dropped by the occlusion filter
  size_t num_gt_pixels = 0;  // pixels of the final ground truth: num_pixels - num_occluded
};

// Sparse z-depth image (metres, 0 = no point) of `scan` seen by `camera`: each point is mapped to
// the camera frame with T_camera_lidar, projected, and assigned to the nearest pixel centre (pixel
// centres are at integer coordinates); the nearest point wins a pixel. Throws InputError if the
// camera or the pose is invalid or min_depth/max_depth are not 0 <= min_depth < max_depth.
ImageF ProjectLidarDepth(const LidarScan& scan, const Pose& T_camera_lidar,
                         const PinholeCamera& camera, double min_depth = 0.1,
                         double max_depth = 80.0, LidarDepthStats* stats = nullptr);

// Occlusion filter of a sparse depth image (0 or non-finite = empty): a pixel is dropped (set to 0)
// if the minimum depth over the window x window square centred on it (clipped at the image border,
// empty pixels ignored) is < ratio * its depth. `num_removed`, if given, receives the number of
// dropped pixels. Throws InputError if window is not odd and >= 1 or ratio is not in (0, 1].
ImageF OcclusionFilter(const ImageF& depth, int window = 7, double ratio = 0.9,
                       size_t* num_removed = nullptr);

// The protocol's 7-pixel occlusion window (KITTI, fx ~721 px) scaled to a camera of focal length
// fx: odd,
// >= 3 (3 at half resolution).
int ScaledOcclusionWindow(double fx);

// ProjectLidarDepth followed by OcclusionFilter: the ground truth of docs/PROTOCOL.md.
ImageF GroundTruthFromLidar(const LidarScan& scan, const Pose& T_camera_lidar,
                            const PinholeCamera& camera, const LidarDepthOptions& options = {},
                            LidarDepthStats* stats = nullptr);

}  // namespace urbanmvs::eval
