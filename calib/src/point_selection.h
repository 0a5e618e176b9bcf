// Internal: which LiDAR points the refinement compares, and in which frames: informative points
// (texture in the scan's own frame, spread over a grid) that the cameras can see (an occlusion
// test against the other points of the scan).
//
// Within a grid cell the point is drawn at random among those on enough texture, never the one on
// the strongest gradient: the residual's size at the right extrinsic still grows with the texture
// under a point (LiDAR noise, interpolation), so points sitting on gradient maxima for the current
// extrinsic would make every change of it look like an improvement (the points slide off their
// maxima) and the solution would drift. Random points on a smoothed texture map see, on average,
// the same texture wherever the extrinsic moves them.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "frame_images.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::calib::internal {

struct PointTrack {
  // In the LiDAR frame of its scan, moved onto the plane fitted to its neighbours.
  Eigen::Vector3d point_lidar = Eigen::Vector3d::Zero();
  // Unit normal of the surface around it (from its neighbours in the scan), LiDAR frame, facing
  // the reference camera: the patch compared around the point lies on that plane.
  Eigen::Vector3d normal_lidar = Eigen::Vector3d::Zero();
  int scan = 0;             // index of the frame whose scan it is (the reference image)
  std::vector<int> frames;  // the other views (see frame_images.h) that see it
  float texture = 0;        // at its projection in the reference image
};

// Nearest depth per pixel of the points of a scan in one camera, for occlusion tests.
class DepthBuffer {
 public:
  // Projects `points_camera` (that camera's frame) into `camera`.
  void Build(const PinholeCamera& camera, const std::vector<Eigen::Vector3d>& points_camera);
  // True unless a buffered point within `radius` pixels of the nearest pixel to (u, v) is nearer
  // than depth * (1 - tolerance).
  bool Visible(double u, double v, double depth, int radius, double tolerance) const;
  // Indices into points_camera of the buffered points within `radius` pixels of (u, v).
  void Neighbours(double u, double v, int radius, std::vector<int>* indices) const;

 private:
  ImageF depth_;          // 0 = no point
  Image<int32_t> index_;  // the point kept at each pixel, -1 = none
};

// The plane fitted (least squares) to `points[centre]` and those of its neighbours `indices` within
// max_distance of it: the normal, facing the origin, and the centre point moved onto the plane
// along it (which averages the LiDAR's range noise away). False if they are too few, do not span a
// plane (one LiDAR ring) or are not flat (an edge, a corner, foliage).
bool FitPlane(const std::vector<Eigen::Vector3d>& points, int centre,
              const std::vector<int>& indices, double max_distance, Eigen::Vector3d* normal,
              Eigen::Vector3d* on_plane);

// The frames (indices into seq.frames) whose scans are used: every scan_step-th, at most max_scans
// spread evenly; each one needs a view to be compared in.
std::vector<int> ChooseScans(const Sequence& seq, const LidarCameraOptions& options);
// The views scan s is compared in: the frames within neighbor_frames of s (s itself excluded) and,
// with options.stereo, the stereo partner of frame s if the sequence has one with an image.
std::vector<int> ComparedViews(const Sequence& seq, int s, const LidarCameraOptions& options);

// The tracks of the scans for T_camera_lidar, at the finest level's geometry.
std::vector<PointTrack> SelectPoints(const Sequence& seq, const std::vector<int>& scans,
                                     const std::vector<FrameImages>& images,
                                     const Pose& T_camera_lidar, const LidarCameraOptions& options);

}  // namespace urbanmvs::calib::internal
