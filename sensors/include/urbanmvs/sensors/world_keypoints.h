// Sparse 3D keypoints as SLAM or SfM systems report them, and their readers: a COLMAP sparse model
// (points with tracks), a PLY point cloud, a text file of "x y z" lines, or a folder of per-image
// "u v depth" files. Every reader throws InputError naming the file and the problem (missing,
// truncated, corrupt, NaN).
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/pose.h"
#include "urbanmvs/core/seeds.h"
#include "urbanmvs/core/sequence.h"

namespace urbanmvs::sensors {

enum class KeypointFormat {
  kAuto,    // a folder with cameras.txt/cameras.bin: COLMAP; another folder: per-image; *.ply: PLY;
            // else text
  kColmap,  // COLMAP sparse model folder (text or binary)
  kPly,     // PLY vertices x y z
  kXyz,     // text, one "x y z" per line ('#' starts a comment)
  kPerImage,  // folder of <image stem>.txt, one "u v depth [confidence]" per line, pixel centres at
              // integers
};
const char* ToString(KeypointFormat format);  // "auto", "colmap", "ply", "xyz", "per_image"
bool FromString(const std::string& text, KeypointFormat* format);

// 3D keypoints in the frame of the model that produced them (its "world", not necessarily the
// sequence's).
struct WorldKeypoints {
  std::string source;                   // the file or folder read
  std::vector<Eigen::Vector3d> points;  // model frame, metres
  // Images observing each point, by image name (COLMAP tracks, the built-in tracker's frames);
  // empty if the source has no tracks. points_by_image lists the same relation per image.
  bool has_tracks = false;
  std::map<std::string, std::vector<int>> points_by_image;
  // Camera-to-model poses of the source's images by name (COLMAP only), for the alignment with a
  // sequence.
  std::map<std::string, Pose> image_poses;

  size_t size() const { return points.size(); }
};

// The 3D points of a COLMAP model (io::ReadColmapModel) with at least `min_observations` images in
// their track and, if max_error > 0, a mean reprojection error of at most max_error pixels.
WorldKeypoints ReadColmapKeypoints(const std::string& dir, int min_observations = 2,
                                   double max_error = 0);
// PLY vertices (io::ReadPly). No tracks.
WorldKeypoints ReadPlyKeypoints(const std::string& path);
// Text, "x y z" per line (more columns are ignored; blank lines and '#' comments are skipped). No
// tracks.
WorldKeypoints ReadXyzKeypoints(const std::string& path);
// Reads `path` in `format` (kAuto: detected as documented above; kPerImage is not a WorldKeypoints
// source).
WorldKeypoints ReadWorldKeypoints(const std::string& path, KeypointFormat format,
                                  int min_observations = 2, double max_error = 0);
// The format of `path` (see KeypointFormat::kAuto). Throws InputError if it does not exist.
KeypointFormat DetectKeypointFormat(const std::string& path);

// One per-image file: "u v depth [confidence]" per line, in the pixel coordinates of the image the
// file was made for. `scale` = (width of the target image) / (width of that image): coordinates are
// mapped by u' = (u + 0.5) * scale - 0.5 (the pixel-centre aware resize of PinholeCamera::Resized);
// 1 keeps them. Confidence defaults to 1 and must be in [0, 1]; depth must be finite and > 0.
SparseDepth ReadImageKeypoints(const std::string& path, double scale = 1.0);
// <dir>/<image name without its extension>.txt
std::string ImageKeypointPath(const std::string& dir, const std::string& image_name);

// How a COLMAP model's images line up with the sequence's frames (matched by image name).
struct KeypointAlignment {
  Pose T_world_model = Pose::Identity();
  int num_matched = 0;  // images of the model that are frames of the sequence
  double max_translation_error =
      0;  // metres: the worst disagreement of a single image with the mean
  double max_rotation_error_deg = 0;
};
// T_world_model from the images both know: the per-image T_world_camera * T_model_camera^-1,
// averaged (chordal mean of the rotations, mean of the translations). Throws
// InputError(keypoints.source, ...) if the model has no image poses or no image name matches a
// frame.
KeypointAlignment AlignToSequence(const WorldKeypoints& keypoints, const Sequence& sequence);

}  // namespace urbanmvs::sensors
