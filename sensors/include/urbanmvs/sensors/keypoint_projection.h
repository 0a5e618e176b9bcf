// From 3D keypoints to the depth samples of one frame: transform into the camera, keep the visible
// ones (in front, inside the image, optionally only those the frame observes), and give them
// normals (facing the camera, or fitted to the neighbouring keypoints).
#pragma once

#include <string>

#include "urbanmvs/core/frame.h"
#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/seeds.h"
#include "urbanmvs/sensors/world_keypoints.h"

namespace urbanmvs::sensors {

enum class KeypointNormals {
  kFacing,    // zero sample normal: the window is seeded fronto-parallel, normal (0, 0, -1)
  kLocalFit,  // the plane through the neighbouring keypoints where they are coplanar, else kFacing
};
const char* ToString(KeypointNormals normals);  // "facing", "local_fit"
bool FromString(const std::string& text, KeypointNormals* normals);

struct KeypointProjectionOptions {
  double min_depth = 0.5;    // metres: nearer points are dropped, > 0
  double max_depth = 100.0;  // metres: farther points are dropped, > min_depth
  // Only points whose track contains this frame's image (sources with tracks: COLMAP, the built-in
  // tracker). Points seen from elsewhere may be hidden behind a facade here. Ignored for sources
  // without tracks.
  bool observed_only = true;
  // Side of the square window each sample seeds, pixels, odd, >= 1 (the paper: 5).
  int window = 5;
  KeypointNormals normals = KeypointNormals::kFacing;
  // kLocalFit: neighbours within fit_radius pixels and fit_depth_tolerance relative depth; at least
  // fit_min_points points (the sample included) whose plane residual RMS is <= fit_max_residual of
  // the depth.
  double fit_radius = 25.0;          // pixels, > 0
  double fit_depth_tolerance = 0.1;  // relative, > 0
  int fit_min_points = 5;            // >= 3
  double fit_max_residual = 0.01;    // relative to the sample's depth, > 0

  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(KeypointProjectionOptions& o, V& v) {
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("observed_only", o.observed_only);
  v("window", o.window);
  v("normals", o.normals);
  v("fit_radius", o.fit_radius);
  v("fit_depth_tolerance", o.fit_depth_tolerance);
  v("fit_min_points", o.fit_min_points);
  v("fit_max_residual", o.fit_max_residual);
}

// The samples of `frame` (its camera, pose and name) from keypoints in the model frame,
// T_world_model mapping them into the sequence's world. Normals as options.normals says
// (FitNormals).
SparseDepth ProjectKeypoints(const WorldKeypoints& keypoints, const Pose& T_world_model,
                             const Frame& frame, const KeypointProjectionOptions& options);

// kLocalFit normals for samples of one frame (in place): a sample gets the normal of the
// least-squares plane through its neighbours' 3D points when the fit passes the tests above,
// oriented towards the camera, and not more than 80 degrees away from its ray; the others keep a
// zero normal.
void FitNormals(const PinholeCamera& camera, const KeypointProjectionOptions& options,
                SparseDepth* samples);

}  // namespace urbanmvs::sensors
