#include "urbanmvs/io/colmap_model.h"

#include <cmath>
#include <filesystem>

#include <Eigen/Geometry>

#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::io {

namespace {

struct ModelInfo {
  const char* name;
  int num_params;
};

// COLMAP's camera models by id (src/colmap/sensor/models.h).
constexpr ModelInfo kModels[] = {{"SIMPLE_PINHOLE", 3},
                                 {"PINHOLE", 4},
                                 {"SIMPLE_RADIAL", 4},
                                 {"RADIAL", 5},
                                 {"OPENCV", 8},
                                 {"OPENCV_FISHEYE", 8},
                                 {"FULL_OPENCV", 12},
                                 {"FOV", 5},
                                 {"SIMPLE_RADIAL_FISHEYE", 4},
                                 {"RADIAL_FISHEYE", 5},
                                 {"THIN_PRISM_FISHEYE", 12}};

}  // namespace

size_t ColmapImage::NumObserved() const {
  size_t n = 0;
  for (int64_t id : point3d_ids) n += id != -1;
  return n;
}

const ColmapImage* ColmapModel::FindImage(const std::string& name) const {
  for (const auto& [id, image] : images) {
    if (image.name == name) return &image;
  }
  return nullptr;
}

int ColmapModelId(const std::string& model) {
  for (int i = 0; i < static_cast<int>(std::size(kModels)); ++i) {
    if (model == kModels[i].name) return i;
  }
  return -1;
}

int ColmapNumParams(const std::string& model) {
  const int id = ColmapModelId(model);
  return id < 0 ? -1 : kModels[id].num_params;
}

std::string ColmapModelName(int model_id) {
  if (model_id < 0 || model_id >= static_cast<int>(std::size(kModels))) return "";
  return kModels[model_id].name;
}

ColmapModel ReadColmapModel(const std::string& dir) {
  std::error_code ec;
  namespace fs = std::filesystem;
  if (!fs::is_directory(dir, ec)) throw InputError(dir, "missing folder (expected a COLMAP model)");
  if (fs::exists(internal::JoinPath(dir, "cameras.bin"), ec)) return ReadColmapModelBinary(dir);
  if (fs::exists(internal::JoinPath(dir, "cameras.txt"), ec)) return ReadColmapModelText(dir);
  throw InputError(dir, "no COLMAP model: neither cameras.bin nor cameras.txt");
}

PinholeCamera PinholeFromColmap(const ColmapCamera& c) {
  const std::string source = "COLMAP camera " + std::to_string(c.camera_id);
  const int expected = ColmapNumParams(c.model);
  if (expected < 0) throw InputError(source, "unknown camera model '" + c.model + "'");
  if (static_cast<int>(c.params.size()) != expected) {
    throw InputError(source,
                     StrCat(c.model, " needs ", expected, " parameters, has ", c.params.size()));
  }
  PinholeCamera camera;
  camera.width = static_cast<int>(c.width);
  camera.height = static_cast<int>(c.height);
  size_t first_distortion = 0;
  if (c.model == "SIMPLE_PINHOLE" || c.model == "SIMPLE_RADIAL" || c.model == "RADIAL") {
    camera.fx = camera.fy = c.params[0];
    camera.cx = c.params[1] - 0.5;
    camera.cy = c.params[2] - 0.5;
    first_distortion = 3;
  } else if (c.model == "PINHOLE" || c.model == "OPENCV" || c.model == "FULL_OPENCV") {
    camera.fx = c.params[0];
    camera.fy = c.params[1];
    camera.cx = c.params[2] - 0.5;
    camera.cy = c.params[3] - 0.5;
    first_distortion = 4;
  } else {
    throw InputError(source, "model " + c.model +
                                 " is not a pinhole camera; undistort the images first (colmap "
                                 "image_undistorter)");
  }
  for (size_t i = first_distortion; i < c.params.size(); ++i) {
    if (c.params[i] != 0) {
      throw InputError(source, StrCat("model ", c.model, " has non-zero distortion (parameter ", i,
                                      " = ", c.params[i],
                                      "); undistort the images first (colmap "
                                      "image_undistorter)"));
    }
  }
  std::string error;
  if (!camera.Check(&error)) throw InputError(source, error);
  return camera;
}

ColmapCamera ColmapFromPinhole(const PinholeCamera& camera, uint32_t camera_id) {
  ColmapCamera c;
  c.camera_id = camera_id;
  c.model = "PINHOLE";
  c.width = static_cast<uint64_t>(camera.width);
  c.height = static_cast<uint64_t>(camera.height);
  c.params = {camera.fx, camera.fy, camera.cx + 0.5, camera.cy + 0.5};
  return c;
}

Pose ColmapTWorldCamera(const ColmapImage& image) {
  const Eigen::Quaterniond q(image.qvec[0], image.qvec[1], image.qvec[2], image.qvec[3]);
  Pose T_camera_world = Pose::Identity();
  T_camera_world.linear() = q.normalized().toRotationMatrix();
  T_camera_world.translation() = image.tvec;
  return T_camera_world.inverse();
}

void SetColmapPose(const Pose& T_world_camera, ColmapImage* image) {
  const Pose T_camera_world = T_world_camera.inverse();
  Eigen::Quaterniond q(T_camera_world.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1;  // COLMAP's convention: w >= 0
  image->qvec = Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  image->tvec = T_camera_world.translation();
}

PointCloud ColmapPointCloud(const ColmapModel& model) {
  PointCloud cloud;
  cloud.points.reserve(model.points3d.size());
  cloud.colors.reserve(model.points3d.size());
  for (const auto& [id, p] : model.points3d) {
    cloud.points.push_back(p.xyz.cast<float>());
    cloud.colors.push_back(p.color);
  }
  return cloud;
}

}  // namespace urbanmvs::io
