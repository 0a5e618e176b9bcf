#include "urbanmvs/io/dataset_frames.h"

#include <utility>

#include "file_util.h"
#include "kitti_common.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"  // StrCat

namespace urbanmvs::io {
namespace {

// Where the images of `camera` lie: KITTI odometry image_<k>/, a raw drive image_0<k>/data/.
std::string ImageDir(const std::string& path, DatasetFormat format, int camera) {
  const std::string k = std::to_string(camera);
  return format == DatasetFormat::kKittiRaw ? internal::JoinPath(path, "image_0" + k + "/data")
                                            : internal::JoinPath(path, "image_" + k);
}

}  // namespace

DatasetFrameSource::DatasetFrameSource(std::string path, const DatasetOptions& options)
    : path_(std::move(path)), options_(options) {
  DatasetOptions o = options_;
  o.load_images = o.load_scans = false;
  o.mask_dir.clear();  // read with each image
  info_ = ReadDataset(path_, o);
  if (info_.frames.empty()) throw InputError(path_, "no frames in the requested range");
  const DatasetFormat format =
      options_.format == DatasetFormat::kAuto ? DetectDatasetFormat(path_) : options_.format;
  image_dir_ = ImageDir(path_, format, options_.camera);
  right_dir_ = ImageDir(path_, format, options_.camera + 1);
}

Frame DatasetFrameSource::LoadFrom(const Frame& info, const std::string& image_dir,
                                   bool with_mask) const {
  Frame frame = info;
  const std::string file = internal::JoinPath(image_dir, info.name);
  int width = 0, height = 0;
  internal::LoadImageInto(file, true, options_.grey, &frame, &width, &height);
  // The file may have changed since the cameras were read from it.
  if (width != info.camera.width || height != info.camera.height) {
    throw InputError(file, StrCat("is ", width, "x", height, ", but the recording's camera is ",
                                  info.camera.width, "x", info.camera.height));
  }
  if (with_mask && !options_.mask_dir.empty())
    frame.mask = internal::LoadMaskFor(options_.mask_dir, info.name, width, height);
  return frame;
}

Frame DatasetFrameSource::Load(int i) const {
  return LoadFrom(info_.frames.at(i), image_dir_, true);
}

Frame DatasetFrameSource::LoadRight(int i) const {
  if (!info_.HasRight()) return FrameSource::LoadRight(i);
  return LoadFrom(info_.right_frames.at(i), right_dir_, false);
}

}  // namespace urbanmvs::io
