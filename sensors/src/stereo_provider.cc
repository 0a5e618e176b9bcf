#include "urbanmvs/sensors/stereo_provider.h"

#include <cmath>
#include <stdexcept>

#include "provider_factories.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/options.h"
#include "urbanmvs/sensors/densify.h"
#include "urbanmvs/sensors/seed_only.h"

namespace urbanmvs::sensors {

bool StereoSeedOptions::Check(std::string* error) const {
  if (!stereo.Check(error)) return false;
  URBANMVS_CHECK_OPTION_GE(sample_step, 1);
  URBANMVS_CHECK_OPTION(window >= 1 && window % 2 == 1, window, "must be odd and >= 1");
  if (!fill.Check(error)) {
    if (error != nullptr) *error = "fill." + *error;
    return false;
  }
  if (!quality.Check(error)) {
    if (error != nullptr) *error = "quality." + *error;
    return false;
  }
  return true;
}

namespace {

// Normal of the plane through the 3D points of the 4 direct neighbours, or zero where they are
// missing or more than 5% away in depth (a depth edge).
Eigen::Vector3f GradientNormal(const ImageF& depth, const PinholeCamera& camera, int x, int y) {
  const int w = depth.width(), h = depth.height();
  if (x < 1 || y < 1 || x >= w - 1 || y >= h - 1) return Eigen::Vector3f::Zero();
  const float z = depth(x, y);
  const float zl = depth(x - 1, y), zr = depth(x + 1, y), zu = depth(x, y - 1),
              zd = depth(x, y + 1);
  for (float n : {zl, zr, zu, zd}) {
    if (!(n > 0) || std::abs(n - z) > 0.05f * z) return Eigen::Vector3f::Zero();
  }
  const Eigen::Vector3d dx = camera.Unproject(x + 1, y, zr) - camera.Unproject(x - 1, y, zl);
  const Eigen::Vector3d dy = camera.Unproject(x, y + 1, zd) - camera.Unproject(x, y - 1, zu);
  Eigen::Vector3d n = dx.cross(dy);
  if (!(n.norm() > 0)) return Eigen::Vector3f::Zero();
  n.normalize();
  const Eigen::Vector3d X = camera.Unproject(x, y, z);
  if (n.dot(X) > 0) n = -n;
  return n.cast<float>();
}

class StereoSeedProvider : public SeedProvider {
 public:
  explicit StereoSeedProvider(const StereoSeedOptions& options)
      : SeedProvider(options.quality), options_(options) {}

  std::string name() const override { return "stereo"; }
  bool NeedsRightCamera() const override { return true; }
  bool NeedsImages() const override { return true; }

  void Prepare(const Sequence& sequence) override {
    if (sequence.right_frames.size() != sequence.frames.size()) {
      throw InputError(sequence.source,
                       StrCat("the stereo seed provider needs one right frame per frame (",
                              sequence.right_frames.size(), " right, ", sequence.size(),
                              " left): read the dataset with load_right"));
    }
  }

  SparseDepth Samples(const Sequence& sequence, int frame) const override {
    if (static_cast<size_t>(frame) >= sequence.right_frames.size()) {
      throw InputError(sequence.source,
                       StrCat("no right frame for frame ", sequence.frames[frame].name));
    }
    const Frame& left = sequence.frames[frame];
    const StereoDepth stereo =
        ComputeStereoDepth(left, sequence.right_frames[frame], options_.stereo);
    SparseDepth samples;
    const int step = options_.sample_step;
    for (int y = 0; y < stereo.depth.height(); y += step) {
      for (int x = 0; x < stereo.depth.width(); x += step) {
        if (!(stereo.depth(x, y) > 0)) continue;
        DepthSample s;
        s.u = static_cast<float>(x);
        s.v = static_cast<float>(y);
        s.depth = stereo.depth(x, y);
        s.confidence = stereo.confidence(x, y);
        s.normal = GradientNormal(stereo.depth, left.camera, x, y);
        samples.push_back(s);
      }
    }
    return samples;
  }

  SeedMap Rasterize(const SparseDepth& samples, const Frame& frame) const override {
    return DensifySamples(samples, frame.camera, options_.window);
  }

  bool FallBackToSeeds() const override { return true; }

  // The matcher's depth as it is, holes filled by the nearest matched pixel.
  ImageF SeedOnlyDepth(const SparseDepth& samples, const Frame& frame) const override {
    ImageF depth(frame.camera.width, frame.camera.height, 1, 0.f);
    for (const DepthSample& s : samples) {
      const int x = static_cast<int>(std::floor(s.u + 0.5f));
      const int y = static_cast<int>(std::floor(s.v + 0.5f));
      if (depth.InBounds(x, y) && std::isfinite(s.depth) && s.depth > 0) depth(x, y) = s.depth;
    }
    return FillNearest(depth);
  }

  ImageF FallbackDepth(const SeedResult& result, const Frame& frame) const override {
    return EdgeAwareFill(result.map, result.samples, frame.image, frame.camera,
                         SeedOnlyDepth(result.samples, frame), options_.fill);
  }

 private:
  StereoSeedOptions options_;
};

}  // namespace

std::unique_ptr<SeedProvider> MakeStereoSeedProvider(const StereoSeedOptions& options) {
  if (std::string error; !options.Check(&error))
    throw std::invalid_argument("StereoSeedOptions: " + error);
  return std::make_unique<StereoSeedProvider>(options);
}

std::unique_ptr<SeedProvider> CreateStereoSeedProvider(const io::Config& config,
                                                       const std::string& section) {
  StereoSeedOptions options;
  config.Read(section, &options);
  return MakeStereoSeedProvider(options);
}

}  // namespace urbanmvs::sensors
