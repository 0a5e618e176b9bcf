// The CUDA backend against the CPU reference on the same inputs: host maps through the CUDA
// backend, device maps through RefineOnDevice (the PatchMatch hook's path, no host round trip), odd
// sizes, repeated calls (cached workspaces) and concurrent streams. Skipped, with the reason,
// without a GPU.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <exception>
#include <thread>
#include <vector>

#include "synthetic_scene.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/refine/graph_refiner.h"

#if defined(URBANMVS_HAVE_CUDA)
#include <cuda_runtime.h>
#endif

namespace urbanmvs::refine {
namespace {

using testing::LevelMapsOf;
using testing::MakeScene;
using testing::Scene;
using testing::SceneOptions;

#define REQUIRE_GPU()                                                \
  if (!gpu::BuiltWithCuda()) {                                       \
    GTEST_SKIP() << "built without CUDA";                            \
  }                                                                  \
  if (gpu::DeviceCount() == 0) {                                     \
    GTEST_SKIP() << "no CUDA device: " << gpu::DeviceDescription(0); \
  }

RefinerOptions Options(mvs::Backend backend) {
  RefinerOptions o;
  o.backend = backend;
  o.report_energy = true;
  return o;
}

struct Agreement {
  double max_rel_depth = 0, max_angle_deg = 0;
};

Agreement Compare(const Scene& cpu, const Scene& gpu) {
  Agreement a;
  for (size_t i = 0; i < cpu.depth.num_pixels(); ++i) {
    const float dc = cpu.depth.data()[i], dg = gpu.depth.data()[i];
    a.max_rel_depth = std::max(a.max_rel_depth, static_cast<double>(std::abs(dc - dg) / dc));
    a.max_angle_deg = std::max(
        a.max_angle_deg, testing::AngleDeg(cpu.normal.data() + 3 * i, gpu.normal.data() + 3 * i));
  }
  return a;
}

// Host maps on both backends. The only differences are floating-point contraction (FMA) and the
// last bit of expf on the device: measured on the CPU with FMA on vs off, 6e-5 relative depth and
// 0.04 degrees.
TEST(RefineCuda, HostMapsMatchTheCpu) {
  REQUIRE_GPU();
  std::printf("device: %s\n", gpu::DeviceDescription(0).c_str());
  for (const auto& size : {std::pair<int, int>{160, 120}, {333, 101}, {613, 185}}) {
    SceneOptions so;
    so.width = size.first;
    so.height = size.second;
    Scene cpu = MakeScene(so), gpu = cpu;
    GraphRefiner cpu_refiner(Options(mvs::Backend::kCpu)),
        gpu_refiner(Options(mvs::Backend::kCuda));
    mvs::LevelMaps cm = LevelMapsOf(cpu), gm = LevelMapsOf(gpu);
    const RefineReport rc = cpu_refiner.RefineWithReport(cm);
    const RefineReport rg = gpu_refiner.RefineWithReport(gm);
    const Agreement a = Compare(cpu, gpu);
    std::printf(
        "%dx%d: energy cpu %.7f -> %.7f, cuda %.7f -> %.7f; max relative depth difference %.2e, "
        "max normal difference %.3f deg\n",
        so.width, so.height, rc.initial_energy, rc.final_energy, rg.initial_energy, rg.final_energy,
        a.max_rel_depth, a.max_angle_deg);
    ASSERT_TRUE(rg.computed);
    EXPECT_EQ(rg.nodes, rc.nodes);
    EXPECT_NEAR(static_cast<double>(rg.edges), static_cast<double>(rc.edges), 1e-3 * rc.edges);
    EXPECT_NEAR(rg.initial_energy, rc.initial_energy, 1e-4 * rc.initial_energy);
    EXPECT_NEAR(rg.final_energy, rc.final_energy, 5e-3 * rc.final_energy);
    EXPECT_LT(a.max_rel_depth, 1e-3);
    EXPECT_LT(a.max_angle_deg, 0.5);
  }
}

#if defined(URBANMVS_HAVE_CUDA)

#define CUDA_OK(expr) ASSERT_EQ((expr), cudaSuccess) << #expr

// The scene's maps in the layout of mvs::DeviceLevelMaps, in device memory.
struct DeviceScene {
  int width = 0, height = 0;
  float* planes = nullptr;
  float* costs = nullptr;
  uint8_t* image = nullptr;
  size_t pitch = 0;

  void Upload(const Scene& s, cudaStream_t stream) {
    width = s.camera.width;
    height = s.camera.height;
    const size_t n = static_cast<size_t>(width) * height;
    std::vector<float> host(4 * n);
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) host[4 * i + c] = s.normal.data()[3 * i + c];
      host[4 * i + 3] = s.depth.data()[i];
    }
    if (planes == nullptr) {  // the first upload allocates; the scene's size never changes
      ASSERT_EQ(cudaMalloc(&planes, 4 * n * sizeof(float)), cudaSuccess);
      ASSERT_EQ(cudaMalloc(&costs, n * sizeof(float)), cudaSuccess);
      ASSERT_EQ(cudaMallocPitch(reinterpret_cast<void**>(&image), &pitch, width, height),
                cudaSuccess);
    }
    ASSERT_EQ(
        cudaMemcpyAsync(planes, host.data(), 4 * n * sizeof(float), cudaMemcpyHostToDevice, stream),
        cudaSuccess);
    ASSERT_EQ(
        cudaMemcpyAsync(costs, s.cost.data(), n * sizeof(float), cudaMemcpyHostToDevice, stream),
        cudaSuccess);
    ASSERT_EQ(cudaMemcpy2DAsync(image, pitch, s.image.data(), width, width, height,
                                cudaMemcpyHostToDevice, stream),
              cudaSuccess);
    ASSERT_EQ(cudaStreamSynchronize(stream), cudaSuccess);
  }

  mvs::DeviceLevelMaps Maps(const Scene& s, cudaStream_t stream) const {
    mvs::DeviceLevelMaps m;
    m.width = width;
    m.height = height;
    m.fx = static_cast<float>(s.camera.fx);
    m.fy = static_cast<float>(s.camera.fy);
    m.cx = static_cast<float>(s.camera.cx);
    m.cy = static_cast<float>(s.camera.cy);
    m.planes = planes;
    m.costs = costs;
    m.image = image;
    m.image_pitch = static_cast<int>(pitch);
    m.min_depth = 1.f;
    m.max_depth = 80.f;
    m.stream = stream;
    return m;
  }

  // Back into the scene's depth and normal maps.
  void Download(Scene* s, cudaStream_t stream) const {
    const size_t n = static_cast<size_t>(width) * height;
    std::vector<float> host(4 * n);
    ASSERT_EQ(
        cudaMemcpyAsync(host.data(), planes, 4 * n * sizeof(float), cudaMemcpyDeviceToHost, stream),
        cudaSuccess);
    ASSERT_EQ(cudaStreamSynchronize(stream), cudaSuccess);
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) s->normal.data()[3 * i + c] = host[4 * i + c];
      s->depth.data()[i] = host[4 * i + 3];
    }
  }

  ~DeviceScene() {
    cudaFree(planes);
    cudaFree(costs);
    cudaFree(image);
  }
};

TEST(RefineCuda, DeviceMapsMatchTheCpu) {
  REQUIRE_GPU();
  SceneOptions so;
  so.width = 409;  // a pitch larger than the width
  so.height = 123;
  Scene cpu = MakeScene(so), gpu = cpu;
  GraphRefiner cpu_refiner(Options(mvs::Backend::kCpu)), gpu_refiner(Options(mvs::Backend::kCuda));
  mvs::LevelMaps cm = LevelMapsOf(cpu);
  const RefineReport rc = cpu_refiner.RefineWithReport(cm);

  cudaStream_t stream;
  CUDA_OK(cudaStreamCreate(&stream));
  DeviceScene d;
  d.Upload(gpu, stream);
  RefineReport rg;
  // Three calls on fresh copies of the input: the cached workspace must give the same result each
  // time.
  for (int repeat = 0; repeat < 3; ++repeat) {
    Scene input = MakeScene(so);
    d.Upload(input, stream);
    ASSERT_TRUE(gpu_refiner.RefineOnDeviceWithReport(d.Maps(input, stream), &rg));
    d.Download(&gpu, stream);
    const Agreement a = Compare(cpu, gpu);
    std::printf(
        "device call %d: energy %.7f -> %.7f (cpu %.7f); max relative depth difference %.2e, max "
        "normal difference %.3f deg\n",
        repeat, rg.initial_energy, rg.final_energy, rc.final_energy, a.max_rel_depth,
        a.max_angle_deg);
    EXPECT_LT(a.max_rel_depth, 1e-3);
    EXPECT_LT(a.max_angle_deg, 0.5);
    EXPECT_NEAR(rg.final_energy, rc.final_energy, 5e-3 * rc.final_energy);
  }
  // Without a report the call stays asynchronous; the result is the same once the stream is done.
  RefinerOptions quiet = Options(mvs::Backend::kCuda);
  quiet.report_energy = false;
  GraphRefiner async_refiner(quiet);
  Scene input = MakeScene(so);
  d.Upload(input, stream);
  ASSERT_TRUE(async_refiner.RefineOnDevice(d.Maps(input, stream)));
  d.Download(&gpu, stream);
  EXPECT_LT(Compare(cpu, gpu).max_rel_depth, 1e-3);
  CUDA_OK(cudaStreamDestroy(stream));
}

// Several PatchMatch workers call the refiner at once, each on its own stream and level size.
TEST(RefineCuda, ConcurrentStreams) {
  REQUIRE_GPU();
  RefinerOptions quiet = Options(mvs::Backend::kCuda);
  quiet.report_energy = false;
  GraphRefiner shared(quiet);
  GraphRefiner cpu_refiner(Options(mvs::Backend::kCpu));
  const std::vector<std::pair<int, int>> sizes = {{320, 96}, {160, 48}, {320, 96}, {160, 48}};
  std::vector<Scene> cpu, gpu;
  for (const auto& s : sizes) {
    SceneOptions so;
    so.width = s.first;
    so.height = s.second;
    cpu.push_back(MakeScene(so));
    gpu.push_back(cpu.back());
    mvs::LevelMaps m = LevelMapsOf(cpu.back());
    cpu_refiner.Refine(m);
  }
  std::vector<std::thread> threads;
  std::vector<int> ok(sizes.size(), 0);
  for (size_t k = 0; k < sizes.size(); ++k) {
    threads.emplace_back([&, k] {
      cudaStream_t stream;
      if (cudaStreamCreateWithFlags(&stream, cudaStreamNonBlocking) != cudaSuccess) return;
      try {
        DeviceScene d;
        SceneOptions so;
        so.width = sizes[k].first;
        so.height = sizes[k].second;
        for (int repeat = 0; repeat < 4; ++repeat) {
          gpu[k] = MakeScene(so);  // each round refines the input again
          d.Upload(gpu[k], stream);
          shared.RefineOnDevice(d.Maps(gpu[k], stream));
          d.Download(&gpu[k], stream);
        }
        ok[k] = 1;
      } catch (const std::exception& e) {
        std::printf("thread %zu: %s\n", k, e.what());
      }
      cudaStreamDestroy(stream);
    });
  }
  for (auto& t : threads) t.join();
  for (size_t k = 0; k < sizes.size(); ++k) {
    ASSERT_EQ(ok[k], 1);
    const Agreement a = Compare(cpu[k], gpu[k]);
    EXPECT_LT(a.max_rel_depth, 1e-3) << k;
    EXPECT_LT(a.max_angle_deg, 0.5) << k;
  }
}

#endif  // URBANMVS_HAVE_CUDA

}  // namespace
}  // namespace urbanmvs::refine
