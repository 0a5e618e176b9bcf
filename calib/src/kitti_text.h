// Internal: the "KEY: v1 v2 ..." text files of KITTI's calibration, read keeping every number as it
// was written, and the formatting that writes them back the same way.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/pose.h"

namespace urbanmvs::calib::internal {

class KittiTextFile {
 public:
  // Throws InputError(path, ...) if the file cannot be read, a line is not "KEY: ..." or a key is
  // repeated.
  explicit KittiTextFile(const std::string& path);

  bool Has(const std::string& key) const { return entries_.count(key) != 0; }
  // Exactly `count` finite numbers under `key`. Throws InputError(path, "missing KEY") or
  // InputError(path, "line N (KEY): expected 12 numbers, found 11") / "... 'x' is not a finite
  // number".
  std::vector<double> Numbers(const std::string& key, size_t count) const;
  // The 3x4 matrix of 12 row-major numbers under `key`.
  Eigen::Matrix<double, 3, 4> Matrix3x4(const std::string& key) const;
  // The rotation of 9 row-major numbers under `key`; throws naming the key if it is not orthonormal
  // with determinant +1 (calib::kRotationTolerance). The numbers are kept as written.
  Eigen::Matrix3d Rotation(const std::string& key) const;
  // A pose from a 12-number key (rotation checked like Rotation()).
  Pose PoseKey(const std::string& key) const;
  // A pose from a 9-number rotation key and a 3-number translation key.
  Pose PoseKeys(const std::string& rotation_key, const std::string& translation_key) const;

  const std::string& path() const { return path_; }
  // "line 3 (P2)", for messages about a key's values.
  std::string Where(const std::string& key) const;

 private:
  struct Entry {
    std::vector<std::string> tokens;
    int line = 0;
  };
  const Entry& Get(const std::string& key) const;

  std::string path_;
  std::map<std::string, Entry> entries_;
};

// Throws InputError(path, "<where>: not a rotation (...)") unless `r` is orthonormal within
// calib::kRotationTolerance with determinant +1.
void CheckRotation(const Eigen::Matrix3d& r, const std::string& path, const std::string& where);

// Values in printf's %.<digits>e, separated by single spaces ("7.215377e+02 0.000000e+00 ...").
std::string FormatNumbers(const double* values, int count, int digits);
// Row-major 3x4 [R | t] of a pose.
std::string FormatPose3x4(const Pose& pose, int digits);

// Reads the whole file; throws InputError(path, "cannot open: ...").
std::string ReadTextFile(const std::string& path);
// Writes `contents` to a temporary file beside `path`, then renames it onto `path`. Throws
// InputError(path, ...) on failure; `path` is never left half-written.
void WriteTextFileAtomically(const std::string& path, const std::string& contents);

}  // namespace urbanmvs::calib::internal
