#include "urbanmvs/eval/depth_preview.h"

#include "urbanmvs/eval/depth_colormap.h"
#include "urbanmvs/io/image_io.h"

namespace urbanmvs::eval {

void WriteDepthPreview(const std::string& path, const ImageF& depth, double min_depth,
                       double max_depth) {
  io::WritePng(path, ColorizeDepth(depth, min_depth, max_depth));
}

void WriteErrorPreview(const std::string& path, const ImageF& pred, const ImageF& gt,
                       double max_error) {
  io::WritePng(path, ColorizeRelativeError(pred, gt, max_error));
}

}  // namespace urbanmvs::eval
