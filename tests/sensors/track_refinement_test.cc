// The refinement of a tracked point over its track (poses fixed) on a synthetic street: known
// points on two facades and the road seen from a car driving through it, noisy and corrupted
// observations, against the exact points.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "urbanmvs/sensors/keypoint_tracker.h"
#include "urbanmvs/sensors/track_refinement.h"

namespace urbanmvs::sensors {
namespace {

PinholeCamera KittiCamera() {
  PinholeCamera c;
  c.width = 1242;
  c.height = 375;
  c.fx = c.fy = 721.5;
  c.cx = 609.6;
  c.cy = 172.9;
  return c;
}

// Forward at 1.1 m per frame with a slow turn and some sway, as on drive 0013.
std::vector<Pose> Drive(int n) {
  std::vector<Pose> poses;
  for (int i = 0; i < n; ++i) {
    Pose T = Pose::Identity();
    T.linear() = Eigen::AngleAxisd(0.002 * i, Eigen::Vector3d::UnitY()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.02 * i + 0.01 * std::sin(i), 0, 1.1 * i);
    poses.push_back(T);
  }
  return poses;
}

// Facades at x = -7 and +8 m, the road 1.65 m below the camera (y down), 6..40 m ahead.
std::vector<Eigen::Vector3d> StreetPoints(int n, std::mt19937* rng) {
  std::uniform_real_distribution<double> z(12.0, 45.0), h(-6.0, 1.5), side(-5.0, 5.0);
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) {
    switch (i % 3) {
      case 0:
        points.emplace_back(-7.0, h(*rng), z(*rng));
        break;
      case 1:
        points.emplace_back(8.0, h(*rng), z(*rng));
        break;
      default:
        points.emplace_back(side(*rng), 1.65, z(*rng));
    }
  }
  return points;
}

std::vector<PointObservation> Observe(const Eigen::Vector3d& X, const std::vector<Pose>& poses,
                                      double noise, std::mt19937* rng) {
  std::normal_distribution<double> gauss(0.0, noise);
  std::vector<PointObservation> obs;
  for (const Pose& T : poses) {
    const Eigen::Vector2d p = KittiCamera().Project(T.inverse() * X);
    obs.push_back({p + Eigen::Vector2d(gauss(*rng), gauss(*rng)), KittiCamera(), T});
  }
  return obs;
}

// Relative depth error of `Y` against `X` in the last camera (where the point is nearest).
double DepthError(const Eigen::Vector3d& Y, const Eigen::Vector3d& X, const Pose& T) {
  const double z = (T.inverse() * X).z();
  return std::abs((T.inverse() * Y).z() - z) / z;
}

double Median(std::vector<double> v) {
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

TEST(TrackRefinement, ExactObservationsStayExact) {
  std::mt19937 rng(1);
  const std::vector<Pose> poses = Drive(8);
  const Eigen::Vector3d X(-7.0, -2.0, 25.0);
  const std::vector<PointObservation> obs = Observe(X, poses, 0.0, &rng);
  const RefinedPoint r = RefinePoint(obs, X + Eigen::Vector3d(0.3, -0.2, 1.5));
  ASSERT_TRUE(r.ok);
  EXPECT_LT((r.point - X).norm(), 1e-6);
  for (double e : r.errors) EXPECT_LT(e, 1e-6);
}

// Gaussian pixel noise (0.5 px) and, in a quarter of the tracks, one observation off by 4 px (a
// corner that slipped along an edge): the refined point is nearer the truth than the linear
// triangulation it starts from, and far nearer where an observation is off.
TEST(TrackRefinement, RefinedPointsAreNearerTheTruthThanTheTriangulation) {
  std::mt19937 rng(7);
  const std::vector<Pose> poses = Drive(8);
  const std::vector<Eigen::Vector3d> points = StreetPoints(600, &rng);
  std::vector<double> dlt_clean, refined_clean, dlt_slip, refined_slip;
  for (size_t i = 0; i < points.size(); ++i) {
    std::vector<PointObservation> obs = Observe(points[i], poses, 0.5, &rng);
    const bool slip = i % 4 == 0;
    if (slip) obs[3 + i % 3].pixel += Eigen::Vector2d(4.0, -1.0);
    Eigen::Vector3d dlt;
    ASSERT_TRUE(TriangulatePoint(obs, TriangulationMethod::kDlt, &dlt));
    const RefinedPoint r = RefinePoint(obs, dlt);
    ASSERT_TRUE(r.ok);
    (slip ? dlt_slip : dlt_clean).push_back(DepthError(dlt, points[i], poses.back()));
    (slip ? refined_slip : refined_clean).push_back(DepthError(r.point, points[i], poses.back()));
    if (slip) {
      // The slipped observation has the largest residual: the tracker's multi-view check drops it.
      const size_t worst = std::max_element(r.errors.begin(), r.errors.end()) - r.errors.begin();
      EXPECT_EQ(worst, 3 + i % 3) << "point " << i;
    }
  }
  const double mc = Median(dlt_clean), rc = Median(refined_clean);
  const double ms = Median(dlt_slip), rs = Median(refined_slip);
  std::printf(
      "median relative depth error: clean tracks DLT %.4f refined %.4f; with a slipped "
      "observation DLT %.4f refined %.4f\n",
      mc, rc, ms, rs);
  EXPECT_LT(rc, mc);
  EXPECT_LT(rs, 0.7 * ms);
}

// The covariance predicts the spread of the refined depth: the empirical standard deviation over
// noise draws of one point matches DepthSigma within 20 %.
TEST(TrackRefinement, CovariancePredictsTheDepthSpread) {
  std::mt19937 rng(3);
  const std::vector<Pose> poses = Drive(8);
  const Eigen::Vector3d X(8.0, -1.0, 30.0);
  const double noise = 0.5;
  const Pose& last = poses.back();
  const double z = (last.inverse() * X).z();
  double sum2 = 0;
  const int n = 2000;
  for (int k = 0; k < n; ++k) {
    const std::vector<PointObservation> obs = Observe(X, poses, noise, &rng);
    const RefinedPoint r = RefinePoint(obs, X, {10, 100.0});  // no robust loss: Gaussian noise
    const double dz = (last.inverse() * r.point).z() - z;
    sum2 += dz * dz;
  }
  const double empirical = std::sqrt(sum2 / n);
  const std::vector<PointObservation> exact = Observe(X, poses, 0.0, &rng);
  const double predicted = DepthSigma(PointCovariance(exact, X, noise), last);
  std::printf("depth sigma at %.1f m: predicted %.4f m, measured %.4f m\n", z, predicted,
              empirical);
  EXPECT_NEAR(empirical, predicted, 0.2 * predicted);
  // Pose noise weighs in: a camera centre uncertainty of 5 cm widens the prediction.
  EXPECT_GT(DepthSigma(PointCovariance(exact, X, noise, 0.05), last), 1.2 * predicted);
  // A point straight ahead (along the motion) has no parallax: parallel rays, no covariance.
  const Pose still = Pose::Identity();
  const std::vector<Pose> same(3, still);
  EXPECT_EQ(PointCovariance(Observe(X, same, 0.0, &rng), X, noise).norm(), 0.0);
}

// Cars that move while the camera passes. A crossing car leaves residuals far above the tracker's
// bound (max_reprojection_error, 1 px). A car moving along the road, parallel to the camera, moves
// along its epipolar lines: a static point at another depth explains its track to within the
// bound, so no multi-view check can reject it (the limit of any monocular tracker; the test pins
// it so that a change of it is seen).
TEST(TrackRefinement, MovingCarsAreNotStaticPoints) {
  const std::vector<Pose> poses = Drive(8);
  struct Car {
    Eigen::Vector3d start, step;  // metres, metres per frame
    bool rejected;
  };
  const Car cars[] = {
      {{-3.0, 1.0, 20.0}, {0.2, 0.0, 0.0}, true},    // crossing from the left at 2 m/s
      {{4.0, 1.0, 15.0}, {-0.2, 0.0, 0.0}, true},    // crossing from the right
      {{-3.0, 1.0, 30.0}, {0.0, 0.0, -1.0}, false},  // oncoming at 10 m/s
      {{3.0, 1.0, 15.0}, {0.0, 0.0, 0.5}, false},    // ahead in the next lane, slower
      {{-3.0, 1.0, 20.0}, {0.0, 0.0, 0.0}, false},   // parked: a static point
  };
  for (const Car& car : cars) {
    std::vector<PointObservation> obs;
    for (size_t i = 0; i < poses.size(); ++i) {
      const Eigen::Vector3d X = car.start + static_cast<double>(i) * car.step;
      obs.push_back({KittiCamera().Project(poses[i].inverse() * X), KittiCamera(), poses[i]});
    }
    Eigen::Vector3d X;
    const bool triangulated = TriangulatePoint(obs, TriangulationMethod::kDlt, &X);
    const RefinedPoint r = triangulated ? RefinePoint(obs, X) : RefinedPoint{};
    const double worst = r.ok ? *std::max_element(r.errors.begin(), r.errors.end()) : -1;
    std::printf("car moving (%.1f, %.1f, %.1f) m per frame: %s, worst residual %.3f px\n",
                car.step.x(), car.step.y(), car.step.z(), r.ok ? "in front" : "behind a camera",
                worst);
    if (car.rejected) {
      EXPECT_TRUE(!r.ok || worst > 3.0);
    } else {
      ASSERT_TRUE(r.ok);
      EXPECT_LT(worst, 1.0);
      if (car.step.norm() == 0) EXPECT_LT(worst, 1e-4);
    }
  }
}

TEST(TrackRefinement, BadOptions) {
  TrackRefinementOptions o;
  o.huber_pixels = 0;
  std::string error;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("huber_pixels"), std::string::npos) << error;
  o = {};
  o.max_iterations = -1;
  EXPECT_FALSE(o.Check(&error));
  EXPECT_NE(error.find("max_iterations"), std::string::npos) << error;
}

}  // namespace
}  // namespace urbanmvs::sensors
