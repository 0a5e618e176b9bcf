// Internal: the cross-reference check shared by the COLMAP text and binary readers.
#pragma once

#include <string>

#include "urbanmvs/io/colmap_model.h"

namespace urbanmvs::io::internal {

// Throws InputError if an image refers to a missing camera or 3D point, or a track to a missing
// image or keypoint. The paths name the files the references were read from.
void CheckColmapReferences(const ColmapModel& model, const std::string& images_path,
                           const std::string& points_path);

// Throws InputError(path, ...) if an image's keypoint and 3D-point-id arrays differ in length.
void CheckColmapWritable(const ColmapModel& model, const std::string& path);

}  // namespace urbanmvs::io::internal
