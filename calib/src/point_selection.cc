#include "point_selection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "urbanmvs/core/parallel.h"

namespace urbanmvs::calib::internal {

namespace {

// Points nearer than this are still occluders, but never compared (metres).
constexpr double kMinOccluderDepth = 0.5;
// A plane fit needs this many points of the scan around the point.
constexpr int kMinNormalPoints = 6;
// Eigenvalues of the neighbours' scatter: the middle one at least this fraction of the largest
// (not a single ring), the smallest at most this fraction of the middle one (flat).
constexpr double kMinPlaneSpread = 0.01;
constexpr double kMaxPlaneThickness = 0.05;
// Metres (plus a fraction of the depth for the LiDAR's range noise): a neighbour this far off the
// plane marks a depth edge.
constexpr double kEdgeDistance = 0.1;
constexpr double kEdgeDistancePerMetre = 0.01;

bool InsideBorder(const PinholeCamera& camera, const Eigen::Vector2d& uv, double border) {
  return uv.x() >= border && uv.y() >= border && uv.x() <= camera.width - 1 - border &&
         uv.y() <= camera.height - 1 - border;
}

// SplitMix64's finaliser: a well-mixed 64-bit hash, for random but reproducible draws.
uint64_t Mix(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

}  // namespace

void DepthBuffer::Build(const PinholeCamera& camera,
                        const std::vector<Eigen::Vector3d>& points_camera) {
  if (!depth_.SameShape(camera.width, camera.height)) {
    depth_ = ImageF(camera.width, camera.height, 1, 0.0f);
    index_ = Image<int32_t>(camera.width, camera.height, 1, -1);
  } else {
    depth_.Fill(0.0f);
    index_.Fill(-1);
  }
  for (size_t i = 0; i < points_camera.size(); ++i) {
    const Eigen::Vector3d& p = points_camera[i];
    if (p.z() < kMinOccluderDepth) continue;
    const Eigen::Vector2d uv = camera.Project(p);
    const int x = static_cast<int>(std::lround(uv.x()));
    const int y = static_cast<int>(std::lround(uv.y()));
    if (!depth_.InBounds(x, y)) continue;
    float& d = depth_(x, y);
    if (d == 0 || p.z() < d) {
      d = static_cast<float>(p.z());
      index_(x, y) = static_cast<int32_t>(i);
    }
  }
}

void DepthBuffer::Neighbours(double u, double v, int radius, std::vector<int>* indices) const {
  indices->clear();
  const int cx = static_cast<int>(std::lround(u));
  const int cy = static_cast<int>(std::lround(v));
  for (int y = std::max(0, cy - radius); y <= std::min(depth_.height() - 1, cy + radius); ++y) {
    for (int x = std::max(0, cx - radius); x <= std::min(depth_.width() - 1, cx + radius); ++x) {
      if (index_(x, y) >= 0) indices->push_back(index_(x, y));
    }
  }
}

bool FitPlane(const std::vector<Eigen::Vector3d>& points, int centre,
              const std::vector<int>& indices, double max_distance, Eigen::Vector3d* normal,
              Eigen::Vector3d* on_plane) {
  const Eigen::Vector3d& x = points[centre];
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (int i : indices) {
    if ((points[i] - x).norm() > max_distance) continue;
    mean += points[i];
    ++n;
  }
  if (n < kMinNormalPoints) return false;
  mean /= n;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    if ((points[i] - x).norm() > max_distance) continue;
    const Eigen::Vector3d d = points[i] - mean;
    covariance += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d lambda = eigen.eigenvalues();  // ascending
  // Spread along a second direction (several rings), and thin across the plane.
  if (!(lambda(1) > kMinPlaneSpread * lambda(2)) || !(lambda(0) < kMaxPlaneThickness * lambda(1))) {
    return false;
  }
  *normal = eigen.eigenvectors().col(0);
  if (normal->dot(x) > 0) *normal = -*normal;
  // Every point around it on that plane: a point next to a depth edge (the border of a sign, a
  // pole in front of a wall) has its patch straddle two surfaces that move apart between views.
  const double off_plane = kEdgeDistance + kEdgeDistancePerMetre * x.z();
  for (int i : indices) {
    if (std::abs(normal->dot(points[i] - mean)) > off_plane) return false;
  }
  *on_plane = x - normal->dot(x - mean) * *normal;
  return true;
}

bool DepthBuffer::Visible(double u, double v, double depth, int radius, double tolerance) const {
  const int cx = static_cast<int>(std::lround(u));
  const int cy = static_cast<int>(std::lround(v));
  const float nearest_allowed = static_cast<float>(depth * (1 - tolerance));
  for (int y = std::max(0, cy - radius); y <= std::min(depth_.height() - 1, cy + radius); ++y) {
    for (int x = std::max(0, cx - radius); x <= std::min(depth_.width() - 1, cx + radius); ++x) {
      const float d = depth_(x, y);
      if (d > 0 && d < nearest_allowed) return false;
    }
  }
  return true;
}

std::vector<int> ComparedViews(const Sequence& seq, int s, const LidarCameraOptions& options) {
  std::vector<int> views;
  for (int j = std::max(0, s - options.neighbor_frames);
       j <= std::min(seq.size() - 1, s + options.neighbor_frames); ++j) {
    if (j != s) views.push_back(j);
  }
  if (options.stereo && seq.HasRight() && !seq.right_frames[s].image.empty()) {
    views.push_back(seq.size() + s);
  }
  return views;
}

std::vector<int> ChooseScans(const Sequence& seq, const LidarCameraOptions& options) {
  std::vector<int> all;
  for (int s = 0; s < seq.size(); s += options.scan_step) {
    if (!seq.scans[s].points.empty() && !ComparedViews(seq, s, options).empty()) all.push_back(s);
  }
  if (static_cast<int>(all.size()) <= options.max_scans) return all;
  std::vector<int> chosen;
  for (int i = 0; i < options.max_scans; ++i) {
    // Evenly spread, first and last included.
    const double at = options.max_scans == 1
                          ? 0.5 * (all.size() - 1)
                          : double(i) * (all.size() - 1) / (options.max_scans - 1);
    chosen.push_back(all[static_cast<size_t>(std::lround(at))]);
  }
  chosen.erase(std::unique(chosen.begin(), chosen.end()), chosen.end());
  return chosen;
}

std::vector<PointTrack> SelectPoints(const Sequence& seq, const std::vector<int>& scans,
                                     const std::vector<FrameImages>& images,
                                     const Pose& T_camera_lidar,
                                     const LidarCameraOptions& options) {
  const int level = 0;  // the finest scale
  // Radii and borders are given at full resolution.
  const double scale = std::ldexp(1.0, -options.image_level);
  const int radius = static_cast<int>(std::lround(options.occlusion_radius * scale));
  const double border = options.border * scale;
  const int cell = std::max(1, static_cast<int>(std::lround(options.grid_cell * scale)));
  const int normal_radius =
      std::max(1, static_cast<int>(std::lround(options.normal_radius * scale)));

  std::vector<std::vector<PointTrack>> per_scan(scans.size());
  ParallelFor(
      0, static_cast<int>(scans.size()),
      [&](int k) {
        const int s = scans[k];
        const FrameImages& ref = images[s];
        const PinholeCamera& camera = ref.levels[level].camera;
        const LidarScan& scan = seq.scans[s];
        std::vector<Eigen::Vector3d> in_ref(scan.points.size());
        for (size_t i = 0; i < scan.points.size(); ++i) {
          in_ref[i] = T_camera_lidar * scan.points[i].head<3>().cast<double>();
        }
        DepthBuffer buffer;
        buffer.Build(camera, in_ref);

        // One point per grid cell, drawn at random (a hash of its index) among the textured points
        // the reference camera sees.
        const int cells_x = (camera.width + cell - 1) / cell;
        const int cells_y = (camera.height + cell - 1) / cell;
        std::vector<int> best(static_cast<size_t>(cells_x) * cells_y, -1);
        std::vector<float> texture(scan.points.size(), 0.0f);
        std::vector<uint64_t> draw(scan.points.size(), 0);
        for (size_t i = 0; i < in_ref.size(); ++i) {
          const Eigen::Vector3d& p = in_ref[i];
          if (p.z() < options.min_depth || p.z() > options.max_depth) continue;
          const Eigen::Vector2d uv = camera.Project(p);
          if (!InsideBorder(camera, uv, border)) continue;
          const float g = ref.texture(static_cast<int>(std::lround(uv.x())),
                                      static_cast<int>(std::lround(uv.y())));
          if (g < options.min_gradient) continue;
          if (!buffer.Visible(uv.x(), uv.y(), p.z(), radius, options.occlusion_tolerance)) continue;
          texture[i] = g;
          draw[i] = Mix(static_cast<uint64_t>(s) << 32 | i);
          const size_t c = static_cast<size_t>(static_cast<int>(uv.y()) / cell) * cells_x +
                           static_cast<int>(uv.x()) / cell;
          if (best[c] < 0 || draw[i] < draw[best[c]]) best[c] = static_cast<int>(i);
        }
        // Candidates on a plane the patch can follow, not seen edge-on.
        std::vector<int> candidates;
        std::vector<Eigen::Vector3d> normal(scan.points.size()), on_plane(scan.points.size());
        std::vector<int> neighbours;
        for (int i : best) {
          if (i < 0) continue;
          const Eigen::Vector3d& p = in_ref[i];
          const Eigen::Vector2d uv = camera.Project(p);
          buffer.Neighbours(uv.x(), uv.y(), normal_radius, &neighbours);
          if (!FitPlane(in_ref, i, neighbours, options.normal_distance * p.z(), &normal[i],
                        &on_plane[i])) {
            continue;
          }
          if (-normal[i].dot(p.normalized()) < options.min_view_cosine) continue;
          candidates.push_back(i);
        }
        std::sort(candidates.begin(), candidates.end(),
                  [&](int a, int b) { return draw[a] < draw[b]; });

        // Where each candidate is seen from the neighbouring frames.
        std::vector<std::vector<int>> seen_in(candidates.size());
        std::vector<Eigen::Vector3d> in_other(scan.points.size());
        for (int j : ComparedViews(seq, s, options)) {
          const PinholeCamera& other = images[j].levels[level].camera;
          const Pose T_j_ref = RelativePose(seq, j, s);
          for (size_t i = 0; i < in_ref.size(); ++i) in_other[i] = T_j_ref * in_ref[i];
          buffer.Build(other, in_other);
          for (size_t c = 0; c < candidates.size(); ++c) {
            const Eigen::Vector3d& p = in_other[candidates[c]];
            if (p.z() < kMinOccluderDepth) continue;
            const Eigen::Vector2d uv = other.Project(p);
            if (!InsideBorder(other, uv, border)) continue;
            if (!buffer.Visible(uv.x(), uv.y(), p.z(), radius, options.occlusion_tolerance))
              continue;
            seen_in[c].push_back(j);
          }
        }
        for (size_t c = 0; c < candidates.size(); ++c) {
          if (seen_in[c].empty()) continue;
          PointTrack track;
          track.point_lidar = T_camera_lidar.inverse() * on_plane[candidates[c]];
          track.normal_lidar = T_camera_lidar.linear().transpose() * normal[candidates[c]];
          track.scan = s;
          track.frames = std::move(seen_in[c]);
          track.texture = texture[candidates[c]];
          per_scan[k].push_back(std::move(track));
          if (static_cast<int>(per_scan[k].size()) >= options.points_per_scan) break;
        }
      },
      options.num_threads);
  std::vector<PointTrack> tracks;
  for (auto& list : per_scan) {
    for (auto& t : list) tracks.push_back(std::move(t));
  }
  return tracks;
}

}  // namespace urbanmvs::calib::internal
