// The CUDA backend against the CPU reference: with the same counter-based random numbers both
// backends run the same per-pixel code. With exact arithmetic at least 99% of the pixels of a small
// street agree within 0.5% depth; the default (fast) kernels must give the same quality against
// ground truth. Skipped without a GPU.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "urbanmvs/core/timer.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace urbanmvs {
namespace {

struct Agreement {
  double within = 0;  // fraction of pixels (valid in either) within the tolerance
  double valid = 0;
};

Agreement Compare(const ImageF& a, const ImageF& b, double tolerance) {
  size_t n = 0, ok = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const float x = a.data()[i], y = b.data()[i];
    if (!(x > 0) && !(y > 0)) continue;
    ++n;
    if (x > 0 && y > 0 && std::abs(x - y) <= tolerance * std::max(x, y)) ++ok;
  }
  return {n ? double(ok) / n : 0.0, double(n) / a.size()};
}

class PatchMatchCuda : public ::testing::TestWithParam<int> {};

TEST_P(PatchMatchCuda, AgreesWithTheCpuReference) {
  if (gpu::DeviceCount() == 0) GTEST_SKIP() << "no CUDA device: " << gpu::DeviceDescription(0);
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 5;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  mvs::PatchMatchOptions o;
  o.min_depth = 1.0;
  o.max_depth = 80.0;
  o.num_scales = GetParam();
  o.cuda_exact_arithmetic = true;
  std::vector<DepthNormalMaps> results[2];
  for (int b = 0; b < 2; ++b) {
    o.backend = b == 0 ? mvs::Backend::kCpu : mvs::Backend::kCuda;
    Timer t;
    mvs::PatchMatch pm(o);
    results[b] = pm.Run(street.sequence);
    std::printf("%s: %.2f s\n", mvs::ToString(o.backend), t.Seconds());
  }
  double worst = 1.0;
  for (int f = 0; f < so.num_frames; ++f) {
    const Agreement a = Compare(results[0][f].depth, results[1][f].depth, 0.005);
    std::printf("frame %d: %.2f%% of pixels within 0.5%% (%.1f%% have depth)\n", f, 100 * a.within,
                100 * a.valid);
    worst = std::min(worst, a.within);
  }
  EXPECT_GE(worst, 0.99);
}

INSTANTIATE_TEST_SUITE_P(Scales, PatchMatchCuda, ::testing::Values(1, 3));

double MeanAbsRel(const std::vector<DepthNormalMaps>& maps, const sim::SyntheticStreet& street) {
  double sum = 0;
  size_t n = 0;
  for (size_t f = 0; f < maps.size(); ++f) {
    for (size_t i = 0; i < maps[f].depth.size(); ++i) {
      const float g = street.depth[f].data()[i], p = maps[f].depth.data()[i];
      if (!(g > 0)) continue;
      sum += p > 0 ? std::min(1.0, double(std::abs(p - g) / g)) : 1.0;
      ++n;
    }
  }
  return sum / n;
}

// The default kernels (texture interpolation, fused multiply-add) are not bit-identical, but they
// must be as accurate as the CPU reference.
TEST(PatchMatchCudaFast, SameQualityAsTheCpuReference) {
  if (gpu::DeviceCount() == 0) GTEST_SKIP() << "no CUDA device: " << gpu::DeviceDescription(0);
  sim::SyntheticStreetOptions so;
  so.width = 320;
  so.height = 96;
  so.num_frames = 5;
  so.render_lidar = false;
  so.render_right = false;
  so.color = false;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  mvs::PatchMatchOptions o;
  o.min_depth = 1.0;
  o.max_depth = 80.0;
  double error[2];
  for (int b = 0; b < 2; ++b) {
    o.backend = b == 0 ? mvs::Backend::kCpu : mvs::Backend::kCuda;
    mvs::PatchMatch pm(o);
    error[b] = MeanAbsRel(pm.Run(street.sequence), street);
  }
  std::printf("mean relative error against ground truth: cpu %.4f, cuda %.4f\n", error[0],
              error[1]);
  EXPECT_LE(error[1], 1.1 * error[0] + 0.005);
}

}  // namespace
}  // namespace urbanmvs
