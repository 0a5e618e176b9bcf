// The synthetic street sequence: rig, trajectory, and the rendering of every frame, scan and
// keypoint.
#include "urbanmvs/sim/synthetic_street.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include "random.h"
#include "urbanmvs/core/error.h"

namespace urbanmvs::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kReferenceWidth = 1242, kReferenceHeight = 375;

std::string FrameName(int index) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06d.png", index);
  return name;
}

}  // namespace

PinholeCamera StreetCamera(const SyntheticStreetOptions& options) {
  // One scale for both focal lengths keeps the pixels square (fx = fy as in KITTI) and the
  // horizontal field of view exact; the principal point keeps its relative position (pixel-centre
  // aware, as Resized()).
  const double sx = static_cast<double>(options.width) / kReferenceWidth;
  const double sy = static_cast<double>(options.height) / kReferenceHeight;
  PinholeCamera camera;
  camera.width = options.width;
  camera.height = options.height;
  camera.fx = options.reference_fx * sx;
  camera.fy = options.reference_fy * sx;
  camera.cx = (options.reference_cx + 0.5) * sx - 0.5;
  camera.cy = (options.reference_cy + 0.5) * sy - 0.5;
  return camera;
}

Pose StreetPose(const SyntheticStreetOptions& options, int frame) {
  const double phase = 2.0 * kPi * frame / options.motion_period;
  const double yaw = options.yaw_amplitude * kPi / 180.0 * std::cos(phase);
  Pose pose = Pose::Identity();
  // Yaw about the down axis (y): positive turns the optical axis (+z) towards +x (right).
  pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(options.lateral_amplitude * std::sin(phase), 0.0,
                                       frame * options.frame_spacing);
  return pose;
}

Pose StreetRightFromLeft(const SyntheticStreetOptions& options) {
  Pose T_left_right = Pose::Identity();
  T_left_right.translation() = Eigen::Vector3d(options.stereo_baseline, 0, 0);
  return T_left_right;
}

Pose StreetCameraFromLidar(const SyntheticStreetOptions& options) {
  Pose T_camera_lidar = Pose::Identity();
  // Columns: the LiDAR's x (forward), y (left), z (up) in the camera frame (x right, y down, z
  // forward).
  Eigen::Matrix3d R;
  R << 0, -1, 0,  //
      0, 0, -1,   //
      1, 0, 0;
  T_camera_lidar.linear() = R;
  T_camera_lidar.translation() =
      Eigen::Vector3d(0, -options.lidar_height_above_camera, -options.lidar_behind_camera);
  return T_camera_lidar;
}

RenderOptions StreetRenderOptions(const SyntheticStreetOptions& options, int frame, int camera) {
  RenderOptions render;
  render.supersampling = options.supersampling;
  render.texture_filter_width = options.texture_filter_width;
  render.noise_sigma = options.image_noise_sigma;
  render.color = options.color;
  render.noise_seed = internal::Hash(options.seed, 0x1a9e, static_cast<uint64_t>(camera), frame);
  return render;
}

namespace {

// The street at frame k: the static layout plus, with options.car_distance, the car in the
// camera's lane (x = 0 at frame 0's camera; the camera's weave is not followed).
Scene SceneAtFrame(const SyntheticStreetOptions& options, const Scene& street, int k) {
  StreetLayout layout = street.layout();
  Building car;
  const double rear = options.car_distance + options.car_speed * options.frame_spacing * k;
  car.min = Eigen::Vector3d(-0.9, layout.road_y - 1.5, rear);
  car.max = Eigen::Vector3d(0.9, layout.road_y, rear + 4.5);
  car.front_axis = 2;
  car.front_sign = -1;
  car.front_material = Material::kStone;
  car.texture_id = 0xca7;
  car.car = true;
  layout.buildings.push_back(car);
  return Scene(std::move(layout));
}

}  // namespace

SyntheticStreet GenerateStreet(const SyntheticStreetOptions& options) {
  std::string error;
  if (!options.Check(&error)) throw InputError("SyntheticStreetOptions", error);
  SyntheticStreet street;
  street.options = options;
  street.scene = Scene(MakeStreetLayout(options));
  const Scene& scene = street.scene;
  Sequence& sequence = street.sequence;
  sequence.source = "synthetic";
  const PinholeCamera camera = StreetCamera(options);
  const Pose T_left_right = StreetRightFromLeft(options);
  const Pose T_camera_lidar = StreetCameraFromLidar(options);
  if (options.render_lidar) {
    sequence.T_camera_lidar = T_camera_lidar;
    sequence.has_lidar_extrinsic = true;
  }

  LidarModel lidar;
  lidar.num_beams = options.lidar_num_beams;
  lidar.max_elevation = options.lidar_max_elevation;
  lidar.min_elevation = options.lidar_min_elevation;
  lidar.azimuth_step = options.lidar_azimuth_step;
  lidar.min_range = options.lidar_min_range;
  lidar.max_range = options.lidar_max_range;
  lidar.range_noise = options.lidar_range_noise;

  for (int k = 0; k < options.num_frames; ++k) {
    std::optional<Scene> with_car;
    if (options.car_distance > 0) with_car.emplace(SceneAtFrame(options, scene, k));
    const Scene& scene_k = with_car ? *with_car : scene;
    Frame frame;
    frame.index = k;
    frame.name = FrameName(k);
    frame.timestamp = k * options.frame_period;
    frame.camera = camera;
    frame.T_world_camera = StreetPose(options, k);
    RenderedView view =
        RenderView(scene_k, camera, frame.T_world_camera, StreetRenderOptions(options, k, 0));
    frame.image = std::move(view.image);
    street.depth.push_back(std::move(view.depth));
    street.normal.push_back(std::move(view.normal));
    street.labels.push_back(std::move(view.labels));

    if (options.render_right) {
      Frame right = frame;
      right.T_world_camera = frame.T_world_camera * T_left_right;
      right.image =
          RenderView(scene_k, camera, right.T_world_camera, StreetRenderOptions(options, k, 1))
              .image;
      sequence.right_frames.push_back(std::move(right));
    }
    if (options.render_lidar) {
      lidar.noise_seed = internal::Hash(options.seed, 0x11da, k);
      std::vector<Label> labels;
      sequence.scans.push_back(
          SimulateLidarScan(scene_k, frame.T_world_camera * T_camera_lidar, lidar, &labels));
      street.scan_labels.push_back(std::move(labels));
    }
    sequence.frames.push_back(std::move(frame));
  }
  street.keypoints = DetectKeypoints(options, scene, sequence, street.depth);
  return street;
}

}  // namespace urbanmvs::sim
