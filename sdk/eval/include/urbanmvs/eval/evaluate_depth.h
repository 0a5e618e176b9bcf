// Evaluation of depth files against ground truth on disk: what `urbanmvs eval PRED GT` runs.
//
// PRED and GT are each a depth file or a folder of them, in any format the io layer reads: 16-bit
// PNG (KITTI convention, depth * 256, 0 = none), COLMAP's .bin depth maps, PFM. Files are paired by
// frame name, the part of the file name before its first '.' ("000010.png" and
// "000010.png.geometric.bin" are both frame "000010"). GT may also be a KITTI odometry folder
// (calib.txt + velodyne/): the ground truth of each predicted frame is then made from that frame's
// Velodyne scan with GroundTruthFromLidar, the protocol of docs/PROTOCOL.md; frame names must be
// frame numbers.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "urbanmvs/core/image.h"
#include "urbanmvs/eval/depth_metrics.h"
#include "urbanmvs/eval/lidar_ground_truth.h"
#include "urbanmvs/eval/metrics_accumulator.h"

namespace urbanmvs::eval {

struct DepthFile {
  std::string frame;  // file name up to its first '.'
  std::string path;
};

// The depth files of `path`: the file itself, or the files of a folder with a depth extension
// (.png, .bin, .pfm), sorted by frame. Of two files of one frame, COLMAP's geometric map is taken
// over its photometric one and a float map (.bin, .pfm) over a 16-bit PNG (so the output folder of
// `urbanmvs depth` is read as it is); two files of the same kind are an error. Throws
// InputError naming the path if it does not exist or a folder holds no depth file.
std::vector<DepthFile> ListDepthFiles(const std::string& path);

// A depth map (metres, 1 channel) from a file of any supported format, chosen by the extension:
// .png (io::ReadDepthPng), .bin (io::ReadColmapDepthMap), .pfm (io::ReadPfm). Values that are not
// finite positive numbers (0, negative, PFM's inf/NaN) mean "no depth" to the metrics. Throws
// InputError naming the file and the problem (unknown extension, unreadable, corrupt, more than one
// channel).
ImageF ReadDepthFile(const std::string& path);

// True if `path` is a folder with the KITTI odometry layout (calib.txt and velodyne/).
bool IsKittiOdometryDir(const std::string& path);

struct DepthEvalOptions {
  EvalOptions metrics;      // clamping of the metrics
  LidarDepthOptions lidar;  // ground truth from a KITTI folder's scans
  int kitti_camera =
      2;  // the KITTI camera the predictions belong to, 0..3 (docs/PROTOCOL.md: camera 2)

  bool Check(std::string* error) const;
};

// Called once per evaluated frame with its prediction and ground truth (e.g. to write previews).
using FrameCallback = std::function<void(const std::string& frame, const ImageF& pred,
                                         const ImageF& gt, const DepthMetrics& metrics)>;

// Scores every frame of `pred_path` against its ground truth in `gt_path` (file, folder or KITTI
// folder, see above). When both are files they are paired whatever their names. Throws InputError
// naming the file when a predicted frame has no ground truth, a file cannot be read, or a
// prediction's size differs from its ground truth's. Frames of GT without a prediction are not
// scored; `num_gt_frames_unpredicted`, if given, receives their number (KITTI folders: not counted,
// 0).
MetricsAccumulator EvaluateDepth(const std::string& pred_path, const std::string& gt_path,
                                 const DepthEvalOptions& options = {},
                                 const FrameCallback& on_frame = nullptr,
                                 int* num_gt_frames_unpredicted = nullptr);

}  // namespace urbanmvs::eval
