// The sensor rig: what is mounted on the vehicle and where, in one YAML file. Every sensor (camera,
// LiDAR, IMU, GNSS receiver, or a plain named frame) has a pose relative to a parent, either the
// rig's own frame "rig" or another sensor, so that calibrations are kept as they were measured
// (KITTI raw calibrates the Velodyne to the unrectified camera 0 and the IMU to the Velodyne) and a
// converter writes back exactly the numbers it read. Poses follow pose.h: T_parent_sensor maps
// sensor coordinates into the parent's (X_parent = T_parent_sensor * X_sensor).
//
//   # UrbanMVS sensor rig
//   cameras:
//     - name: cam2
//       width: 1226
//       height: 370
//       fx: 707.0912
//       fy: 707.0912
//       cx: 601.8873
//       cy: 183.1104
//       parent: rig                    # optional, default "rig"
//       T_parent_sensor: [1, 0, 0, -0.0599, 0, 1, 0, 0.0003, 0, 0, 1, -0.0062]  # row-major [R | t]
//       time_offset: 0                 # optional, seconds, default 0
//   lidars:
//     - name: velodyne
//       T_parent_sensor: [...]
//   imus: []        # same keys as lidars
//   gnss: []
//   frames: []      # named frames without data of their own
//
// Cameras are rectified pinhole cameras (camera.h: pixel centres at integer coordinates).
#pragma once

#include <string>
#include <vector>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::calib {

enum class SensorKind { kCamera, kLidar, kImu, kGnss, kFrame };
// "camera", "lidar", "imu", "gnss", "frame".
const char* ToString(SensorKind kind);
bool FromString(const std::string& text, SensorKind* kind);

// The name of the rig's own frame, the root of every chain of parents.
inline constexpr const char kRigFrame[] = "rig";

// Largest |R R^T - I| (any entry) accepted for a rotation: calibration files carry 7 significant
// digits, a typo in one of them is far above this.
inline constexpr double kRotationTolerance = 1e-4;

struct RigSensor {
  std::string name;  // unique in the rig and not "rig", e.g. "cam2", "velodyne"
  SensorKind kind = SensorKind::kCamera;
  std::string parent = kRigFrame;           // "rig" or the name of another sensor or frame
  Pose T_parent_sensor = Pose::Identity();  // sensor -> parent, metres
  // Seconds added to the sensor's timestamps to get rig time (finite; 0 = synchronised).
  double time_offset = 0;
  // Cameras only: intrinsics and image size of the rectified pinhole camera.
  PinholeCamera camera;
};

struct Rig {
  // Where the rig was read from (a path); errors name it. "" for a rig built in memory.
  std::string source;
  // In file order: cameras, lidars, imus, gnss, frames.
  std::vector<RigSensor> sensors;

  // The sensor called `name`, or nullptr.
  const RigSensor* Find(const std::string& name) const;
  RigSensor* Find(const std::string& name);
  // The sensor called `name` of kind `kind`; throws InputError(source, "missing camera 'cam3'
  // (cameras: cam0, cam2)") if there is none.
  const RigSensor& Require(const std::string& name, SensorKind kind) const;
  // Names of the sensors of one kind, in order.
  std::vector<std::string> Names(SensorKind kind) const;

  // T_rig_<name>: the poses along the chain of parents composed ("rig" gives the identity).
  // Throws InputError for an unknown name or a cycle.
  Pose RigFromSensor(const std::string& name) const;
  // T_<to>_<from>: maps points of frame `from` into frame `to` (either may be "rig").
  Pose Transform(const std::string& to, const std::string& from) const;
  // Sets `name`'s T_parent_sensor (its parent stays) so that Transform(to, name) == T_to_sensor.
  void SetTransform(const std::string& to, const std::string& name, const Pose& T_to_sensor);
};

// Throws InputError(rig.source, "<field>: <problem>") for the first problem found: an empty,
// repeated or reserved name, a parent that does not exist, a cycle of parents, a pose that is not
// finite or whose rotation is not orthonormal with determinant +1 (kRotationTolerance), a camera of
// non-positive size or focal length, a principal point that is not finite, a time offset that is
// not finite. Fields are named like "cameras[1] (cam2).T_parent_sensor".
void ValidateRig(const Rig& rig);

// Parses a rig YAML document (the layout above) and validates it. Errors are InputError naming
// `source_name`, the field and its line: "rig.yaml: cameras[0] (cam2).fx (line 7): expected a
// number, found 'abc'". Unknown keys are errors (a typo must not silently keep a default).
Rig RigFromYaml(const std::string& yaml_text, const std::string& source_name);
// RigFromYaml of a file; a missing or unreadable file is an InputError naming it.
Rig ReadRig(const std::string& path);
// The YAML of a rig; numbers are printed with 17 significant digits where needed, so
// RigFromYaml(RigToYaml(rig)) gives back the same doubles.
std::string RigToYaml(const Rig& rig);
// Validates the rig and writes its YAML atomically (temporary file + rename).
void WriteRig(const std::string& path, const Rig& rig);

}  // namespace urbanmvs::calib
