// The ground truth of the rendered frames against the analytic scene.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "street_fixture.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs::sim {
namespace {

using testing::SmallStreet;
using testing::WeavingStreet;

uint8_t L(Label label) { return static_cast<uint8_t>(label); }

Eigen::Vector3d NormalAt(const ImageF& normal, int x, int y) {
  return Eigen::Vector3d(normal(x, y, 0), normal(x, y, 1), normal(x, y, 2));
}

double AngleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::atan2(a.cross(b).norm(), a.dot(b));
}

// Road pixels: depth = the analytic depth of the plane y = road_y along the pixel's ray, normal =
// up.
void CheckRoad(const SyntheticStreet& street) {
  const double road_y = street.scene.layout().road_y;
  for (int k = 0; k < street.sequence.size(); ++k) {
    const Frame& frame = street.sequence.frames[k];
    const Eigen::Matrix3d R = frame.T_world_camera.linear();
    const Eigen::Vector3d C = frame.T_world_camera.translation();
    // The plane in the camera frame: n_c . X_c = road_y - C.y with n_c = R^T e_y (pointing down).
    const Eigen::Vector3d down_camera = R.transpose() * Eigen::Vector3d::UnitY();
    int count = 0;
    double max_depth_error = 0, max_angle = 0;
    for (int y = 0; y < frame.camera.height; ++y) {
      for (int x = 0; x < frame.camera.width; ++x) {
        const uint8_t label = street.labels[k](x, y);
        if (label != L(Label::kRoad) && label != L(Label::kRoadTextureless)) continue;
        const Eigen::Vector3d ray = frame.camera.Unproject(x, y, 1.0);
        const double analytic = (road_y - C.y()) / down_camera.dot(ray);
        const double depth = street.depth[k](x, y);
        max_depth_error = std::max(max_depth_error, std::abs(depth - analytic) / analytic);
        max_angle =
            std::max(max_angle, AngleBetween(NormalAt(street.normal[k], x, y), -down_camera));
        ++count;
      }
    }
    EXPECT_GT(count, 5000) << "frame " << k;
    EXPECT_LT(max_depth_error, 1e-6) << "frame " << k;  // float storage
    EXPECT_LT(max_angle, 1e-3) << "frame " << k;
  }
}

TEST(Geometry, RoadDepthAndNormalAreThePlanes) { CheckRoad(SmallStreet()); }

TEST(Geometry, RoadDepthAndNormalWithYawAndLateralMotion) {
  const SyntheticStreet& street = WeavingStreet();
  EXPECT_GT(RotationAngle(street.sequence.frames[0].T_world_camera), 0.05);  // really rotated
  CheckRoad(street);
}

// Facade pixels: the back-projected point lies on a face of a building, and the normal is that
// face's normal.
TEST(Geometry, FacadePointsLieOnBuildingFaces) {
  const SyntheticStreet& street = WeavingStreet();
  const auto& buildings = street.scene.layout().buildings;
  int checked = 0, on_face = 0;
  for (int k = 0; k < street.sequence.size(); k += 2) {
    const Frame& frame = street.sequence.frames[k];
    const Eigen::Matrix3d R = frame.T_world_camera.linear();
    for (int y = 0; y < frame.camera.height; ++y) {
      for (int x = 0; x < frame.camera.width; ++x) {
        const uint8_t label = street.labels[k](x, y);
        if (label != L(Label::kFacade) && label != L(Label::kWallTextureless)) continue;
        const double depth = street.depth[k](x, y);
        const Eigen::Vector3d P = frame.T_world_camera * frame.camera.Unproject(x, y, depth);
        const Eigen::Vector3d n_world = R * NormalAt(street.normal[k], x, y);
        ++checked;
        const double tolerance = 1e-6 * depth + 1e-6;
        for (const Building& b : buildings) {
          bool inside = true;
          for (int a = 0; a < 3; ++a) {
            inside = inside && P[a] > b.min[a] - tolerance && P[a] < b.max[a] + tolerance;
          }
          if (!inside) continue;
          // On which face? The normal must be that face's axis, pointing out of the box.
          int axis;
          n_world.cwiseAbs().maxCoeff(&axis);
          const double face = n_world[axis] > 0 ? b.max[axis] : b.min[axis];
          if (std::abs(P[axis] - face) < tolerance &&
              std::abs(std::abs(n_world[axis]) - 1) < 1e-6) {
            ++on_face;
            break;
          }
        }
      }
    }
  }
  EXPECT_GT(checked, 10000);
  EXPECT_EQ(on_face, checked);
}

// The white wall is the front of a left building: its normal is +x in the world (towards the
// street).
TEST(Geometry, TexturelessWallFacesTheStreet) {
  const SyntheticStreet& street = SmallStreet();
  int count = 0;
  double max_angle = 0;
  for (int y = 0; y < street.depth[0].height(); ++y) {
    for (int x = 0; x < street.depth[0].width(); ++x) {
      if (street.labels[0](x, y) != L(Label::kWallTextureless)) continue;
      max_angle = std::max(
          max_angle, AngleBetween(NormalAt(street.normal[0], x, y), Eigen::Vector3d::UnitX()));
      ++count;
    }
  }
  EXPECT_GT(count, 500);
  EXPECT_LT(max_angle, 1e-6);  // frame 0 is the world frame
}

// Pole pixels lie on the cylinder, and the facade (or road) next to a pole in the same row is
// farther away.
TEST(Geometry, PolesAreOnTheCylinderAndNearerThanTheFacadeBehind) {
  const SyntheticStreet& street = SmallStreet();
  const auto& poles = street.scene.layout().poles;
  const Frame& frame = street.sequence.frames[0];
  const ImageF& depth = street.depth[0];
  const ImageU8& labels = street.labels[0];
  int pole_pixels = 0, on_cylinder = 0, compared = 0, nearer = 0;
  for (int y = 0; y < depth.height(); ++y) {
    for (int x = 0; x < depth.width(); ++x) {
      if (labels(x, y) != L(Label::kPole)) continue;
      ++pole_pixels;
      const Eigen::Vector3d P = frame.T_world_camera * frame.camera.Unproject(x, y, depth(x, y));
      for (const Pole& p : poles) {
        const double r = std::hypot(P.x() - p.x, P.z() - p.z);
        if (std::abs(r - p.radius) < 1e-5 * depth(x, y) && P.y() >= p.top_y - 1e-6) {
          ++on_cylinder;
          break;
        }
      }
      // The first non-pole, non-sign pixel to the left and to the right in this row.
      for (int step : {-1, 1}) {
        int xs = x + step;
        while (xs >= 0 && xs < depth.width() &&
               (labels(xs, y) == L(Label::kPole) || labels(xs, y) == L(Label::kSign))) {
          xs += step;
        }
        if (xs < 0 || xs >= depth.width() || labels(xs, y) != L(Label::kFacade)) continue;
        ++compared;
        if (depth(xs, y) > depth(x, y) + 0.5) ++nearer;  // at least half a metre behind
      }
    }
  }
  EXPECT_GT(pole_pixels, 100);
  EXPECT_EQ(on_cylinder, pole_pixels);
  EXPECT_GT(compared, 100);
  EXPECT_EQ(nearer, compared);
}

TEST(Geometry, SkyHasNoDepthAndEveryNormalFacesTheCamera) {
  const SyntheticStreet& street = WeavingStreet();
  for (int k = 0; k < street.sequence.size(); ++k) {
    const PinholeCamera& camera = street.sequence.frames[k].camera;
    int sky = 0, bad = 0;
    for (int y = 0; y < camera.height; ++y) {
      for (int x = 0; x < camera.width; ++x) {
        const Eigen::Vector3d n = NormalAt(street.normal[k], x, y);
        const float d = street.depth[k](x, y);
        if (street.labels[k](x, y) == L(Label::kSky)) {
          ++sky;
          bad += d != 0 || n.norm() != 0;
          continue;
        }
        const Eigen::Vector3d ray = camera.Unproject(x, y, 1.0);
        bad += !(d > 0) || std::abs(n.norm() - 1) > 1e-6 || n.dot(ray) >= 0;
      }
    }
    const double sky_fraction = double(sky) / (camera.width * camera.height);
    EXPECT_GT(sky_fraction, 0.01) << "frame " << k;
    EXPECT_LT(sky_fraction, 0.3) << "frame " << k;
    EXPECT_EQ(bad, 0) << "frame " << k;
  }
}

TEST(Geometry, EveryLabelIsSeenAndDepthsAreBounded) {
  const SyntheticStreet& street = SmallStreet();
  const SyntheticStreetOptions& o = street.options;
  const double max_depth = (o.num_frames - 1) * o.frame_spacing + o.end_wall_distance;
  std::vector<int> histogram(kNumLabels, 0);
  float deepest = 0;
  for (int k = 0; k < street.sequence.size(); ++k) {
    for (size_t i = 0; i < street.labels[k].size(); ++i) {
      ++histogram[street.labels[k].data()[i]];
      deepest = std::max(deepest, street.depth[k].data()[i]);
    }
  }
  for (int l = 0; l < kNumLabels; ++l) {
    if (l == L(Label::kCar)) {
      EXPECT_EQ(histogram[l], 0);  // no car unless asked for
      continue;
    }
    EXPECT_GT(histogram[l], 200) << ToString(static_cast<Label>(l));
  }
  EXPECT_LE(deepest, max_depth + 1e-3);
  EXPECT_GT(deepest, 0.8 * o.end_wall_distance);  // the end of the street is in view
}

// A car at the camera's speed stays at the same depth and place in every frame; it is in the LiDAR
// scans and no keypoint lies on it.
TEST(Geometry, TheCarDrivesAheadAtTheCamerasSpeed) {
  SyntheticStreetOptions o;
  o.width = 320;
  o.height = 96;
  o.num_frames = 3;
  o.supersampling = 1;
  o.car_distance = 10.0;
  const SyntheticStreet street = GenerateStreet(o);
  const PinholeCamera& camera = street.sequence.frames[0].camera;
  // The pixel straight ahead, a little below the horizon: the car's rear.
  const int x = static_cast<int>(camera.cx), y = static_cast<int>(camera.cy + 0.1 * camera.fy);
  for (int k = 0; k < o.num_frames; ++k) {
    EXPECT_EQ(street.labels[k](x, y), L(Label::kCar)) << k;
    EXPECT_NEAR(street.depth[k](x, y), 10.0, 1e-3) << k;
    const auto& labels = street.scan_labels[k];
    EXPECT_NE(std::find(labels.begin(), labels.end(), Label::kCar), labels.end()) << k;
  }
  for (const SimKeypoint& kp : street.keypoints) {
    const Eigen::Vector3d p = kp.true_position;
    EXPECT_FALSE(std::abs(p.x()) < 0.95 && p.y() > street.scene.layout().road_y - 1.55 &&
                 p.y() < street.scene.layout().road_y - 0.05 && p.z() > 9.9 && p.z() < 17.0)
        << "a keypoint on the car";
  }
}

TEST(Geometry, SceneRaysHitTheExpectedPrimitives) {
  const Scene& scene = SmallStreet().scene;
  SurfaceHit hit;
  // Straight down from 1 m above the road onto the asphalt.
  ASSERT_TRUE(scene.Intersect(Eigen::Vector3d(0, 0.65, 30), Eigen::Vector3d(0, 1, 0), 1e9, &hit));
  EXPECT_EQ(hit.label, Label::kRoad);
  EXPECT_NEAR(hit.t, 1.0, 1e-12);
  // Straight up: nothing (the sky).
  EXPECT_FALSE(scene.Intersect(Eigen::Vector3d(0, 0, 30), Eigen::Vector3d(0, -1, 0), 1e9, &hit));
  // Along the street: the end wall at last camera + end_wall_distance.
  const SyntheticStreetOptions& o = SmallStreet().options;
  ASSERT_TRUE(scene.Intersect(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 1), 1e9, &hit));
  EXPECT_EQ(hit.label, Label::kFacade);
  EXPECT_NEAR(hit.t, (o.num_frames - 1) * o.frame_spacing + o.end_wall_distance, 1e-9);
  // Sideways to the right, at the middle of a right-side building away from poles: its front.
  int tested = 0;
  for (const Building& b : scene.layout().buildings) {
    if (b.front_axis != 0 || b.front_sign != -1) continue;
    const double z = 0.5 * (b.min.z() + b.max.z());
    bool clear = true;
    for (const Pole& p : scene.layout().poles) clear = clear && std::abs(p.z - z) > 1.0;
    if (!clear) continue;
    ASSERT_TRUE(scene.Intersect(Eigen::Vector3d(0, 0, z), Eigen::Vector3d(1, 0, 0), 1e9, &hit));
    EXPECT_EQ(hit.kind, SurfaceHit::Kind::kBuilding);
    EXPECT_NEAR(hit.t, b.min.x(), 1e-12);
    EXPECT_LE(hit.t, o.road_offset + 0.5 * o.road_width + o.sidewalk_width + o.max_setback);
    EXPECT_NEAR(hit.normal.x(), -1.0, 1e-15);
    ++tested;
  }
  EXPECT_GT(tested, 2);
  // A ray limited by t_max stops short.
  EXPECT_FALSE(scene.Intersect(Eigen::Vector3d(0, 0.65, 30), Eigen::Vector3d(0, 1, 0), 0.99, &hit));
}

}  // namespace
}  // namespace urbanmvs::sim
