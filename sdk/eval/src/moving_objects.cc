#include "urbanmvs/eval/moving_objects.h"

#include <algorithm>
#include <cmath>

#include "urbanmvs/core/error.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/eval/lidar_ground_truth.h"

namespace urbanmvs::eval {

bool MovingObjectOptions::Check(std::string* error) const {
  URBANMVS_CHECK_OPTION_GE(frame_offset, 1);
  URBANMVS_CHECK_OPTION(window >= 1 && window % 2 == 1 && window <= 99, window,
                        "must be odd and in [1, 99]");
  URBANMVS_CHECK_OPTION(std::isfinite(agree_relative) && agree_relative > 0.0, agree_relative,
                        "must be finite and > 0");
  URBANMVS_CHECK_OPTION(std::isfinite(through_relative) && through_relative > agree_relative,
                        through_relative, "must be finite and > agree_relative");
  return true;
}

ImageU8 MovingObjectMask(const Sequence& sequence, int frame, const ImageF& gt,
                         const MovingObjectOptions& options) {
  if (std::string error; !options.Check(&error)) throw InputError("MovingObjectOptions", error);
  if (!sequence.HasScans()) throw InputError(sequence.source, "no LiDAR scans");
  const Frame& f = sequence.frames.at(frame);
  const int w = gt.width(), h = gt.height();
  // Per pixel: 1 = a neighbour sees the point again, 2 = a neighbour sees through it (and none
  // sees it again).
  ImageU8 seen(w, h, 1, 0);
  const int r =
      std::max(0, static_cast<int>(std::lround(options.window * f.camera.fx / 721.0)) / 2);
  const int n = static_cast<int>(sequence.frames.size());
  for (int j : {frame - options.frame_offset, frame + options.frame_offset}) {
    if (j < 0 || j >= n) continue;
    const Pose T =
        f.T_world_camera.inverse() * sequence.frames[j].T_world_camera * sequence.T_camera_lidar;
    const ImageF other = ProjectLidarDepth(sequence.scans[j], T, f.camera);
    for (int y = 0; y < h; ++y) {
      for (int x = 0; x < w; ++x) {
        const float z = gt(x, y);
        if (!(z > 0.f) || seen(x, y) == 1) continue;
        bool agree = false, through = false;
        for (int v = std::max(0, y - r); v <= std::min(h - 1, y + r) && !agree; ++v) {
          for (int u = std::max(0, x - r); u <= std::min(w - 1, x + r); ++u) {
            const float d = other(u, v);
            if (!(d > 0.f)) continue;
            if (std::abs(d - z) <= options.agree_relative * z) {
              agree = true;
              break;
            }
            if (d > (1.0 + options.through_relative) * z) through = true;
          }
        }
        if (agree) {
          seen(x, y) = 1;
        } else if (through) {
          seen(x, y) = 2;
        }
      }
    }
  }
  ImageU8 moving(w, h, 1, 0);
  for (size_t i = 0; i < moving.size(); ++i) moving.data()[i] = seen.data()[i] == 2;
  return moving;
}

}  // namespace urbanmvs::eval
