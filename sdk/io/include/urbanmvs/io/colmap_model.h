// COLMAP sparse models (https://colmap.github.io/format.html): cameras, images (world-to-camera
// poses and keypoints) and 3D points, in the text (cameras.txt, images.txt, points3D.txt) or binary
// (*.bin) form. Values are kept exactly as stored (qvec is not renormalized), so a read-write round
// trip is lossless. COLMAP puts pixel centres at +0.5 (the top-left pixel's centre is (0.5, 0.5));
// UrbanMVS at integers.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "urbanmvs/core/camera.h"
#include "urbanmvs/core/point_cloud.h"
#include "urbanmvs/core/pose.h"

namespace urbanmvs::io {

struct ColmapCamera {
  uint32_t camera_id = 0;
  std::string model;  // "PINHOLE", "SIMPLE_RADIAL", ... (COLMAP's names)
  uint64_t width = 0;
  uint64_t height = 0;
  std::vector<double> params;  // as COLMAP orders them for the model
};

struct ColmapImage {
  uint32_t image_id = 0;
  Eigen::Vector4d qvec = Eigen::Vector4d(1, 0, 0, 0);  // w, x, y, z: rotation world -> camera
  Eigen::Vector3d tvec = Eigen::Vector3d::Zero();      // X_camera = R(qvec) X_world + tvec
  uint32_t camera_id = 0;
  std::string name;
  std::vector<Eigen::Vector2d> points2d;  // keypoints, COLMAP pixel coordinates
  std::vector<int64_t> point3d_ids;       // one per keypoint; -1 = not triangulated

  // Number of keypoints with a 3D point.
  size_t NumObserved() const;
};

struct ColmapTrackElement {
  uint32_t image_id = 0;
  uint32_t point2d_idx = 0;
};

struct ColmapPoint3D {
  uint64_t point3d_id = 0;
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();
  Color color = Color(0, 0, 0);
  double error = 0;  // mean reprojection error, pixels
  std::vector<ColmapTrackElement> track;
};

struct ColmapModel {
  std::map<uint32_t, ColmapCamera> cameras;
  std::map<uint32_t, ColmapImage> images;
  std::map<uint64_t, ColmapPoint3D> points3d;

  // The image of that name, or nullptr.
  const ColmapImage* FindImage(const std::string& name) const;
};

// Reads `dir`: the binary model if cameras.bin/images.bin/points3D.bin exist, else the text model.
// Throws InputError naming the file and the problem (missing file, bad count, NaN, truncated
// binary, unknown camera model, references to missing cameras/images/points).
ColmapModel ReadColmapModel(const std::string& dir);
ColmapModel ReadColmapModelText(const std::string& dir);
ColmapModel ReadColmapModelBinary(const std::string& dir);
// Write the three files into an existing folder, each atomically; ids in increasing order.
void WriteColmapModelText(const std::string& dir, const ColmapModel& model);
void WriteColmapModelBinary(const std::string& dir, const ColmapModel& model);

// COLMAP's numeric model id and parameter count of a model name; -1 for an unknown name.
int ColmapModelId(const std::string& model);
int ColmapNumParams(const std::string& model);
std::string ColmapModelName(int model_id);  // "" for an unknown id

// Our pinhole camera of a COLMAP camera: PINHOLE, SIMPLE_PINHOLE, or SIMPLE_RADIAL / RADIAL /
// OPENCV / FULL_OPENCV with all distortion coefficients zero; cx, cy are shifted by -0.5
// (pixel-centre convention). Throws InputError("COLMAP camera <id>", ...) for other models or
// non-zero distortion.
PinholeCamera PinholeFromColmap(const ColmapCamera& camera);
// A PINHOLE camera with cx, cy shifted by +0.5.
ColmapCamera ColmapFromPinhole(const PinholeCamera& camera, uint32_t camera_id);

// Camera-to-world pose of an image (COLMAP stores world-to-camera; qvec is normalized here).
Pose ColmapTWorldCamera(const ColmapImage& image);
// Sets qvec/tvec from a camera-to-world pose.
void SetColmapPose(const Pose& T_world_camera, ColmapImage* image);

// The 3D points as a coloured point cloud (world frame of the model).
PointCloud ColmapPointCloud(const ColmapModel& model);

}  // namespace urbanmvs::io
