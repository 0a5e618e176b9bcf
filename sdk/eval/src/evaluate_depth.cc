#include "urbanmvs/eval/evaluate_depth.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <map>
#include <system_error>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace fs = std::filesystem;

namespace urbanmvs::eval {

namespace {

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

bool HasDepthExtension(const fs::path& p) {
  const std::string ext = Lower(p.extension().string());
  return ext == ".png" || ext == ".bin" || ext == ".pfm";
}

std::string FrameName(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.substr(0, name.find('.'));
}

// COLMAP writes <image>.photometric.bin and <image>.geometric.bin side by side; the geometric map
// is its final one. 2 = geometric, 1 = photometric, 0 = anything else.
// Which of two files of one frame is scored: COLMAP's geometric map over its photometric one, and
// a float map (.bin, .pfm) over a 16-bit PNG (`urbanmvs depth` writes both: the PNG is the
// quantized copy). Equal ranks are ambiguous.
int DepthFileRank(const std::string& file_name) {
  if (file_name.find(".geometric.") != std::string::npos) return 3;
  if (file_name.find(".photometric.") != std::string::npos) return 2;
  return Lower(fs::path(file_name).extension().string()) == ".png" ? 0 : 1;
}

bool ParseFrameNumber(const std::string& frame, int* number) {
  if (frame.empty() || frame.size() > 9) return false;
  if (!std::all_of(frame.begin(), frame.end(), [](unsigned char c) { return std::isdigit(c); })) {
    return false;
  }
  *number = std::stoi(frame);
  return true;
}

void CheckSameSize(const ImageF& pred, const std::string& pred_path, const ImageF& gt,
                   const std::string& gt_path) {
  if (pred.SameShape(gt)) return;
  throw InputError(pred_path,
                   StrCat("prediction is ", pred.width(), "x", pred.height(),
                          " but its ground truth ", gt_path, " is ", gt.width(), "x", gt.height()));
}

// Ground truth of one frame of a KITTI odometry folder, from its own Velodyne scan.
ImageF KittiGroundTruth(const std::string& dir, int frame_number, const DepthEvalOptions& options,
                        std::string* source) {
  io::KittiOdometryOptions read;
  read.first_frame = frame_number;
  read.last_frame = frame_number;
  read.camera = options.kitti_camera;
  read.load_images = false;
  read.load_scans = true;
  const Sequence seq = io::ReadKittiOdometry(dir, read);
  *source = StrCat(dir, " (velodyne frame ", frame_number, ")");
  if (seq.size() != 1 || seq.frames[0].index != frame_number || seq.scans.size() != 1) {
    throw InputError(dir, StrCat("no frame ", frame_number, " (image_", options.kitti_camera,
                                 "/ and velodyne/)"));
  }
  if (!seq.has_lidar_extrinsic) {
    throw InputError(dir + "/calib.txt", "no Tr (LiDAR to camera) line: cannot project the scans");
  }
  return GroundTruthFromLidar(seq.scans[0], seq.T_camera_lidar, seq.frames[0].camera,
                              options.lidar);
}

}  // namespace

bool DepthEvalOptions::Check(std::string* error) const {
  // Prefixed, as both hold a min_depth and a max_depth.
  if (!metrics.Check(error)) {
    if (error != nullptr) *error = "metrics." + *error;
    return false;
  }
  if (!lidar.Check(error)) {
    if (error != nullptr) *error = "lidar." + *error;
    return false;
  }
  URBANMVS_CHECK_OPTION_GE(kitti_camera, 0);
  URBANMVS_CHECK_OPTION_LE(kitti_camera, 3);
  return true;
}

std::vector<DepthFile> ListDepthFiles(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (ec || !fs::exists(status)) throw InputError(path, "does not exist");
  if (!fs::is_directory(status)) return {{FrameName(path), path}};

  // Sorted first, so that the choice and the error messages do not depend on the directory order.
  std::vector<fs::path> candidates;
  for (const auto& entry : fs::directory_iterator(path, ec)) {
    if (entry.is_regular_file() && HasDepthExtension(entry.path()))
      candidates.push_back(entry.path());
  }
  if (ec) throw InputError(path, "cannot list the folder: " + ec.message());
  std::sort(candidates.begin(), candidates.end());

  std::map<std::string, fs::path> by_frame;
  for (const fs::path& candidate : candidates) {
    const std::string frame = FrameName(candidate);
    if (frame.empty()) continue;  // hidden files such as ".tmp.png"
    auto [it, inserted] = by_frame.emplace(frame, candidate);
    if (inserted) continue;
    const int rank_old = DepthFileRank(it->second.filename().string());
    const int rank_new = DepthFileRank(candidate.filename().string());
    if (rank_old == rank_new) {
      throw InputError(
          path, StrCat("two depth files for frame ", frame, ": ", it->second.filename().string(),
                       " and ", candidate.filename().string(), " (keep one per frame)"));
    }
    if (rank_new > rank_old) it->second = candidate;
  }
  if (by_frame.empty()) throw InputError(path, "no depth files (.png, .bin, .pfm) in the folder");
  std::vector<DepthFile> files;
  for (const auto& [frame, p] : by_frame) files.push_back({frame, p.string()});
  return files;
}

ImageF ReadDepthFile(const std::string& path) {
  const std::string ext = Lower(fs::path(path).extension().string());
  ImageF depth;
  if (ext == ".png") {
    depth = io::ReadDepthPng(path);
  } else if (ext == ".bin") {
    depth = io::ReadColmapDepthMap(path);
  } else if (ext == ".pfm") {
    depth = io::ReadPfm(path);
  } else {
    throw InputError(path, "unknown depth format '" + ext + "' (expected .png, .bin or .pfm)");
  }
  if (depth.channels() != 1) {
    throw InputError(path, StrCat("a depth map has 1 channel, this file has ", depth.channels()));
  }
  return depth;
}

bool IsKittiOdometryDir(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec) && fs::is_regular_file(fs::path(path) / "calib.txt", ec) &&
         fs::is_directory(fs::path(path) / "velodyne", ec);
}

MetricsAccumulator EvaluateDepth(const std::string& pred_path, const std::string& gt_path,
                                 const DepthEvalOptions& options, const FrameCallback& on_frame,
                                 int* num_gt_frames_unpredicted) {
  if (std::string error; !options.Check(&error)) throw InputError("DepthEvalOptions", error);
  const std::vector<DepthFile> preds = ListDepthFiles(pred_path);
  const bool kitti = IsKittiOdometryDir(gt_path);

  // Ground-truth files by frame (unless GT is a KITTI folder).
  std::map<std::string, std::string> gt_files;
  if (!kitti) {
    const std::vector<DepthFile> gts = ListDepthFiles(gt_path);
    const bool single_pair = !fs::is_directory(pred_path) && !fs::is_directory(gt_path);
    if (!fs::is_directory(gt_path) && fs::is_directory(pred_path)) {
      throw InputError(gt_path, "is one file but the prediction " + pred_path +
                                    " is a folder: give a folder of ground truth");
    }
    for (const auto& f : gts) gt_files[single_pair ? preds[0].frame : f.frame] = f.path;
  }

  MetricsAccumulator metrics;
  size_t num_matched = 0;
  for (const DepthFile& pred_file : preds) {
    ImageF gt;
    std::string gt_source;
    if (kitti) {
      int number = 0;
      if (!ParseFrameNumber(pred_file.frame, &number)) {
        throw InputError(pred_file.path,
                         "the file name must be a KITTI frame number (e.g. 000010.png)"
                         " when the ground truth is a KITTI folder");
      }
      gt = KittiGroundTruth(gt_path, number, options, &gt_source);
    } else {
      const auto it = gt_files.find(pred_file.frame);
      if (it == gt_files.end()) {
        throw InputError(pred_file.path,
                         "no ground truth for frame " + pred_file.frame + " in " + gt_path);
      }
      ++num_matched;
      gt_source = it->second;
      gt = ReadDepthFile(gt_source);
    }
    const ImageF pred = ReadDepthFile(pred_file.path);
    CheckSameSize(pred, pred_file.path, gt, gt_source);
    const DepthMetrics m = ComputeDepthMetrics(pred, gt, options.metrics);
    if (on_frame) on_frame(pred_file.frame, pred, gt, m);
    metrics.Add(pred_file.frame, m);
  }
  if (num_gt_frames_unpredicted != nullptr) {
    *num_gt_frames_unpredicted = kitti ? 0 : static_cast<int>(gt_files.size() - num_matched);
  }
  return metrics;
}

}  // namespace urbanmvs::eval
