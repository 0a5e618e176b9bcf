#include "urbanmvs/map/map_frame.h"

namespace urbanmvs::map {

MapFrame LocalMapFrame(WorldUp up) {
  MapFrame f;
  if (up == WorldUp::kMinusY) {
    // (x, y, z) -> (x, z, -y): a proper rotation that puts the camera convention's down axis at -z.
    Eigen::Matrix3d R;
    R << 1, 0, 0, 0, 0, 1, 0, -1, 0;
    f.T_map_world.linear() = R;
  }
  return f;
}

MapFrame GeoreferencedMapFrame(const GeoPoint& origin, const Pose& T_enu_world) {
  MapFrame f;
  f.georeferenced = true;
  f.origin = origin;
  f.T_map_world = UtmGridFromEnu(origin) * T_enu_world;
  return f;
}

MapFrame GeoreferencedMapFrameFromImu(const GeoPoint& imu_position, double roll, double pitch,
                                      double yaw, const Pose& T_world_imu) {
  Pose T_enu_imu = Pose::Identity();
  T_enu_imu.linear() = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                        Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                        Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                           .toRotationMatrix();
  return GeoreferencedMapFrame(imu_position, T_enu_imu * T_world_imu.inverse());
}

}  // namespace urbanmvs::map
