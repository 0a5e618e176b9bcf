// A built-in keypoint source that behaves like a SLAM front end, for when no SLAM system is at
// hand: corners (Shi-Tomasi, cv::goodFeaturesToTrack) tracked through the sequence with pyramidal
// Lucas-Kanade (cv::calcOpticalFlowPyrLK, with a forward-backward check), triangulated with the
// sequence's known poses, refined over the whole track with the poses held fixed (RefinePoint),
// and kept only when well triangulated: observations that reproject badly leave the track (a car
// that moved, a corner that drifted), and a point seeds only the frames in which its depth is
// certain enough. Like SLAM keypoints they sit on texture and are sparse on the road.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/sequence.h"
#include "urbanmvs/sensors/track_refinement.h"
#include "urbanmvs/sensors/world_keypoints.h"

namespace urbanmvs::sensors {

enum class TriangulationMethod {
  kDlt,       // linear least squares on the projection equations (homogeneous, SVD)
  kMidpoint,  // the point nearest all observation rays (least squares on the ray distances)
};
const char* ToString(TriangulationMethod method);  // "dlt", "midpoint"
bool FromString(const std::string& text, TriangulationMethod* method);

struct KeypointTrackerOptions {
  // ---- Detection (cv::goodFeaturesToTrack) ----
  int max_corners = 12000;  // corners tracked at a time; new ones top up to this every frame, >= 1
  double quality_level = 0.005;  // relative to the best corner's score, in (0, 1)
  double min_distance = 3.0;     // pixels between corners (and from existing tracks), >= 1
  int block_size = 3;            // pixels, corner score window, >= 3 and odd
  // ---- Tracking (cv::calcOpticalFlowPyrLK) ----
  // Small windows: a window across a depth edge mixes two motions and drifts (at 21 pixels the
  // median depth error on KITTI was 2-3 times that at 7).
  int lk_window = 7;  // pixels, odd, >= 5
  int lk_levels = 4;  // pyramid levels above the image, >= 0
  double max_flow_error =
      1.0;  // pixels: forward-backward tracking error above this ends a track, > 0
  // ---- Triangulation ----
  TriangulationMethod method = TriangulationMethod::kDlt;
  int min_track_length = 3;                  // frames a corner must be seen in, >= 2
  double min_triangulation_angle_deg = 1.5;  // largest angle between two observation rays, >= 0
  // Pixels, > 0: after the refinement, observations beyond it leave the track (which is refined
  // again on the rest); every kept observation is within it.
  double max_reprojection_error = 1.0;
  double min_depth = 0.5;    // metres in every observing camera, > 0
  double max_depth = 200.0;  // metres in every observing camera, > min_depth
  // ---- Refinement over the track (RefinePoint; poses fixed) ----
  int refine_iterations = 10;  // Levenberg-Marquardt steps, 0 = the triangulated point as it is
  double huber_pixels = 0.5;   // robust loss, > 0
  // A point seeds a frame only where the standard deviation of its depth there (PointCovariance:
  // pixel noise, and pose noise as an uncertainty of each camera centre) is at most
  // max_depth_sigma of the depth (0 = no test).
  double pixel_sigma = 0.5;       // pixels, > 0
  double centre_sigma = 0.0;      // metres, >= 0
  double max_depth_sigma = 0.01;  // relative, >= 0

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(KeypointTrackerOptions& o, V& v) {
  v("max_corners", o.max_corners);
  v("quality_level", o.quality_level);
  v("min_distance", o.min_distance);
  v("block_size", o.block_size);
  v("lk_window", o.lk_window);
  v("lk_levels", o.lk_levels);
  v("max_flow_error", o.max_flow_error);
  v("method", o.method);
  v("min_track_length", o.min_track_length);
  v("min_triangulation_angle_deg", o.min_triangulation_angle_deg);
  v("max_reprojection_error", o.max_reprojection_error);
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("refine_iterations", o.refine_iterations);
  v("huber_pixels", o.huber_pixels);
  v("pixel_sigma", o.pixel_sigma);
  v("centre_sigma", o.centre_sigma);
  v("max_depth_sigma", o.max_depth_sigma);
}

struct KeypointTrackerStats {
  size_t num_tracks = 0;        // tracks that ended (lost or at the end of the sequence)
  size_t num_short = 0;         // shorter than min_track_length
  size_t num_small_angle = 0;   // triangulation angle below the minimum
  size_t num_reprojection = 0;  // reprojection error above the maximum
  size_t num_depth = 0;         // behind a camera or outside [min_depth, max_depth]
  size_t num_uncertain = 0;     // no frame where the depth is certain enough (max_depth_sigma)
  size_t num_points = 0;        // kept
  size_t num_dropped_observations = 0;  // observations of kept points that left their track
  double mean_track_length = 0;         // frames, over the kept points (after the drops)
  double mean_seeded_frames = 0;        // frames each kept point seeds (max_depth_sigma)
};

// Tracks corners through sequence.frames (in order; images needed, masks respected) and returns the
// kept points in the sequence's world frame, with the frames each point seeds (observed there,
// within max_reprojection_error, depth certain enough) as tracks. Throws
// InputError(sequence.source, ...) when a frame has no image, std::invalid_argument for bad
// options.
WorldKeypoints TrackKeypoints(const Sequence& sequence, const KeypointTrackerOptions& options = {},
                              KeypointTrackerStats* stats = nullptr);

// The world point of >= 2 observations; false if the system is degenerate (parallel rays).
bool TriangulatePoint(const std::vector<PointObservation>& observations, TriangulationMethod method,
                      Eigen::Vector3d* point);
// The largest angle between two observation rays to `point`, degrees.
double TriangulationAngleDeg(const std::vector<PointObservation>& observations,
                             const Eigen::Vector3d& point);

}  // namespace urbanmvs::sensors
