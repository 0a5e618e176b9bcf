// "keypoints": SLAM/SfM keypoints as seeds (the paper's initialization): 3D points from a COLMAP
// model, a PLY or an "x y z" text file, or per-image "u v depth" files, projected into each frame
// and densified over their 5x5 windows (DensifySamples).
#pragma once

#include <memory>
#include <string>

#include "urbanmvs/sensors/keypoint_projection.h"
#include "urbanmvs/sensors/seed_provider.h"
#include "urbanmvs/sensors/world_keypoints.h"

namespace urbanmvs::sensors {

// Where the model's frame sits in the sequence's world.
enum class KeypointAlignmentMode {
  kAuto,  // COLMAP models whose image names match frames: kColmapImages; anything else: kExplicit
  kExplicit,  // T_world_model from the translation_* / rotation_*_deg fields (identity by default)
  kColmapImages,  // from the model's image poses, matched with the frames by name (AlignToSequence)
};
const char* ToString(KeypointAlignmentMode mode);  // "auto", "explicit", "colmap_images"
bool FromString(const std::string& text, KeypointAlignmentMode* mode);

struct KeypointSeedOptions {
  std::string path;  // COLMAP model folder, .ply, text file, or folder of per-image files; required
  KeypointFormat format = KeypointFormat::kAuto;
  // COLMAP sources: points seen in fewer images are skipped (2 = all; two-view points are the
  // noisiest),
  // >= 1; and points whose mean reprojection error exceeds max_error pixels (0 = no limit), >= 0.
  int min_observations = 2;
  double max_error = 0.0;
  KeypointAlignmentMode alignment = KeypointAlignmentMode::kAuto;
  // kExplicit: X_world = R X_model + t, with R the rotation vector (rotation_x/y/z_deg, degrees:
  // its direction the axis, its length the angle) and t in metres. KITTI odometry's COLMAP model
  // (world = camera 2 at frame 0, X_colmap = X_kitti + t_2): t = -t_2.
  double translation_x = 0.0;
  double translation_y = 0.0;
  double translation_z = 0.0;
  double rotation_x_deg = 0.0;
  double rotation_y_deg = 0.0;
  double rotation_z_deg = 0.0;
  // kPerImage: width of the images the u v coordinates refer to, pixels; 0 = the frames' own width
  // (>= 0).
  int source_width = 0;
  KeypointProjectionOptions projection;
  SeedQualityOptions quality;

  // The explicit transform as a pose.
  Pose ExplicitTransform() const;
  bool Check(std::string* error) const;
};

template <class V>
void VisitFields(KeypointSeedOptions& o, V& v) {
  v("path", o.path);
  v("format", o.format);
  v("min_observations", o.min_observations);
  v("max_error", o.max_error);
  v("alignment", o.alignment);
  v("translation_x", o.translation_x);
  v("translation_y", o.translation_y);
  v("translation_z", o.translation_z);
  v("rotation_x_deg", o.rotation_x_deg);
  v("rotation_y_deg", o.rotation_y_deg);
  v("rotation_z_deg", o.rotation_z_deg);
  v("source_width", o.source_width);
  VisitFields(o.projection, v);  // flat: seeds.keypoints.window, ...
  v.Section("quality", o.quality);
}

// Reads the keypoint file(s) now (a world-keypoint source) or in Prepare() (per-image files, one
// per frame). Throws std::invalid_argument with Check()'s message, InputError naming a bad or
// missing file.
std::unique_ptr<SeedProvider> MakeKeypointSeedProvider(const KeypointSeedOptions& options);

// The same over keypoints already in memory (e.g. from TrackKeypoints), in the sequence's world
// frame unless the options say otherwise. options.path and options.format are not used.
std::unique_ptr<SeedProvider> MakeKeypointSeedProvider(WorldKeypoints keypoints,
                                                       const KeypointSeedOptions& options,
                                                       const std::string& name = "keypoints");

}  // namespace urbanmvs::sensors
