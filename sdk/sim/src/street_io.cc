// A synthetic street on disk: the KITTI odometry layout plus its ground truth and keypoints.
#include "urbanmvs/sim/street_io.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <system_error>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/parallel.h"
#include "urbanmvs/io/depth_io.h"
#include "urbanmvs/io/image_io.h"
#include "urbanmvs/io/kitti_odometry.h"

namespace urbanmvs::sim {
namespace fs = std::filesystem;
namespace {

void MakeDirectory(const fs::path& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw InputError(dir.string(),
                     "cannot create the folder: " +
                         (ec ? ec.message() : std::string("a file of that name exists")));
  }
}

std::string WithExtension(const std::string& name, const std::string& extension) {
  return fs::path(name).replace_extension(extension).string();
}

Color PixelColor(const ImageU8& image, int x, int y) {
  x = std::clamp(x, 0, image.width() - 1);
  y = std::clamp(y, 0, image.height() - 1);
  if (image.channels() == 1) return Color(image(x, y), image(x, y), image(x, y));
  return Color(image(x, y, 0), image(x, y, 1), image(x, y, 2));
}

}  // namespace

io::ColmapModel KeypointModel(const SyntheticStreet& street) {
  const Sequence& seq = street.sequence;
  io::ColmapModel model;
  if (seq.frames.empty()) return model;
  model.cameras[1] = io::ColmapFromPinhole(seq.frames[0].camera, 1);
  for (int k = 0; k < seq.size(); ++k) {
    io::ColmapImage image;
    image.image_id = static_cast<uint32_t>(k + 1);
    image.camera_id = 1;
    image.name = seq.frames[k].name;
    io::SetColmapPose(seq.frames[k].T_world_camera, &image);
    model.images[image.image_id] = image;
  }
  for (size_t i = 0; i < street.keypoints.size(); ++i) {
    const SimKeypoint& kp = street.keypoints[i];
    io::ColmapPoint3D point;
    point.point3d_id = i + 1;
    point.xyz = kp.position;
    double error = 0;
    for (const SimObservation& obs : kp.observations) {
      const Frame& frame = seq.frames[obs.frame];
      io::ColmapImage& image = model.images[static_cast<uint32_t>(obs.frame + 1)];
      point.track.push_back({image.image_id, static_cast<uint32_t>(image.points2d.size())});
      image.points2d.push_back(obs.pixel + Eigen::Vector2d(0.5, 0.5));  // COLMAP: centres at +0.5
      image.point3d_ids.push_back(static_cast<int64_t>(point.point3d_id));
      const Eigen::Vector3d p = frame.T_world_camera.inverse() * kp.position;
      error += p.z() > 0 ? (frame.camera.Project(p) - obs.pixel).norm() : 0.0;
      if (obs.frame == kp.anchor_frame) {
        point.color = PixelColor(frame.image, static_cast<int>(std::lround(obs.pixel.x())),
                                 static_cast<int>(std::lround(obs.pixel.y())));
      }
    }
    point.error = kp.observations.empty() ? 0.0 : error / kp.observations.size();
    model.points3d[point.point3d_id] = std::move(point);
  }
  return model;
}

void WriteStreet(const std::string& dir, const SyntheticStreet& street,
                 const StreetWriteOptions& options) {
  const Sequence& seq = street.sequence;
  const size_t n = seq.frames.size();
  if ((options.depth && street.depth.size() != n) ||
      (options.normals && street.normal.size() != n) ||
      (options.labels && street.labels.size() != n)) {
    throw InputError(
        dir, StrCat("the street has ", n, " frames but ", street.depth.size(), " depth, ",
                    street.normal.size(), " normal and ", street.labels.size(), " label maps"));
  }
  MakeDirectory(dir);
  io::WriteKittiOdometry(dir, seq);
  const fs::path root(dir);
  if (options.depth) MakeDirectory(root / "depth_gt");
  if (options.normals) MakeDirectory(root / "normal_gt");
  if (options.labels) MakeDirectory(root / "labels_gt");
  ParallelFor(0, seq.size(), [&](int k) {
    const std::string& name = seq.frames[k].name;
    if (options.depth) io::WriteDepthPng((root / "depth_gt" / name).string(), street.depth[k]);
    if (options.normals) {
      io::WritePfm((root / "normal_gt" / WithExtension(name, ".pfm")).string(), street.normal[k]);
    }
    if (options.labels) io::WritePng((root / "labels_gt" / name).string(), street.labels[k]);
  });
  if (options.keypoints && !street.keypoints.empty()) {
    MakeDirectory(root / "colmap_sparse");
    io::WriteColmapModelText((root / "colmap_sparse").string(), KeypointModel(street));
  }
}

StreetSummary Summarize(const SyntheticStreet& street) {
  const Sequence& seq = street.sequence;
  StreetSummary s;
  s.num_frames = seq.size();
  if (seq.frames.empty()) return s;
  s.width = seq.frames[0].camera.width;
  s.height = seq.frames[0].camera.height;
  s.has_right = seq.HasRight();
  if (seq.HasScans()) {
    s.min_points_per_scan = std::numeric_limits<size_t>::max();
    size_t total = 0;
    for (const LidarScan& scan : seq.scans) {
      s.min_points_per_scan = std::min(s.min_points_per_scan, scan.points.size());
      s.max_points_per_scan = std::max(s.max_points_per_scan, scan.points.size());
      total += scan.points.size();
    }
    s.mean_points_per_scan = static_cast<double>(total) / seq.scans.size();
  }
  s.num_keypoints = street.keypoints.size();
  size_t observations = 0;
  for (const SimKeypoint& kp : street.keypoints) {
    s.num_outlier_keypoints += kp.outlier;
    observations += kp.observations.size();
  }
  s.mean_observations = s.num_keypoints ? static_cast<double>(observations) / s.num_keypoints : 0.0;

  std::array<size_t, kNumLabels> counts{};
  size_t pixels = 0;
  double min_depth = std::numeric_limits<double>::infinity(), max_depth = 0;
  for (size_t k = 0; k < street.depth.size(); ++k) {
    for (size_t i = 0; i < street.depth[k].size(); ++i) {
      const float d = street.depth[k].data()[i];
      if (d > 0) {
        min_depth = std::min<double>(min_depth, d);
        max_depth = std::max<double>(max_depth, d);
      }
      const uint8_t label = street.labels[k].data()[i];
      if (label < kNumLabels) ++counts[label];
      ++pixels;
    }
  }
  if (max_depth > 0) {
    s.min_depth = min_depth;
    s.max_depth = max_depth;
  }
  for (int l = 0; l < kNumLabels; ++l)
    s.label_fraction[l] = pixels ? double(counts[l]) / pixels : 0.0;
  s.textureless_fraction = s.label_fraction[static_cast<int>(Label::kRoadTextureless)] +
                           s.label_fraction[static_cast<int>(Label::kWallTextureless)];
  return s;
}

}  // namespace urbanmvs::sim
