#include "urbanmvs/sensors/keypoint_tracker.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/image.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"

namespace urbanmvs::sensors {

bool KeypointTrackerOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(max_corners, 1);
  URBANMVS_CHECK_OPTION(quality_level > 0 && quality_level < 1, quality_level, "must be in (0, 1)");
  URBANMVS_CHECK_OPTION_GE(min_distance, 1.0);
  URBANMVS_CHECK_OPTION(block_size >= 3 && block_size % 2 == 1, block_size, "must be odd and >= 3");
  URBANMVS_CHECK_OPTION(lk_window >= 5 && lk_window % 2 == 1, lk_window, "must be odd and >= 5");
  URBANMVS_CHECK_OPTION_GE(lk_levels, 0);
  URBANMVS_CHECK_OPTION_GT(max_flow_error, 0.0);
  URBANMVS_CHECK_OPTION_GE(min_track_length, 2);
  URBANMVS_CHECK_OPTION_GE(min_triangulation_angle_deg, 0.0);
  URBANMVS_CHECK_OPTION_GT(max_reprojection_error, 0.0);
  URBANMVS_CHECK_OPTION_GT(min_depth, 0.0);
  URBANMVS_CHECK_OPTION(max_depth > min_depth, max_depth, "must be > min_depth");
  URBANMVS_CHECK_OPTION_GE(refine_iterations, 0);
  URBANMVS_CHECK_OPTION_GT(huber_pixels, 0.0);
  URBANMVS_CHECK_OPTION_GT(pixel_sigma, 0.0);
  URBANMVS_CHECK_OPTION_GE(centre_sigma, 0.0);
  URBANMVS_CHECK_OPTION_GE(max_depth_sigma, 0.0);
  return true;
}

namespace {

struct Track {
  std::vector<int> frames;  // indices into sequence.frames
  std::vector<cv::Point2f> pixels;
};

cv::Mat GreyMat(const Frame& frame, const std::string& source) {
  if (frame.image.empty())
    throw InputError(source, "frame " + frame.name + " has no image to track corners in");
  const ImageU8 grey = ToGrey(frame.image);
  cv::Mat m(grey.height(), grey.width(), CV_8UC1);
  for (int y = 0; y < grey.height(); ++y)
    std::copy(grey.row(y), grey.row(y) + grey.width(), m.ptr<uint8_t>(y));
  return m;
}

bool Usable(const Frame& frame, const cv::Point2f& p) {
  if (!frame.camera.InImage(p.x, p.y)) return false;
  const int x = static_cast<int>(std::floor(p.x + 0.5f)),
            y = static_cast<int>(std::floor(p.y + 0.5f));
  return !(frame.HasMask() && frame.mask.InBounds(x, y) && frame.mask(x, y) == 0);
}

enum class Outcome { kKept, kShort, kSmallAngle, kReprojection, kDepth, kUncertain };

struct TrackResult {
  Outcome outcome = Outcome::kShort;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
  int num_kept = 0;                // observations left in the track
  std::vector<int> seeded_frames;  // indices into sequence.frames
};

TrackResult EvaluateTrack(const Sequence& sequence, const Track& t,
                          const KeypointTrackerOptions& options) {
  TrackResult r;
  const int min_length = options.min_track_length;
  if (static_cast<int>(t.frames.size()) < min_length) return r;
  std::vector<PointObservation> obs;
  std::vector<int> frames = t.frames;
  for (size_t k = 0; k < t.frames.size(); ++k) {
    const Frame& f = sequence.frames[t.frames[k]];
    obs.push_back({Eigen::Vector2d(t.pixels[k].x, t.pixels[k].y), f.camera, f.T_world_camera});
  }
  Eigen::Vector3d X;
  if (!TriangulatePoint(obs, options.method, &X)) {
    r.outcome = Outcome::kSmallAngle;
    return r;
  }
  // The robust refinement over the whole track, then without the observations it leaves far off
  // (a moving car, a corner that drifted along an edge), until every one is within the bound.
  RefinedPoint refined;
  const TrackRefinementOptions refinement{options.refine_iterations, options.huber_pixels};
  for (int pass = 0; pass < 3; ++pass) {
    refined = RefinePoint(obs, X, refinement);
    if (!refined.ok) {
      r.outcome = Outcome::kDepth;  // behind a camera or degenerate
      return r;
    }
    X = refined.point;
    std::vector<PointObservation> inliers;
    std::vector<int> inlier_frames;
    for (size_t k = 0; k < obs.size(); ++k) {
      if (refined.errors[k] <= options.max_reprojection_error) {
        inliers.push_back(obs[k]);
        inlier_frames.push_back(frames[k]);
      }
    }
    if (inliers.size() == obs.size()) break;
    if (static_cast<int>(inliers.size()) < min_length || pass == 2) {
      r.outcome = Outcome::kReprojection;
      return r;
    }
    obs.swap(inliers);
    frames.swap(inlier_frames);
  }
  for (const PointObservation& o : obs) {
    const double z = o.T_world_camera.linear().col(2).dot(X - o.T_world_camera.translation());
    if (!(z >= options.min_depth && z <= options.max_depth)) {
      r.outcome = Outcome::kDepth;
      return r;
    }
  }
  if (TriangulationAngleDeg(obs, X) < options.min_triangulation_angle_deg) {
    r.outcome = Outcome::kSmallAngle;
    return r;
  }
  const Eigen::Matrix3d covariance =
      PointCovariance(obs, X, options.pixel_sigma, options.centre_sigma);
  for (size_t k = 0; k < obs.size(); ++k) {
    const Pose& T = obs[k].T_world_camera;
    const double z = T.linear().col(2).dot(X - T.translation());
    const double sigma = DepthSigma(covariance, T);
    if (options.max_depth_sigma == 0 || (sigma > 0 && sigma <= options.max_depth_sigma * z)) {
      r.seeded_frames.push_back(frames[k]);
    }
  }
  if (r.seeded_frames.empty()) {
    r.outcome = Outcome::kUncertain;
    return r;
  }
  r.outcome = Outcome::kKept;
  r.point = X;
  r.num_kept = static_cast<int>(obs.size());
  return r;
}

}  // namespace

WorldKeypoints TrackKeypoints(const Sequence& sequence, const KeypointTrackerOptions& options,
                              KeypointTrackerStats* stats) {
  if (std::string error; !options.Check(&error)) {
    throw std::invalid_argument("KeypointTrackerOptions: " + error);
  }
  const cv::Size window(options.lk_window, options.lk_window);
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 0.01);
  std::vector<Track> active, finished;
  cv::Mat previous;
  for (int i = 0; i < sequence.size(); ++i) {
    const Frame& frame = sequence.frames[i];
    cv::Mat grey = GreyMat(frame, sequence.source);
    if (!active.empty()) {
      std::vector<cv::Point2f> from, to, back;
      for (const Track& t : active) from.push_back(t.pixels.back());
      std::vector<uint8_t> status, status_back;
      std::vector<float> err;
      cv::calcOpticalFlowPyrLK(previous, grey, from, to, status, err, window, options.lk_levels,
                               criteria);
      cv::calcOpticalFlowPyrLK(grey, previous, to, back, status_back, err, window,
                               options.lk_levels, criteria);
      std::vector<Track> still;
      for (size_t k = 0; k < active.size(); ++k) {
        const float fb = std::hypot(back[k].x - from[k].x, back[k].y - from[k].y);
        if (status[k] && status_back[k] && fb <= options.max_flow_error && Usable(frame, to[k])) {
          active[k].frames.push_back(i);
          active[k].pixels.push_back(to[k]);
          still.push_back(std::move(active[k]));
        } else {
          finished.push_back(std::move(active[k]));
        }
      }
      active.swap(still);
    }
    const int need = options.max_corners - static_cast<int>(active.size());
    if (need > 0) {
      cv::Mat mask(grey.rows, grey.cols, CV_8UC1, cv::Scalar(255));
      if (frame.HasMask()) {
        for (int y = 0; y < grey.rows; ++y) {
          for (int x = 0; x < grey.cols; ++x) {
            if (frame.mask(x, y) == 0) mask.at<uint8_t>(y, x) = 0;
          }
        }
      }
      const int radius = static_cast<int>(std::ceil(options.min_distance));
      for (const Track& t : active)
        cv::circle(mask, t.pixels.back(), radius, cv::Scalar(0), cv::FILLED);
      std::vector<cv::Point2f> corners;
      cv::goodFeaturesToTrack(grey, corners, need, options.quality_level, options.min_distance,
                              mask, options.block_size);
      for (const cv::Point2f& c : corners) {
        Track t;
        t.frames.push_back(i);
        t.pixels.push_back(c);
        active.push_back(std::move(t));
      }
    }
    previous = grey;
  }
  for (Track& t : active) finished.push_back(std::move(t));

  KeypointTrackerStats s;
  s.num_tracks = finished.size();
  WorldKeypoints out;
  out.source = "corners tracked in " + sequence.source;
  out.has_tracks = true;
  double total_length = 0, total_seeded = 0;
  for (const Track& t : finished) {
    const TrackResult r = EvaluateTrack(sequence, t, options);
    switch (r.outcome) {
      case Outcome::kShort:
        ++s.num_short;
        continue;
      case Outcome::kSmallAngle:
        ++s.num_small_angle;
        continue;
      case Outcome::kReprojection:
        ++s.num_reprojection;
        continue;
      case Outcome::kDepth:
        ++s.num_depth;
        continue;
      case Outcome::kUncertain:
        ++s.num_uncertain;
        continue;
      case Outcome::kKept:
        break;
    }
    const int index = static_cast<int>(out.points.size());
    out.points.push_back(r.point);
    for (int f : r.seeded_frames) out.points_by_image[sequence.frames[f].name].push_back(index);
    s.num_dropped_observations += t.frames.size() - static_cast<size_t>(r.num_kept);
    total_length += r.num_kept;
    total_seeded += static_cast<double>(r.seeded_frames.size());
  }
  s.num_points = out.points.size();
  s.mean_track_length = s.num_points > 0 ? total_length / static_cast<double>(s.num_points) : 0;
  s.mean_seeded_frames = s.num_points > 0 ? total_seeded / static_cast<double>(s.num_points) : 0;
  if (stats != nullptr) *stats = s;
  return out;
}

}  // namespace urbanmvs::sensors
