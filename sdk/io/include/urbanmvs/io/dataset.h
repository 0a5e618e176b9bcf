// One entry point for the recordings UrbanMVS reads: the layout is recognised from the folder.
//   KITTI odometry: <dir>/calib.txt + <dir>/image_<camera>/ (see kitti_odometry.h)
//   KITTI raw:      <drive>/image_0<camera>/ + <drive>/oxts/ (see kitti_raw.h)
#pragma once

#include <string>

#include "urbanmvs/core/sequence.h"

namespace urbanmvs::io {

enum class DatasetFormat { kAuto, kKittiOdometry, kKittiRaw };
const char* ToString(DatasetFormat format);  // "auto", "kitti_odometry", "kitti_raw"
bool FromString(const std::string& text, DatasetFormat* format);

struct DatasetOptions {
  DatasetFormat format = DatasetFormat::kAuto;  // kAuto: recognised from the folder
  int first_frame = 0;                          // first frame number, >= 0
  int last_frame = -1;                          // last frame number, inclusive; -1 = to the end
  int step = 1;                                 // every step-th frame of the range, >= 1
  int camera = 2;                               // reference camera, 0..3 (KITTI: 2 = left colour)
  bool load_images = true;                      // false: cameras and poses only
  bool grey = false;                            // convert colour images to grey
  bool load_right = false;                      // also read the stereo partner (camera + 1)
  bool load_scans = false;                      // read the LiDAR scans
  std::string poses_path;  // KITTI odometry only: "" = poses/*.txt or poses.txt
  std::string mask_dir;    // "" = none; else <mask_dir>/<image name>.png (COLMAP) or <image name>

  bool Check(std::string* error) const;
};

// The config's `dataset:` section mirrors DatasetOptions key for key (see config.h).
template <class V>
void VisitFields(DatasetOptions& o, V& v) {
  v("format", o.format);
  v("first_frame", o.first_frame);
  v("last_frame", o.last_frame);
  v("step", o.step);
  v("camera", o.camera);
  v("load_images", o.load_images);
  v("grey", o.grey);
  v("load_right", o.load_right);
  v("load_scans", o.load_scans);
  v("poses_path", o.poses_path);
  v("mask_dir", o.mask_dir);
}

// The layout of `path`; throws InputError(path, ...) if it is none of the above.
DatasetFormat DetectDatasetFormat(const std::string& path);

// Whether the recording at `path` has the stereo partner of options.camera (camera + 1: KITTI
// odometry image_<k>/, raw image_0<k>/), i.e. whether options.load_right can be set.
bool HasRightCamera(const std::string& path, const DatasetOptions& options);

// Reads the sequence at `path` (options.format, or the detected layout when kAuto). Throws
// std::invalid_argument for bad options and InputError for bad input.
Sequence ReadDataset(const std::string& path, const DatasetOptions& options);

}  // namespace urbanmvs::io
