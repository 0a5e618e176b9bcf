// Depth, normal and other float maps on disk:
//  - COLMAP dense arrays (stereo/depth_maps/*.bin, normal_maps/*.bin): a text header "W&H&C&"
//  followed by
//    W*H*C float32 little-endian values stored channel-planar, as COLMAP's Mat<float> keeps them
//    (value (x, y, c) at [c * W * H + y * W + x]). Ours are returned channel-interleaved.
//  - 16-bit depth PNGs in the KITTI convention: value = round(depth * 256), 0 = no depth; the range
//  is
//    (0, 255.996] m in steps of 1/256 m.
//  - PFM (Pf = 1 channel, PF = 3 channels), rows stored bottom-to-top, either byte order.
// Readers throw InputError naming the file and the problem; writers replace the file atomically.
#pragma once

#include <string>

#include "urbanmvs/core/image.h"

namespace urbanmvs::io {

// Any channel count. Throws on a malformed header, a size that does not match it, or a non-finite
// value.
ImageF ReadColmapArray(const std::string& path);
void WriteColmapArray(const std::string& path, const ImageF& array);
// The same, checking that the map has 1 (depth) or 3 (normal) channels.
ImageF ReadColmapDepthMap(const std::string& path);
ImageF ReadColmapNormalMap(const std::string& path);

// Depth in metres from a 1-channel 16-bit PNG (0 stays 0 = invalid).
ImageF ReadDepthPng(const std::string& path);
// Writes depth * 256 rounded; depths that are not finite, <= 0 or above 65535/256 m are written as
// 0 (invalid); positive depths below 1/512 m become 1 so that they stay valid.
void WriteDepthPng(const std::string& path, const ImageF& depth);

// 1 or 3 channels; values are kept as stored (PFM may hold inf/NaN as "unknown").
ImageF ReadPfm(const std::string& path);
void WritePfm(const std::string& path, const ImageF& image);

}  // namespace urbanmvs::io
