#include "urbanmvs/io/kitti_odometry.h"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "file_util.h"
#include "kitti_common.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/io/image_io.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "Velodyne .bin files are little-endian float32; add byte swapping for this host");

namespace urbanmvs::io {

namespace fs = std::filesystem;
using internal::JoinPath;

namespace {

// Tolerance on |R R^T - I| for rotations read from text: the KITTI files carry 7 significant
// digits.
constexpr double kRotationTolerance = 1e-3;

std::string FormatRow3x4(const Eigen::Matrix<double, 3, 4>& m) {
  std::string line;
  char buffer[32];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) {
      std::snprintf(buffer, sizeof(buffer), "%.12e", m(r, c));
      if (!line.empty()) line += ' ';
      line += buffer;
    }
  }
  return line;
}

Pose CheckedPose(const std::vector<double>& v, const std::string& path, const std::string& where) {
  const Pose pose = PoseFromRowMajor3x4(v.data());
  const double error = internal::OrthonormalityError(pose.linear());
  if (error > kRotationTolerance || pose.linear().determinant() < 0) {
    throw InputError(path, StrCat(where, ": not a rotation (|R R^T - I| = ", error,
                                  ", det = ", pose.linear().determinant(), ")"));
  }
  return Orthonormalized(pose);
}

Pose Translation(const Eigen::Vector3d& t) {
  Pose pose = Pose::Identity();
  pose.translation() = t;
  return pose;
}

std::string ResolvePosesPath(const std::string& dir, const std::string& given) {
  if (!given.empty()) return given;
  std::error_code ec;
  const std::string poses_dir = JoinPath(dir, "poses");
  if (fs::is_directory(poses_dir, ec)) {
    std::vector<std::string> candidates;
    for (const auto& entry : fs::directory_iterator(poses_dir, ec)) {
      if (entry.path().extension() == ".txt") candidates.push_back(entry.path().string());
    }
    if (candidates.size() == 1) return candidates[0];
    if (candidates.size() > 1) {
      throw InputError(poses_dir, StrCat("holds ", candidates.size(),
                                         " pose files; choose one with poses_path"));
    }
  }
  const std::string flat = JoinPath(dir, "poses.txt");
  if (fs::exists(flat, ec)) return flat;
  throw InputError(dir, "no poses: neither poses/*.txt nor poses.txt (set poses_path)");
}

std::string FrameFileName(int number, const char* extension) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%06d%s", number, extension);
  return buffer;
}

bool SameIntrinsics(const PinholeCamera& a, const PinholeCamera& b) {
  return a.width == b.width && a.height == b.height && a.fx == b.fx && a.fy == b.fy &&
         a.cx == b.cx && a.cy == b.cy;
}

}  // namespace

Eigen::Matrix3d KittiOdometryCalib::K(int k) const { return P[k].leftCols<3>(); }

Eigen::Vector3d KittiOdometryCalib::Offset(int k) const { return K(k).inverse() * P[k].col(3); }

PinholeCamera KittiOdometryCalib::Camera(int k, int width, int height) const {
  PinholeCamera camera;
  camera.width = width;
  camera.height = height;
  camera.fx = P[k](0, 0);
  camera.fy = P[k](1, 1);
  camera.cx = P[k](0, 2);
  camera.cy = P[k](1, 2);
  return camera;
}

KittiOdometryCalib ReadKittiOdometryCalib(const std::string& path) {
  const internal::CalibFile file(path);
  KittiOdometryCalib calib;
  for (int k = 0; k < 4; ++k) {
    const std::string key = "P" + std::to_string(k);
    const std::vector<double> v = file.Numbers(key, 12);
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) calib.P[k](r, c) = v[r * 4 + c];
    }
    const auto& p = calib.P[k];
    if (!(p(0, 0) > 0 && p(1, 1) > 0) || p(0, 1) != 0 || p(1, 0) != 0 || p(2, 0) != 0 ||
        p(2, 1) != 0 || std::abs(p(2, 2) - 1) > 1e-9) {
      throw InputError(path, key +
                                 ": not a rectified projection K [I | t] (expected fx, fy > 0, no "
                                 "skew and a third row (0, 0, 1, tz))");
    }
  }
  for (const char* key : {"Tr", "Tr_velo_to_cam"}) {
    if (!file.Has(key)) continue;
    calib.T_cam0_velo = CheckedPose(file.Numbers(key, 12), path, key);
    calib.has_T_cam0_velo = true;
    break;
  }
  return calib;
}

void WriteKittiOdometryCalib(const std::string& path, const KittiOdometryCalib& calib) {
  std::string text;
  for (int k = 0; k < 4; ++k)
    text += "P" + std::to_string(k) + ": " + FormatRow3x4(calib.P[k]) + "\n";
  if (calib.has_T_cam0_velo) {
    text += "Tr: " + FormatRow3x4(calib.T_cam0_velo.matrix().topRows<3>()) + "\n";
  }
  internal::WriteFileAtomically(path, text);
}

std::vector<Pose> ReadKittiPoses(const std::string& path) {
  const std::vector<std::string> lines = internal::SplitLines(internal::ReadFileBytes(path));
  std::vector<Pose> poses;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string> words = internal::SplitWords(lines[i]);
    if (words.empty()) continue;
    const std::string where = StrCat("line ", i + 1);
    if (words.size() != 12) {
      throw InputError(path,
                       StrCat(where, ": expected 12 numbers (a 3x4 pose), found ", words.size()));
    }
    poses.push_back(CheckedPose(internal::ParseDoubles(words, path, where), path, where));
  }
  if (poses.empty()) throw InputError(path, "no poses in the file");
  return poses;
}

void WriteKittiPoses(const std::string& path, const std::vector<Pose>& poses) {
  std::string text;
  for (const Pose& pose : poses) text += FormatRow3x4(pose.matrix().topRows<3>()) + "\n";
  internal::WriteFileAtomically(path, text);
}

std::vector<double> ReadTimes(const std::string& path) {
  const std::vector<std::string> lines = internal::SplitLines(internal::ReadFileBytes(path));
  std::vector<double> times;
  for (size_t i = 0; i < lines.size(); ++i) {
    const std::vector<std::string> words = internal::SplitWords(lines[i]);
    if (words.empty()) continue;
    const std::string where = StrCat("line ", i + 1);
    if (words.size() != 1) {
      throw InputError(path,
                       StrCat(where, ": expected one timestamp, found ", words.size(), " values"));
    }
    const double t = internal::ParseDoubles(words, path, where)[0];
    if (!times.empty() && t < times.back()) {
      throw InputError(
          path, StrCat(where, ": time goes backwards (", t, " s after ", times.back(), " s)"));
    }
    times.push_back(t);
  }
  if (times.empty()) throw InputError(path, "no timestamps in the file");
  return times;
}

void WriteTimes(const std::string& path, const std::vector<double>& times) {
  std::string text;
  char buffer[32];
  for (double t : times) {
    std::snprintf(buffer, sizeof(buffer), "%.12e\n", t);
    text += buffer;
  }
  internal::WriteFileAtomically(path, text);
}

LidarScan ReadVelodyneBin(const std::string& path) {
  const std::string bytes = internal::ReadFileBytes(path);
  if (bytes.size() % 16 != 0) {
    throw InputError(path,
                     StrCat("size ", bytes.size(),
                            " bytes is not a multiple of 16 (float32 x, y, z, reflectance per "
                            "point): truncated or not a Velodyne scan"));
  }
  if (bytes.empty()) throw InputError(path, "empty scan (0 points)");
  LidarScan scan;
  scan.points.resize(bytes.size() / 16);
  std::memcpy(static_cast<void*>(scan.points.data()), bytes.data(), bytes.size());
  for (size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.points[i].allFinite()) {
      throw InputError(path, StrCat("point ", i, " is not finite"));
    }
  }
  return scan;
}

void WriteVelodyneBin(const std::string& path, const LidarScan& scan) {
  internal::AtomicFile file(path);
  file.Write(scan.points.data(), scan.points.size() * sizeof(Eigen::Vector4f));
  file.Commit();
}

bool KittiOdometryOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(first_frame, 0);
  URBANMVS_CHECK_OPTION(last_frame == -1 || last_frame >= first_frame, last_frame,
                        "must be -1 (to the end) or >= first_frame");
  URBANMVS_CHECK_OPTION_GE(step, 1);
  URBANMVS_CHECK_OPTION(camera >= 0 && camera <= 3, camera, "must be 0, 1, 2 or 3");
  URBANMVS_CHECK_OPTION(!load_right || camera == 0 || camera == 2, camera,
                        "must be 0 or 2 with load_right (the right camera is camera + 1)");
  return true;
}

Sequence ReadKittiOdometry(const std::string& dir, const KittiOdometryOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw std::invalid_argument("KittiOdometryOptions: " + error);
  const KittiOdometryCalib calib = ReadKittiOdometryCalib(JoinPath(dir, "calib.txt"));
  const int cam = options.camera;
  const std::string image_dir = JoinPath(dir, "image_" + std::to_string(cam));
  const std::vector<internal::NumberedFile> files =
      internal::ListNumberedFiles(image_dir, {".png", ".jpg", ".jpeg"});

  const std::string poses_path = ResolvePosesPath(dir, options.poses_path);
  const std::vector<Pose> poses = ReadKittiPoses(poses_path);
  const int needed = files.back().number + 1;
  if (static_cast<int>(poses.size()) < needed) {
    throw InputError(poses_path,
                     StrCat("has ", poses.size(), " poses, but ", image_dir, " holds frames up to ",
                            needed - 1, " (needs ", needed, ")"));
  }
  std::vector<double> times;
  const std::string times_path = JoinPath(dir, "times.txt");
  std::error_code ec;
  if (fs::exists(times_path, ec)) {
    times = ReadTimes(times_path);
    if (static_cast<int>(times.size()) < needed) {
      throw InputError(times_path, StrCat("has ", times.size(), " timestamps, but ", image_dir,
                                          " holds frames up to ", needed - 1));
    }
  }

  const std::vector<internal::NumberedFile> selected = internal::SelectRange(
      files, options.first_frame, options.last_frame, options.step, image_dir);
  const Pose T_cam0_cam = Translation(-calib.Offset(cam));
  const int right_cam = cam + 1;
  const Pose T_cam0_right = Translation(-calib.Offset(right_cam));
  const std::string right_dir = JoinPath(dir, "image_" + std::to_string(right_cam));
  const std::string velodyne_dir = JoinPath(dir, "velodyne");

  Sequence seq;
  seq.source = dir;
  const int n = static_cast<int>(selected.size());
  seq.frames.resize(n);
  if (options.load_right) seq.right_frames.resize(n);
  if (options.load_scans) seq.scans.resize(n);
  ParallelFor(0, n, [&](int i) {
    const internal::NumberedFile& file = selected[i];
    Frame& frame = seq.frames[i];
    frame.index = file.number;
    frame.name = file.name;
    frame.timestamp = times.empty() ? 0.0 : times[file.number];
    int width = 0, height = 0;
    internal::LoadImageInto(JoinPath(image_dir, file.name), options.load_images, options.grey,
                            &frame, &width, &height);
    frame.camera = calib.Camera(cam, width, height);
    frame.T_world_camera = poses[file.number] * T_cam0_cam;
    if (!options.mask_dir.empty()) {
      frame.mask = internal::LoadMaskFor(options.mask_dir, file.name, width, height);
    }
    if (options.load_right) {
      Frame& right = seq.right_frames[i];
      right.index = frame.index;
      right.name = frame.name;
      right.timestamp = frame.timestamp;
      internal::LoadImageInto(JoinPath(right_dir, file.name), options.load_images, options.grey,
                              &right, &width, &height);
      right.camera = calib.Camera(right_cam, width, height);
      right.T_world_camera = poses[file.number] * T_cam0_right;
    }
    if (options.load_scans) {
      const std::string stem = fs::path(file.name).stem().string();
      seq.scans[i] = ReadVelodyneBin(JoinPath(velodyne_dir, stem + ".bin"));
    }
  });
  internal::CheckSameImageSize(seq.frames, image_dir);
  internal::CheckSameImageSize(seq.right_frames, right_dir);
  seq.T_camera_lidar = Translation(calib.Offset(cam)) * calib.T_cam0_velo;
  seq.has_lidar_extrinsic = calib.has_T_cam0_velo;
  return seq;
}

void WriteKittiOdometry(const std::string& dir, const Sequence& seq) {
  if (seq.frames.empty()) throw InputError(dir, "cannot write an empty sequence");
  const int n = seq.size();
  const PinholeCamera& camera = seq.frames[0].camera;
  for (const Frame& frame : seq.frames) {
    if (!SameIntrinsics(frame.camera, camera)) {
      throw InputError(dir, StrCat("frame ", frame.index, " has other intrinsics than frame ",
                                   seq.frames[0].index, "; calib.txt holds one camera 2"));
    }
    if (frame.image.empty() || !frame.image.SameShape(camera.width, camera.height)) {
      throw InputError(dir, StrCat("frame ", frame.index, " has no image of its camera's size ",
                                   camera.width, "x", camera.height, " (image_2/ needs one)"));
    }
  }
  if (seq.HasScans() && static_cast<int>(seq.scans.size()) != n) {
    throw InputError(dir, StrCat(seq.scans.size(), " scans for ", n, " frames"));
  }
  // Camera 0 is camera 2 (t_2 = 0); camera 3 is the right frames' camera, offset by t_3 (X_3 = X_2
  // + t_3).
  KittiOdometryCalib calib;
  calib.P[2].leftCols<3>() = camera.K();
  calib.P[2].col(3).setZero();
  calib.P[3] = calib.P[2];
  if (seq.HasRight()) {
    if (static_cast<int>(seq.right_frames.size()) != n) {
      throw InputError(dir, StrCat(seq.right_frames.size(), " right frames for ", n, " frames"));
    }
    const PinholeCamera& right_camera = seq.right_frames[0].camera;
    const Eigen::Vector3d t3 =
        (seq.right_frames[0].T_world_camera.inverse() * seq.frames[0].T_world_camera).translation();
    for (int i = 0; i < n; ++i) {
      const Frame& right = seq.right_frames[i];
      const Pose T_right_left = right.T_world_camera.inverse() * seq.frames[i].T_world_camera;
      if (!SameIntrinsics(right.camera, right_camera) || right.image.empty() ||
          !right.image.SameShape(right_camera.width, right_camera.height)) {
        throw InputError(dir, StrCat("right frame ", i,
                                     " has other intrinsics than right frame 0 or no "
                                     "image of its camera's size"));
      }
      if (RotationAngle(T_right_left) > 1e-6 || (T_right_left.translation() - t3).norm() > 1e-6) {
        throw InputError(dir, StrCat("right frame ", i, " is not a rectified partner of frame ", i,
                                     " (rotation ", RotationAngle(T_right_left), " rad, offset ",
                                     T_right_left.translation().transpose(), " vs ", t3.transpose(),
                                     " m at frame 0)"));
      }
    }
    calib.P[3].leftCols<3>() = right_camera.K();
    calib.P[3].col(3) = right_camera.K() * t3;
  }
  calib.P[0] = calib.P[2];
  calib.P[1] = calib.P[3];
  calib.T_cam0_velo = seq.T_camera_lidar;
  calib.has_T_cam0_velo = seq.has_lidar_extrinsic;

  // Stale numbered files beyond N-1 (or another pose file) would be read back as part of this
  // sequence.
  std::error_code ec;
  if (fs::is_directory(JoinPath(dir, "poses"), ec)) {
    for (const auto& entry : fs::directory_iterator(JoinPath(dir, "poses"), ec)) {
      if (entry.path().extension() == ".txt" && entry.path().filename() != "00.txt") {
        throw InputError(entry.path().string(), "exists already: write into an empty folder");
      }
    }
  }
  for (const char* sub : {"image_2", "image_3", "velodyne"}) {
    const std::string sub_dir = JoinPath(dir, sub);
    if (!fs::is_directory(sub_dir, ec)) continue;
    for (const auto& entry : fs::directory_iterator(sub_dir, ec)) {
      const std::string stem = entry.path().stem().string();
      int64_t number = 0;
      if (internal::ParseInt64(stem, &number) && number >= n) {
        throw InputError(entry.path().string(), StrCat("exists already; the sequence written has ",
                                                       n, " frames: write into an empty folder"));
      }
    }
  }
  internal::CreateDirectories(JoinPath(dir, "poses"));
  internal::CreateDirectories(JoinPath(dir, "image_2"));
  if (seq.HasRight()) internal::CreateDirectories(JoinPath(dir, "image_3"));
  if (seq.HasScans()) internal::CreateDirectories(JoinPath(dir, "velodyne"));
  ParallelFor(0, n, [&](int i) {
    const std::string name = FrameFileName(i, ".png");
    WritePng(JoinPath(dir, "image_2/" + name), seq.frames[i].image);
    if (seq.HasRight()) WritePng(JoinPath(dir, "image_3/" + name), seq.right_frames[i].image);
    if (seq.HasScans()) {
      WriteVelodyneBin(JoinPath(dir, "velodyne/" + FrameFileName(i, ".bin")), seq.scans[i]);
    }
  });
  std::vector<Pose> poses;
  std::vector<double> times;
  for (const Frame& frame : seq.frames) {
    poses.push_back(frame.T_world_camera);
    times.push_back(frame.timestamp);
  }
  WriteKittiPoses(JoinPath(dir, "poses/00.txt"), poses);
  WriteTimes(JoinPath(dir, "times.txt"), times);
  WriteKittiOdometryCalib(JoinPath(dir, "calib.txt"), calib);
}

}  // namespace urbanmvs::io
