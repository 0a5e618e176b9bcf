#include "kitti_text.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "urbanmvs/calib/rig.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::calib::internal {

namespace {

std::vector<std::string> SplitWords(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

bool ParseFiniteDouble(const std::string& token, double* value) {
  if (token.empty()) return false;
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(token.c_str(), &end);
  if (end != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(v)) return false;
  *value = v;
  return true;
}

}  // namespace

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path, "read failed");
  return text.str();
}

void WriteTextFileAtomically(const std::string& path, const std::string& contents) {
  const std::string temp = path + ".tmp" + std::to_string(::getpid());
  std::FILE* f = std::fopen(temp.c_str(), "wb");
  if (f == nullptr) throw InputError(path, std::string("cannot write: ") + std::strerror(errno));
  const bool written = std::fwrite(contents.data(), 1, contents.size(), f) == contents.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed) {
    std::remove(temp.c_str());
    throw InputError(path, "write failed (disk full?)");
  }
  std::error_code ec;
  std::filesystem::rename(temp, path, ec);
  if (ec) {
    std::remove(temp.c_str());
    throw InputError(path, "cannot replace the file: " + ec.message());
  }
}

KittiTextFile::KittiTextFile(const std::string& path) : path_(path) {
  std::istringstream in(ReadTextFile(path));
  std::string text;
  for (int line = 1; std::getline(in, text); ++line) {
    const std::vector<std::string> words = SplitWords(text);
    if (words.empty()) continue;
    const std::string& first = words[0];
    if (first.size() < 2 || first.back() != ':') {
      throw InputError(path, StrCat("line ", line, ": expected 'KEY: values', found '", text, "'"));
    }
    const std::string key = first.substr(0, first.size() - 1);
    const auto it = entries_.find(key);
    if (it != entries_.end()) {
      throw InputError(path, StrCat("line ", line, ": ", key, " appears twice (first on line ",
                                    it->second.line, ")"));
    }
    entries_[key] = {std::vector<std::string>(words.begin() + 1, words.end()), line};
  }
}

const KittiTextFile::Entry& KittiTextFile::Get(const std::string& key) const {
  const auto it = entries_.find(key);
  if (it == entries_.end()) throw InputError(path_, "missing " + key);
  return it->second;
}

std::string KittiTextFile::Where(const std::string& key) const {
  return StrCat("line ", Get(key).line, " (", key, ")");
}

std::vector<double> KittiTextFile::Numbers(const std::string& key, size_t count) const {
  const Entry& e = Get(key);
  const std::string where = Where(key);
  if (e.tokens.size() != count) {
    throw InputError(path_,
                     StrCat(where, ": expected ", count, " numbers, found ", e.tokens.size()));
  }
  std::vector<double> values(count);
  for (size_t i = 0; i < count; ++i) {
    if (!ParseFiniteDouble(e.tokens[i], &values[i])) {
      throw InputError(path_, StrCat(where, ": '", e.tokens[i], "' is not a finite number"));
    }
  }
  return values;
}

Eigen::Matrix<double, 3, 4> KittiTextFile::Matrix3x4(const std::string& key) const {
  const std::vector<double> v = Numbers(key, 12);
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) m(r, c) = v[r * 4 + c];
  }
  return m;
}

void CheckRotation(const Eigen::Matrix3d& r, const std::string& path, const std::string& where) {
  const double error = (r * r.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  const double det = r.determinant();
  if (!(error <= kRotationTolerance) || !(det > 0)) {
    throw InputError(path, StrCat(where, ": not a rotation (|R R^T - I| = ", error, ", det = ", det,
                                  "; tolerance ", kRotationTolerance, ")"));
  }
}

Eigen::Matrix3d KittiTextFile::Rotation(const std::string& key) const {
  const std::vector<double> v = Numbers(key, 9);
  Eigen::Matrix3d r;
  for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = v[i];
  CheckRotation(r, path_, Where(key));
  return r;
}

Pose KittiTextFile::PoseKey(const std::string& key) const {
  const Eigen::Matrix<double, 3, 4> m = Matrix3x4(key);
  CheckRotation(m.leftCols<3>(), path_, Where(key));
  Pose pose = Pose::Identity();
  pose.matrix().topRows<3>() = m;
  return pose;
}

Pose KittiTextFile::PoseKeys(const std::string& rotation_key,
                             const std::string& translation_key) const {
  Pose pose = Pose::Identity();
  pose.linear() = Rotation(rotation_key);
  const std::vector<double> t = Numbers(translation_key, 3);
  pose.translation() = Eigen::Vector3d(t[0], t[1], t[2]);
  return pose;
}

std::string FormatNumbers(const double* values, int count, int digits) {
  std::string text;
  char buffer[64];
  for (int i = 0; i < count; ++i) {
    // -0 prints as "-0.0e+00": KITTI's files never hold it, and it is the same number as 0.
    const double v = values[i] == 0 ? 0.0 : values[i];
    std::snprintf(buffer, sizeof(buffer), "%.*e", digits, v);
    if (i > 0) text += ' ';
    text += buffer;
  }
  return text;
}

std::string FormatPose3x4(const Pose& pose, int digits) {
  double v[12];
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 4; ++c) v[r * 4 + c] = pose.matrix()(r, c);
  }
  return FormatNumbers(v, 12, digits);
}

}  // namespace urbanmvs::calib::internal
