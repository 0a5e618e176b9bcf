#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/SVD>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/colmap_model.h"
#include "urbanmvs/io/ply_io.h"
#include "urbanmvs/sensors/world_keypoints.h"

namespace urbanmvs::sensors {
namespace fs = std::filesystem;

const char* ToString(KeypointFormat format) {
  switch (format) {
    case KeypointFormat::kAuto:
      return "auto";
    case KeypointFormat::kColmap:
      return "colmap";
    case KeypointFormat::kPly:
      return "ply";
    case KeypointFormat::kXyz:
      return "xyz";
    case KeypointFormat::kPerImage:
      return "per_image";
  }
  return "unknown";
}

bool FromString(const std::string& text, KeypointFormat* format) {
  for (KeypointFormat f : {KeypointFormat::kAuto, KeypointFormat::kColmap, KeypointFormat::kPly,
                           KeypointFormat::kXyz, KeypointFormat::kPerImage}) {
    if (text == ToString(f)) {
      *format = f;
      return true;
    }
  }
  return false;
}

namespace {

// The non-empty, non-comment lines of a text file with their line numbers.
std::vector<std::pair<int, std::string>> ReadDataLines(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, std::string("cannot open: ") + std::strerror(errno));
  std::vector<std::pair<int, std::string>> lines;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const size_t hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    lines.emplace_back(number, line);
  }
  if (in.bad()) throw InputError(path, "read error");
  return lines;
}

// Whitespace-separated numbers of a line; throws naming the file and line on anything else.
std::vector<double> ParseNumbers(const std::string& path, int number, const std::string& line) {
  std::vector<double> values;
  std::istringstream tokens(line);
  std::string token;
  while (tokens >> token) {
    char* end = nullptr;
    const double x = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      throw InputError(path, StrCat("line ", number, ": not a number: '", token, "'"));
    }
    if (!std::isfinite(x))
      throw InputError(path, StrCat("line ", number, ": value is not finite: '", token, "'"));
    values.push_back(x);
  }
  return values;
}

}  // namespace

KeypointFormat DetectKeypointFormat(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) {
    for (const char* f : {"cameras.txt", "cameras.bin", "points3D.txt", "points3D.bin"}) {
      if (fs::exists(fs::path(path) / f, ec)) return KeypointFormat::kColmap;
    }
    return KeypointFormat::kPerImage;
  }
  if (!fs::exists(path, ec)) throw InputError(path, "keypoint file or folder does not exist");
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".ply" ? KeypointFormat::kPly : KeypointFormat::kXyz;
}

WorldKeypoints ReadColmapKeypoints(const std::string& dir, int min_observations, double max_error) {
  const io::ColmapModel model = io::ReadColmapModel(dir);
  WorldKeypoints k;
  k.source = dir;
  k.has_tracks = true;
  for (const auto& [id, image] : model.images)
    k.image_poses[image.name] = io::ColmapTWorldCamera(image);
  for (const auto& [id, point] : model.points3d) {
    if (static_cast<int>(point.track.size()) < min_observations) continue;
    if (max_error > 0 && point.error > max_error) continue;
    const int index = static_cast<int>(k.points.size());
    k.points.push_back(point.xyz);
    std::vector<uint32_t> seen;  // a track may list an image twice
    for (const io::ColmapTrackElement& t : point.track) {
      if (std::find(seen.begin(), seen.end(), t.image_id) != seen.end()) continue;
      seen.push_back(t.image_id);
      k.points_by_image[model.images.at(t.image_id).name].push_back(index);
    }
  }
  if (k.points.empty()) {
    throw InputError(dir, StrCat("no 3D point with at least ", min_observations, " observations",
                                 max_error > 0 ? StrCat(" and error <= ", max_error, " px") : ""));
  }
  return k;
}

WorldKeypoints ReadPlyKeypoints(const std::string& path) {
  const PointCloud cloud = io::ReadPly(path);
  if (cloud.empty()) throw InputError(path, "the PLY file has no vertices");
  WorldKeypoints k;
  k.source = path;
  for (const Eigen::Vector3f& p : cloud.points) k.points.push_back(p.cast<double>());
  return k;
}

WorldKeypoints ReadXyzKeypoints(const std::string& path) {
  WorldKeypoints k;
  k.source = path;
  for (const auto& [number, line] : ReadDataLines(path)) {
    const std::vector<double> v = ParseNumbers(path, number, line);
    if (v.size() < 3) {
      throw InputError(
          path, StrCat("line ", number, ": expected 'x y z', found ", v.size(), " value(s)"));
    }
    k.points.emplace_back(v[0], v[1], v[2]);
  }
  if (k.points.empty()) throw InputError(path, "no keypoints (the file has no 'x y z' line)");
  return k;
}

WorldKeypoints ReadWorldKeypoints(const std::string& path, KeypointFormat format,
                                  int min_observations, double max_error) {
  if (format == KeypointFormat::kAuto) format = DetectKeypointFormat(path);
  switch (format) {
    case KeypointFormat::kColmap:
      return ReadColmapKeypoints(path, min_observations, max_error);
    case KeypointFormat::kPly:
      return ReadPlyKeypoints(path);
    case KeypointFormat::kXyz:
      return ReadXyzKeypoints(path);
    case KeypointFormat::kPerImage:
    case KeypointFormat::kAuto:
      break;
  }
  throw InputError(path, "a folder of per-image 'u v depth' files holds no 3D keypoints");
}

SparseDepth ReadImageKeypoints(const std::string& path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw std::invalid_argument(StrCat("ReadImageKeypoints: scale must be > 0 (is ", scale, ")"));
  }
  SparseDepth samples;
  for (const auto& [number, line] : ReadDataLines(path)) {
    const std::vector<double> v = ParseNumbers(path, number, line);
    if (v.size() != 3 && v.size() != 4) {
      throw InputError(path, StrCat("line ", number, ": expected 'u v depth [confidence]', found ",
                                    v.size(), " value(s)"));
    }
    if (!(v[2] > 0))
      throw InputError(path, StrCat("line ", number, ": depth must be > 0 (is ", v[2], ")"));
    DepthSample s;
    s.u = static_cast<float>((v[0] + 0.5) * scale - 0.5);
    s.v = static_cast<float>((v[1] + 0.5) * scale - 0.5);
    s.depth = static_cast<float>(v[2]);
    if (v.size() == 4) {
      if (!(v[3] >= 0 && v[3] <= 1)) {
        throw InputError(path,
                         StrCat("line ", number, ": confidence must be in [0, 1] (is ", v[3], ")"));
      }
      s.confidence = static_cast<float>(v[3]);
    }
    samples.push_back(s);
  }
  return samples;
}

std::string ImageKeypointPath(const std::string& dir, const std::string& image_name) {
  return (fs::path(dir) / (fs::path(image_name).stem().string() + ".txt")).string();
}

KeypointAlignment AlignToSequence(const WorldKeypoints& keypoints, const Sequence& sequence) {
  if (keypoints.image_poses.empty()) {
    throw InputError(keypoints.source,
                     "has no image poses to align with the sequence (only COLMAP models do)");
  }
  std::vector<Pose> estimates;
  for (const Frame& f : sequence.frames) {
    const auto it = keypoints.image_poses.find(f.name);
    if (it == keypoints.image_poses.end()) continue;
    estimates.push_back(f.T_world_camera * it->second.inverse());
  }
  if (estimates.empty()) {
    throw InputError(keypoints.source,
                     StrCat("no image name matches a frame of ", sequence.source, " (e.g. '",
                            sequence.frames.empty() ? "" : sequence.frames[0].name, "')"));
  }
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (const Pose& e : estimates) {
    sum += e.linear();
    t += e.translation();
  }
  t /= static_cast<double>(estimates.size());
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  KeypointAlignment a;
  a.T_world_model.linear() = svd.matrixU() * D * svd.matrixV().transpose();
  a.T_world_model.translation() = t;
  a.num_matched = static_cast<int>(estimates.size());
  for (const Pose& e : estimates) {
    a.max_translation_error = std::max(a.max_translation_error, (e.translation() - t).norm());
    const Eigen::AngleAxisd d(a.T_world_model.linear().transpose() * e.linear());
    a.max_rotation_error_deg =
        std::max(a.max_rotation_error_deg, std::abs(d.angle()) * 180.0 / 3.14159265358979);
  }
  return a;
}

}  // namespace urbanmvs::sensors
