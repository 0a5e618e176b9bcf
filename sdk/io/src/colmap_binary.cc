// COLMAP's binary model (little-endian): cameras.bin, images.bin, points3D.bin as written by
// Reconstruction::Write*Binary. Counts are checked against the bytes left before anything is
// allocated, so a corrupt count fails with a message instead of a huge allocation.
#include <cmath>
#include <cstring>

#include "colmap_internal.h"
#include "file_util.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/io/colmap_model.h"

static_assert(__BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__,
              "COLMAP binary models are little-endian; add byte swapping for this host");

namespace urbanmvs::io {

namespace {

using internal::JoinPath;

class Reader {
 public:
  explicit Reader(const std::string& path) : path_(path), bytes_(internal::ReadFileBytes(path)) {}

  template <typename T>
  T Read(const char* what) {
    Need(sizeof(T), what);
    T value;
    std::memcpy(&value, bytes_.data() + offset_, sizeof(T));
    offset_ += sizeof(T);
    return value;
  }
  double ReadFinite(const char* what) {
    const double v = Read<double>(what);
    if (!std::isfinite(v)) {
      throw InputError(path_, StrCat(what, " at byte ", offset_ - 8, " is not finite"));
    }
    return v;
  }
  std::string ReadString(const char* what) {
    const size_t end = bytes_.find('\0', offset_);
    if (end == std::string::npos) {
      throw InputError(path_,
                       StrCat("truncated: no end of the ", what, " starting at byte ", offset_));
    }
    std::string s = bytes_.substr(offset_, end - offset_);
    offset_ = end + 1;
    return s;
  }
  // A count of items of at least `min_item_bytes` each, checked against the bytes left.
  uint64_t ReadCount(size_t min_item_bytes, const char* what) {
    const uint64_t n = Read<uint64_t>(what);
    if (min_item_bytes > 0 && n > (bytes_.size() - offset_) / min_item_bytes) {
      throw InputError(path_, StrCat("truncated or corrupt: ", what, " is ", n, " but only ",
                                     bytes_.size() - offset_, " bytes follow"));
    }
    return n;
  }
  void ExpectEnd() const {
    if (offset_ != bytes_.size()) {
      throw InputError(path_,
                       StrCat(bytes_.size() - offset_, " unexpected bytes after the last entry"));
    }
  }
  const std::string& path() const { return path_; }

 private:
  void Need(size_t n, const char* what) const {
    if (bytes_.size() - offset_ < n) {
      throw InputError(path_, StrCat("truncated: ", what, " at byte ", offset_, " needs ", n,
                                     " bytes, ", bytes_.size() - offset_, " left"));
    }
  }

  std::string path_;
  std::string bytes_;
  size_t offset_ = 0;
};

class Writer {
 public:
  template <typename T>
  void Write(const T& value) {
    bytes_.append(reinterpret_cast<const char*>(&value), sizeof(T));
  }
  void WriteString(const std::string& s) { bytes_.append(s.c_str(), s.size() + 1); }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

void ReadCameras(const std::string& path, ColmapModel* model) {
  Reader r(path);
  const uint64_t n = r.ReadCount(24, "the number of cameras");
  for (uint64_t i = 0; i < n; ++i) {
    ColmapCamera c;
    c.camera_id = r.Read<uint32_t>("camera id");
    const int32_t model_id = r.Read<int32_t>("camera model");
    c.model = ColmapModelName(model_id);
    if (c.model.empty()) {
      throw InputError(path,
                       StrCat("camera ", c.camera_id, ": unknown camera model id ", model_id));
    }
    c.width = r.Read<uint64_t>("width");
    c.height = r.Read<uint64_t>("height");
    if (c.width == 0 || c.height == 0 || c.width > (1u << 20) || c.height > (1u << 20)) {
      throw InputError(path,
                       StrCat("camera ", c.camera_id, ": image size ", c.width, "x", c.height));
    }
    const int num_params = ColmapNumParams(c.model);
    for (int k = 0; k < num_params; ++k) c.params.push_back(r.ReadFinite("camera parameter"));
    if (!model->cameras.emplace(c.camera_id, c).second) {
      throw InputError(path, StrCat("camera ", c.camera_id, " appears twice"));
    }
  }
  r.ExpectEnd();
}

void ReadImages(const std::string& path, ColmapModel* model) {
  Reader r(path);
  const uint64_t n = r.ReadCount(73, "the number of images");
  for (uint64_t i = 0; i < n; ++i) {
    ColmapImage image;
    image.image_id = r.Read<uint32_t>("image id");
    for (int k = 0; k < 4; ++k) image.qvec[k] = r.ReadFinite("qvec");
    for (int k = 0; k < 3; ++k) image.tvec[k] = r.ReadFinite("tvec");
    if (image.qvec.norm() < 1e-6) {
      throw InputError(path, StrCat("image ", image.image_id, ": quaternion of zero length"));
    }
    image.camera_id = r.Read<uint32_t>("camera id");
    image.name = r.ReadString("image name");
    const uint64_t num_points = r.ReadCount(24, "the number of keypoints");
    image.points2d.resize(num_points);
    image.point3d_ids.resize(num_points);
    for (uint64_t k = 0; k < num_points; ++k) {
      const double x = r.ReadFinite("keypoint x");
      const double y = r.ReadFinite("keypoint y");
      image.points2d[k] = Eigen::Vector2d(x, y);
      image.point3d_ids[k] = r.Read<int64_t>("keypoint's 3D point id");
      if (image.point3d_ids[k] < -1) {
        throw InputError(path, StrCat("image ", image.image_id, ": keypoint ", k,
                                      " has 3D point id ", image.point3d_ids[k]));
      }
    }
    const uint32_t id = image.image_id;
    if (!model->images.emplace(id, std::move(image)).second) {
      throw InputError(path, StrCat("image ", id, " appears twice"));
    }
  }
  r.ExpectEnd();
}

void ReadPoints(const std::string& path, ColmapModel* model) {
  Reader r(path);
  const uint64_t n = r.ReadCount(51, "the number of points");
  for (uint64_t i = 0; i < n; ++i) {
    ColmapPoint3D p;
    p.point3d_id = r.Read<uint64_t>("point id");
    for (int k = 0; k < 3; ++k) p.xyz[k] = r.ReadFinite("point coordinate");
    for (int k = 0; k < 3; ++k) p.color[k] = r.Read<uint8_t>("point colour");
    p.error = r.ReadFinite("point error");
    const uint64_t track_length = r.ReadCount(8, "the track length");
    p.track.resize(track_length);
    for (uint64_t k = 0; k < track_length; ++k) {
      p.track[k].image_id = r.Read<uint32_t>("track image id");
      p.track[k].point2d_idx = r.Read<uint32_t>("track keypoint index");
    }
    const uint64_t id = p.point3d_id;
    if (!model->points3d.emplace(id, std::move(p)).second) {
      throw InputError(path, StrCat("point ", id, " appears twice"));
    }
  }
  r.ExpectEnd();
}

}  // namespace

ColmapModel ReadColmapModelBinary(const std::string& dir) {
  ColmapModel model;
  const std::string images_path = JoinPath(dir, "images.bin");
  const std::string points_path = JoinPath(dir, "points3D.bin");
  ReadCameras(JoinPath(dir, "cameras.bin"), &model);
  ReadImages(images_path, &model);
  ReadPoints(points_path, &model);
  internal::CheckColmapReferences(model, images_path, points_path);
  return model;
}

void WriteColmapModelBinary(const std::string& dir, const ColmapModel& model) {
  internal::CheckColmapWritable(model, JoinPath(dir, "images.bin"));
  Writer cameras;
  cameras.Write<uint64_t>(model.cameras.size());
  for (const auto& [id, c] : model.cameras) {
    const int model_id = ColmapModelId(c.model);
    if (model_id < 0 || static_cast<int>(c.params.size()) != ColmapNumParams(c.model)) {
      throw InputError(JoinPath(dir, "cameras.bin"),
                       StrCat("camera ", id, ": model '", c.model, "' with ", c.params.size(),
                              " parameters cannot be written"));
    }
    cameras.Write<uint32_t>(id);
    cameras.Write<int32_t>(model_id);
    cameras.Write<uint64_t>(c.width);
    cameras.Write<uint64_t>(c.height);
    for (double p : c.params) cameras.Write(p);
  }
  Writer images;
  images.Write<uint64_t>(model.images.size());
  for (const auto& [id, image] : model.images) {
    images.Write<uint32_t>(id);
    for (int k = 0; k < 4; ++k) images.Write(image.qvec[k]);
    for (int k = 0; k < 3; ++k) images.Write(image.tvec[k]);
    images.Write<uint32_t>(image.camera_id);
    images.WriteString(image.name);
    images.Write<uint64_t>(image.points2d.size());
    for (size_t k = 0; k < image.points2d.size(); ++k) {
      images.Write(image.points2d[k].x());
      images.Write(image.points2d[k].y());
      images.Write<int64_t>(image.point3d_ids[k]);
    }
  }
  Writer points;
  points.Write<uint64_t>(model.points3d.size());
  for (const auto& [id, p] : model.points3d) {
    points.Write<uint64_t>(id);
    for (int k = 0; k < 3; ++k) points.Write(p.xyz[k]);
    for (int k = 0; k < 3; ++k) points.Write<uint8_t>(p.color[k]);
    points.Write(p.error);
    points.Write<uint64_t>(p.track.size());
    for (const ColmapTrackElement& e : p.track) {
      points.Write<uint32_t>(e.image_id);
      points.Write<uint32_t>(e.point2d_idx);
    }
  }
  internal::WriteFileAtomically(JoinPath(dir, "cameras.bin"), cameras.bytes());
  internal::WriteFileAtomically(JoinPath(dir, "images.bin"), images.bytes());
  internal::WriteFileAtomically(JoinPath(dir, "points3D.bin"), points.bytes());
}

}  // namespace urbanmvs::io
