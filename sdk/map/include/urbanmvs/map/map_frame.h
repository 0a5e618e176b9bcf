// The map frame: where the tiles live. x and y span the tiling plane (horizontal), z points up.
// A map is local (projector "Local": the world frame turned z-up) or georeferenced (projector
// "LocalCartesianUTM": x = UTM grid east and y = grid north, in metres from the origin, so that
// map + UTM(origin) = UTM coordinates; Autoware's map_projector_info.yaml names the origin).
#pragma once

#include "urbanmvs/core/pose.h"
#include "urbanmvs/map/geodesy.h"
#include "urbanmvs/map/tile_map_options.h"

namespace urbanmvs::map {

struct MapFrame {
  Pose T_map_world = Pose::Identity();  // world (the sequence's poses) -> map
  bool georeferenced = false;
  GeoPoint origin;  // WGS84 position of the map origin, when georeferenced
};

// A local map: the world rotated so that `up` becomes +z. kMinusY (camera convention) maps
// (x, y, z) to (x, z, -y): the car drives along map +y, the road is horizontal.
MapFrame LocalMapFrame(WorldUp up);

// A georeferenced map whose origin is `origin` and whose world is related to the ENU frame at the
// origin by T_enu_world.
MapFrame GeoreferencedMapFrame(const GeoPoint& origin, const Pose& T_enu_world);

// The same from an IMU/GNSS record (KITTI OXTS: position, and roll, pitch, yaw in radians with
// R_enu_imu = Rz(yaw) Ry(pitch) Rx(roll), yaw 0 = east) and the pose of that IMU in the world,
// T_world_imu (KITTI raw: frame.T_world_camera * calib.T_camk_imu(camera) of the frame recorded
// with that record). The map origin is the IMU's position.
MapFrame GeoreferencedMapFrameFromImu(const GeoPoint& imu_position, double roll, double pitch,
                                      double yaw, const Pose& T_world_imu);

}  // namespace urbanmvs::map
