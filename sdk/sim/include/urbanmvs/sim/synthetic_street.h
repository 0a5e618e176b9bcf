// The synthetic street: a KITTI-like sequence (left and right images, poses, LiDAR sweeps,
// SLAM-like keypoints) rendered from an analytic scene, with exact ground truth (depth, normals,
// labels). It is the SDK's built-in input (`urbanmvs simulate`) and the ground truth of the unit
// tests.
//
//   SyntheticStreetOptions options;
//   options.width = 320;
//   options.height = 96;
//   const SyntheticStreet street = GenerateStreet(options);
//   // street.sequence.frames[k].image, street.depth[k], street.scene.Intersect(...), ...
#pragma once

#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/sim/render.h"
#include "urbanmvs/sim/scene.h"
#include "urbanmvs/sim/street_options.h"

namespace urbanmvs::sim {

// A 2D measurement of a keypoint in one frame.
struct SimObservation {
  int frame = 0;                                    // index into Sequence::frames
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // noisy position (pixel centres at integers)
};

// A sparse 3D point as a SLAM system would report it: detected on texture in `anchor_frame`,
// tracked in the neighbouring frames where it is visible, with noisy depth and a few outright wrong
// points.
struct SimKeypoint {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();       // world, noisy: what SLAM outputs
  Eigen::Vector3d true_position = Eigen::Vector3d::Zero();  // world, exactly on the surface
  int anchor_frame = 0;
  bool outlier = false;                      // depth off by 25-200 % instead of the inlier noise
  std::vector<SimObservation> observations;  // sorted by frame, includes the anchor frame
};

struct SyntheticStreet {
  SyntheticStreetOptions options;
  Scene scene{StreetLayout{}};
  // frames (camera 2 of KITTI: images, intrinsics, poses, names "000000.png", ...), right_frames
  // (if options.render_right), scans (if options.render_lidar) and T_camera_lidar.
  Sequence sequence;
  // Ground truth of sequence.frames, one per frame (see RenderedView).
  std::vector<ImageF> depth;
  std::vector<ImageF> normal;
  std::vector<ImageU8> labels;
  // Label of every LiDAR point, parallel to sequence.scans[k].points.
  std::vector<std::vector<Label>> scan_labels;
  std::vector<SimKeypoint> keypoints;
};

// Camera of the generated frames (both cameras of the rig share it).
PinholeCamera StreetCamera(const SyntheticStreetOptions& options);
// T_world_camera of frame k's left camera.
Pose StreetPose(const SyntheticStreetOptions& options, int frame);
// Right camera relative to the left: T_left_right (a translation by stereo_baseline along x).
Pose StreetRightFromLeft(const SyntheticStreetOptions& options);
// LiDAR mounting: T_camera_lidar (LiDAR x forward, y left, z up; above and behind the camera).
Pose StreetCameraFromLidar(const SyntheticStreetOptions& options);
// Render options of frame k's camera (0 = left, 1 = right): supersampling, noise, noise stream.
RenderOptions StreetRenderOptions(const SyntheticStreetOptions& options, int frame, int camera);

// Generates the whole street. Throws InputError("SyntheticStreetOptions", <Check()'s message>)
// on bad options.
SyntheticStreet GenerateStreet(const SyntheticStreetOptions& options);

// The SLAM-like keypoints of a rendered sequence of `scene` (GenerateStreet calls it; exposed to
// re-draw them with other noise settings): per frame up to options.keypoints_per_frame local maxima
// of the image gradient above options.keypoint_min_gradient, at pixel centres with a valid depth,
// tracked into the options.keypoint_track_frames frames on either side where the surface point is
// in the image and not occluded (an exact ray cast). depth[k] is the ground-truth depth of
// sequence.frames[k].
std::vector<SimKeypoint> DetectKeypoints(const SyntheticStreetOptions& options, const Scene& scene,
                                         const Sequence& sequence,
                                         const std::vector<ImageF>& depth);

}  // namespace urbanmvs::sim
