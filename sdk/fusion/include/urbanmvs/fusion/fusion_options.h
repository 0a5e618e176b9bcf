// Options of multi-view fusion (../shared/reference/ALGORITHM.md, "Fusion into a point cloud").
// Defaults are the paper's parameters; the YAML section `fusion:` mirrors this struct key for key.
#pragma once

#include <string>

namespace urbanmvs::fusion {

struct FusionOptions {
  // --- The consistency check of a reference pixel against one source view ---------------------
  // gamma: forward-backward reprojection error, pixels, > 0.
  float max_reprojection = 2.f;
  // epsilon: |d_back - d| / d, where d_back is the source's depth at the projection seen from the
  // reference, in (0, 1).
  float max_relative_depth = 0.01f;
  // theta: angle between the two normals in the world frame, degrees, in (0, 180].
  float max_normal_angle_deg = 10.f;
  // N_min: a pixel is fused if it is consistent in at least this many source views, >= 1.
  int min_views = 2;

  // --- Which frames are sources ---------------------------------------------------------------
  // Frames i - window_radius .. i + window_radius (other than i) are the sources of reference i,
  // in [1, 8]. It is also the size of the sliding window: reference i is fused once frame
  // i + window_radius has been pushed, and 2 * window_radius + 1 frames are kept in memory.
  int window_radius = 3;

  // --- Which input pixels take part ----------------------------------------------------------
  // Metres: depths outside [min_depth, max_depth] are ignored (treated as no estimate), >= 0;
  // max_depth = 0 means no upper limit, else max_depth > min_depth.
  float min_depth = 0.f;
  float max_depth = 0.f;
  // Pixels whose matching cost (DepthNormalMaps::cost, 1 - NCC in [0, 2]) is above this are
  // ignored, in (0, 2]; 2 keeps everything (and maps without a cost map are always kept).
  float max_cost = 2.f;

  // --- Bad input -----------------------------------------------------------------------------
  // A pushed frame whose maps are corrupt (NaN or negative depth, a non-unit normal, sizes that
  // do not match the camera, an invalid pose): false = throw InputError naming the frame and the
  // problem; true = log a warning and fuse the sequence without that frame.
  bool skip_corrupt_frames = false;

  // --- Execution -----------------------------------------------------------------------------
  int num_threads = 0;  // CPU threads for the per-pixel loop; 0 = all cores, >= 0

  // Returns false and names the field in *error when an option is out of range.
  bool Check(std::string* error) const;
};

template <typename Visitor>
void VisitFields(FusionOptions& o, Visitor& v) {
  v("max_reprojection", o.max_reprojection);
  v("max_relative_depth", o.max_relative_depth);
  v("max_normal_angle_deg", o.max_normal_angle_deg);
  v("min_views", o.min_views);
  v("window_radius", o.window_radius);
  v("min_depth", o.min_depth);
  v("max_depth", o.max_depth);
  v("max_cost", o.max_cost);
  v("skip_corrupt_frames", o.skip_corrupt_frames);
  v("num_threads", o.num_threads);
}

}  // namespace urbanmvs::fusion
