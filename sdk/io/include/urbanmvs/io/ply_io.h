// PLY point clouds (http://paulbourke.net/dataformats/ply/). Written as binary little-endian with a
// "vertex" element of float x y z, float nx ny nz (if the cloud has normals) and uchar red green
// blue (if it has colours). Read from ASCII or binary little-endian files: x y z of any numeric
// type, the normals and colours when all three of their properties exist (float colours are taken
// as 0..1 and scaled to 0..255), other properties and elements skipped.
#pragma once

#include <string>

#include "urbanmvs/core/point_cloud.h"

namespace urbanmvs::io {

// Throws InputError if the cloud's arrays differ in size or the file cannot be written.
void WritePly(const std::string& path, const PointCloud& cloud);

// Throws InputError on a malformed header, a missing vertex element or x/y/z property, big-endian
// data, truncated data or a non-finite coordinate.
PointCloud ReadPly(const std::string& path);

}  // namespace urbanmvs::io
