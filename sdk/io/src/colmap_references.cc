#include "colmap_internal.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"

namespace urbanmvs::io::internal {

void CheckColmapReferences(const ColmapModel& model, const std::string& images_path,
                           const std::string& points_path) {
  for (const auto& [id, image] : model.images) {
    if (!model.cameras.count(image.camera_id)) {
      throw InputError(images_path, StrCat("image ", id, " (", image.name, ") refers to camera ",
                                           image.camera_id, ", which the model does not have"));
    }
    for (size_t k = 0; k < image.point3d_ids.size(); ++k) {
      const int64_t p = image.point3d_ids[k];
      if (p != -1 && (p < 0 || !model.points3d.count(static_cast<uint64_t>(p)))) {
        throw InputError(images_path,
                         StrCat("image ", id, " (", image.name, "): keypoint ", k,
                                " refers to 3D point ", p, ", which the model does not have"));
      }
    }
  }
  for (const auto& [id, point] : model.points3d) {
    for (const ColmapTrackElement& e : point.track) {
      const auto it = model.images.find(e.image_id);
      if (it == model.images.end()) {
        throw InputError(points_path, StrCat("point ", id, ": track refers to image ", e.image_id,
                                             ", which the model does not have"));
      }
      if (e.point2d_idx >= it->second.points2d.size()) {
        throw InputError(points_path, StrCat("point ", id, ": track refers to keypoint ",
                                             e.point2d_idx, " of image ", e.image_id,
                                             ", which has ", it->second.points2d.size()));
      }
    }
  }
}

void CheckColmapWritable(const ColmapModel& model, const std::string& path) {
  for (const auto& [id, image] : model.images) {
    if (image.points2d.size() != image.point3d_ids.size()) {
      throw InputError(path, StrCat("image ", id, " has ", image.points2d.size(), " keypoints but ",
                                    image.point3d_ids.size(), " 3D point ids"));
    }
  }
}

}  // namespace urbanmvs::io::internal
