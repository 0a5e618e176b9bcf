// The refiner's time per frame at every scale of the PatchMatch pyramid (default 1226x370 and the
// two coarser levels), on the CPU or the GPU, on the synthetic street: ground-truth depth with
// per-pixel noise (confidence from the noise level) and 10 % outliers. Prints a table (level, size,
// edges, median and minimum time, throughput, input/refined abs rel and energy) and writes JSON.
//
//   refine_benchmark [--backend cpu|cuda] [--width 1226] [--height 370] [--levels 3] [--reps 20]
//                    [--iterations N] [--threads N] [--convergence] [--config FILE] [--json OUT]
//
// CUDA timing: the maps stay on the device (the PatchMatch hook's path, RefineOnDevice) and each
// repetition refines a fresh device copy of the input; the time of all levels back to back is
// measured with CUDA events on one stream, after a warm-up call per level (which fills the
// refiner's workspace cache).
// --convergence also prints the energy after 10 .. 1200 iterations at each level (CPU reference).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "args.h"
#include "benchmark_main.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/gpu/device.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/file_io.h"
#include "urbanmvs/refine/graph_refiner.h"
#include "urbanmvs/sim/synthetic_street.h"

#if defined(URBANMVS_HAVE_CUDA)
#include <cuda_runtime.h>
#endif

using namespace urbanmvs;

namespace {

struct Level {
  PinholeCamera camera;
  ImageU8 grey;
  ImageF gt, depth, normal, cost;  // input maps
};

// The street rendered at width x height, with the refiner input of the tests
// (refine_street_test.cc).
Level MakeLevel(int width, int height, uint32_t seed) {
  sim::SyntheticStreetOptions so;
  so.width = width;
  so.height = height;
  so.num_frames = 1;
  so.supersampling = 1;
  so.render_right = false;
  so.render_lidar = false;
  so.keypoints_per_frame = 0;
  const sim::SyntheticStreet street = sim::GenerateStreet(so);
  Level l;
  l.camera = street.sequence.frames[0].camera;
  l.grey = ToGrey(street.sequence.frames[0].image);
  l.gt = street.depth[0];
  l.depth = ImageF(width, height);
  l.normal = ImageF(width, height, 3);
  l.cost = ImageF(width, height);
  std::mt19937 rng(seed);
  std::normal_distribution<float> gauss;
  std::uniform_real_distribution<float> uniform(0.f, 1.f);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (!(l.gt(x, y) > 0.f)) {  // sky: no estimate
        l.normal(x, y, 2) = -1.f;
        l.cost(x, y) = 2.f;
        continue;
      }
      float n[3] = {street.normal[0](x, y, 0), street.normal[0](x, y, 1),
                    street.normal[0](x, y, 2)};
      if (uniform(rng) < 0.1f) {
        l.depth(x, y) = 2.f + 58.f * uniform(rng);
        l.cost(x, y) = 0.8f + 0.2f * uniform(rng);
        n[0] = gauss(rng);
        n[1] = gauss(rng);
        n[2] = -std::abs(gauss(rng)) - 0.3f;
      } else {
        const float level = 0.005f + 0.045f * uniform(rng);
        l.depth(x, y) = l.gt(x, y) * (1.f + level * gauss(rng));
        l.cost(x, y) = 10.f * level;
        for (float& c : n) c += 0.05f * gauss(rng);
      }
      const float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      for (int c = 0; c < 3; ++c) l.normal(x, y, c) = n[c] / len;
    }
  }
  return l;
}

double AbsRel(const ImageF& depth, const ImageF& gt) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < gt.num_pixels(); ++i) {
    if (!(gt.data()[i] > 0.f)) continue;
    sum += std::abs(depth.data()[i] - gt.data()[i]) / gt.data()[i];
    ++n;
  }
  return sum / std::max(1, n);
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

mvs::LevelMaps HostMaps(Level& l, ImageF* depth, ImageF* normal, int index) {
  mvs::LevelMaps m;
  m.level = index;
  m.camera = l.camera;
  m.image = &l.grey;
  m.depth = depth;
  m.normal = normal;
  m.cost = &l.cost;
  m.min_depth = 1.f;
  m.max_depth = 80.f;
  return m;
}

struct LevelResult {
  int width = 0, height = 0;
  int64_t edges = 0;
  double median_ms = 0, min_ms = 0;
  double abs_rel_in = 0, abs_rel_out = 0, energy_in = 0, energy_out = 0;
  std::vector<std::pair<int, double>> convergence;  // iterations, energy
};

#if defined(URBANMVS_HAVE_CUDA)
void Cuda(cudaError_t e, const char* what) {
  if (e != cudaSuccess) throw std::runtime_error(std::string(what) + ": " + cudaGetErrorString(e));
}

// A level's input in the hook's device layout, plus a pristine copy to reset from.
struct DeviceLevel {
  float* planes = nullptr;
  float* input = nullptr;
  float* costs = nullptr;
  uint8_t* image = nullptr;
  size_t pitch = 0, n = 0;

  DeviceLevel(const Level& l, cudaStream_t stream) {
    n = l.gt.num_pixels();
    std::vector<float> host(4 * n);
    for (size_t i = 0; i < n; ++i) {
      for (int c = 0; c < 3; ++c) host[4 * i + c] = l.normal.data()[3 * i + c];
      host[4 * i + 3] = l.depth.data()[i];
    }
    Cuda(cudaMalloc(&planes, 4 * n * sizeof(float)), "cudaMalloc");
    Cuda(cudaMalloc(&input, 4 * n * sizeof(float)), "cudaMalloc");
    Cuda(cudaMalloc(&costs, n * sizeof(float)), "cudaMalloc");
    Cuda(cudaMallocPitch(reinterpret_cast<void**>(&image), &pitch, l.camera.width, l.camera.height),
         "cudaMallocPitch");
    Cuda(cudaMemcpyAsync(input, host.data(), 4 * n * sizeof(float), cudaMemcpyHostToDevice, stream),
         "upload");
    Cuda(cudaMemcpyAsync(costs, l.cost.data(), n * sizeof(float), cudaMemcpyHostToDevice, stream),
         "upload");
    Cuda(cudaMemcpy2DAsync(image, pitch, l.grey.data(), l.camera.width, l.camera.width,
                           l.camera.height, cudaMemcpyHostToDevice, stream),
         "upload");
    Reset(stream);
  }
  ~DeviceLevel() {
    cudaFree(planes);
    cudaFree(input);
    cudaFree(costs);
    cudaFree(image);
  }
  void Reset(cudaStream_t stream) {
    Cuda(cudaMemcpyAsync(planes, input, 4 * n * sizeof(float), cudaMemcpyDeviceToDevice, stream),
         "reset");
  }
  mvs::DeviceLevelMaps Maps(const Level& l, int index, cudaStream_t stream) const {
    mvs::DeviceLevelMaps m;
    m.level = index;
    m.width = l.camera.width;
    m.height = l.camera.height;
    m.fx = static_cast<float>(l.camera.fx);
    m.fy = static_cast<float>(l.camera.fy);
    m.cx = static_cast<float>(l.camera.cx);
    m.cy = static_cast<float>(l.camera.cy);
    m.planes = planes;
    m.costs = costs;
    m.image = image;
    m.image_pitch = static_cast<int>(pitch);
    m.min_depth = 1.f;
    m.max_depth = 80.f;
    m.stream = stream;
    return m;
  }
};

// Per level and for the whole frame (all levels back to back), median over repetitions, CUDA
// events.
void TimeCuda(std::vector<Level>& levels, const refine::RefinerOptions& options, int reps,
              std::vector<LevelResult>* results, double* frame_median_ms, double* frame_min_ms) {
  cudaStream_t stream;
  Cuda(cudaStreamCreateWithFlags(&stream, cudaStreamNonBlocking), "cudaStreamCreate");
  {
    std::vector<std::unique_ptr<DeviceLevel>> device;
    for (const Level& l : levels) device.push_back(std::make_unique<DeviceLevel>(l, stream));
    refine::RefinerOptions quiet = options;
    quiet.report_energy = false;
    refine::GraphRefiner refiner(quiet);
    cudaEvent_t start, stop;
    Cuda(cudaEventCreate(&start), "cudaEventCreate");
    Cuda(cudaEventCreate(&stop), "cudaEventCreate");
    auto elapsed = [&] {
      float ms = 0;
      Cuda(cudaEventSynchronize(stop), "cudaEventSynchronize");
      Cuda(cudaEventElapsedTime(&ms, start, stop), "cudaEventElapsedTime");
      return static_cast<double>(ms);
    };
    for (size_t k = 0; k < levels.size(); ++k) {  // warm-up: workspaces, module loading
      device[k]->Reset(stream);
      refiner.RefineOnDevice(device[k]->Maps(levels[k], static_cast<int>(k), stream));
    }
    Cuda(cudaStreamSynchronize(stream), "warm-up");
    for (size_t k = 0; k < levels.size(); ++k) {
      std::vector<double> times;
      for (int r = 0; r < reps; ++r) {
        device[k]->Reset(stream);
        Cuda(cudaEventRecord(start, stream), "cudaEventRecord");
        refiner.RefineOnDevice(device[k]->Maps(levels[k], static_cast<int>(k), stream));
        Cuda(cudaEventRecord(stop, stream), "cudaEventRecord");
        times.push_back(elapsed());
      }
      (*results)[k].median_ms = Median(times);
      (*results)[k].min_ms = *std::min_element(times.begin(), times.end());
    }
    std::vector<double> frame;
    for (int r = 0; r < reps; ++r) {
      for (auto& d : device) d->Reset(stream);
      Cuda(cudaEventRecord(start, stream), "cudaEventRecord");
      for (size_t k = levels.size(); k-- > 0;) {  // coarsest first, as PatchMatch runs them
        refiner.RefineOnDevice(device[k]->Maps(levels[k], static_cast<int>(k), stream));
      }
      Cuda(cudaEventRecord(stop, stream), "cudaEventRecord");
      frame.push_back(elapsed());
    }
    *frame_median_ms = Median(frame);
    *frame_min_ms = *std::min_element(frame.begin(), frame.end());
    cudaEventDestroy(start);
    cudaEventDestroy(stop);
  }
  cudaStreamDestroy(stream);
}
#endif

int Run(int argc, char** argv) {
  cli::Args args(
      argc, argv,
      {"backend", "width", "height", "levels", "reps", "iterations", "threads", "json", "config"},
      {"convergence"});
  if (args.Help()) {
    std::cout << "usage: refine_benchmark [--backend cpu|cuda] [--width 1226] [--height 370] "
                 "[--levels 3]\n"
                 "  [--reps 20] [--iterations N] [--threads N] [--convergence] [--config FILE]\n"
                 "  [--json OUT]\n"
                 "--config reads the file's refine: section (other sections are ignored).\n";
    return 0;
  }
  refine::RefinerOptions options;
  if (args.Has("config")) io::Config::Load(args.Get("config")).Read("refine", &options);
  if (!mvs::FromString(args.Get("backend", "cpu"), &options.backend)) {
    throw cli::UsageError("--backend must be cpu or cuda");
  }
  options.num_iterations = args.GetInt("iterations", options.num_iterations);
  options.num_threads = args.GetInt("threads", 0);
  const int width = args.GetInt("width", 1226), height = args.GetInt("height", 370);
  const int num_levels = args.GetInt("levels", 3);
  const bool cuda = options.backend == mvs::Backend::kCuda;
  const int reps = args.GetInt("reps", cuda ? 20 : 3);
  if (num_levels < 1 || reps < 1 || width < 16 || height < 16)
    throw cli::UsageError("bad size, levels or reps");
  std::string error;
  if (!options.Check(&error)) throw cli::UsageError("options: " + error);
  const std::string device = cuda ? gpu::DeviceDescription(0) : "cpu";

  std::vector<Level> levels;
  for (int k = 0; k < num_levels; ++k) levels.push_back(MakeLevel(width >> k, height >> k, 7 + k));

  // Quality and energy once per level on the chosen backend (host maps), then the timing.
  std::vector<LevelResult> results(levels.size());
  for (size_t k = 0; k < levels.size(); ++k) {
    Level& l = levels[k];
    LevelResult& r = results[k];
    r.width = l.camera.width;
    r.height = l.camera.height;
    refine::RefinerOptions report = options;
    report.report_energy = true;
    refine::GraphRefiner refiner(report);
    ImageF depth = l.depth, normal = l.normal;
    mvs::LevelMaps maps = HostMaps(l, &depth, &normal, static_cast<int>(k));
    const refine::RefineReport rep = refiner.RefineWithReport(maps);
    r.edges = rep.edges;
    r.energy_in = rep.initial_energy;
    r.energy_out = rep.final_energy;
    r.abs_rel_in = AbsRel(l.depth, l.gt);
    r.abs_rel_out = AbsRel(depth, l.gt);
    if (args.Has("convergence")) {
      for (int iterations : {10, 20, 40, 60, 80, 120, 240, 1200}) {
        refine::RefinerOptions c = report;
        c.backend = mvs::Backend::kCpu;
        c.num_iterations = iterations;
        refine::GraphRefiner cpu(c);
        ImageF d = l.depth, n = l.normal;
        mvs::LevelMaps m = HostMaps(l, &d, &n, static_cast<int>(k));
        r.convergence.emplace_back(iterations, cpu.RefineWithReport(m).final_energy);
      }
    }
  }
  double frame_median_ms = 0, frame_min_ms = 0;
  if (cuda) {
#if defined(URBANMVS_HAVE_CUDA)
    TimeCuda(levels, options, reps, &results, &frame_median_ms, &frame_min_ms);
#else
    throw cli::UsageError("--backend cuda: built without CUDA");
#endif
  } else {
    refine::GraphRefiner refiner(options);
    std::vector<double> frame(static_cast<size_t>(reps), 0.0);
    for (size_t k = 0; k < levels.size(); ++k) {
      std::vector<double> times;
      for (int r = 0; r < reps; ++r) {
        ImageF depth = levels[k].depth, normal = levels[k].normal;
        mvs::LevelMaps maps = HostMaps(levels[k], &depth, &normal, static_cast<int>(k));
        Timer timer;
        refiner.Refine(maps);
        times.push_back(timer.Milliseconds());
        frame[r] += times.back();
      }
      results[k].median_ms = Median(times);
      results[k].min_ms = *std::min_element(times.begin(), times.end());
    }
    frame_median_ms = Median(frame);
    frame_min_ms = *std::min_element(frame.begin(), frame.end());
  }

  std::printf("refiner, %s backend on %s, %d iterations, %d repetitions\n",
              mvs::ToString(options.backend), device.c_str(), options.num_iterations, reps);
  std::printf("%-6s %-10s %10s %10s %10s %12s %9s %9s %10s %10s\n", "level", "size", "edges",
              "median ms", "min ms", "Medge-it/s", "absrel in", "absrel", "E in", "E out");
  for (size_t k = 0; k < results.size(); ++k) {
    const LevelResult& r = results[k];
    const double throughput =
        r.edges * static_cast<double>(options.num_iterations) / (1e3 * r.median_ms);
    std::printf("%-6zu %4dx%-5d %10lld %10.3f %10.3f %12.1f %9.4f %9.4f %10.6f %10.6f\n", k,
                r.width, r.height, static_cast<long long>(r.edges), r.median_ms, r.min_ms,
                throughput, r.abs_rel_in, r.abs_rel_out, r.energy_in, r.energy_out);
  }
  std::printf("all %zu levels per frame: %.3f ms median, %.3f ms min%s\n", results.size(),
              frame_median_ms, frame_min_ms,
              cuda ? " (device maps, CUDA events, one stream)" : " (host maps)");
  if (args.Has("convergence")) {
    std::printf("\nenergy vs iterations (CPU; the schedule spans the iterations of each run)\n%-6s",
                "level");
    for (const auto& [iterations, energy] : results[0].convergence)
      std::printf(" %10d", iterations);
    std::printf("\n");
    for (size_t k = 0; k < results.size(); ++k) {
      std::printf("%-6zu", k);
      const double converged = results[k].convergence.back().second;
      for (const auto& [iterations, energy] : results[k].convergence) {
        std::printf(" %+9.3f%%", 100.0 * (energy / converged - 1.0));
      }
      std::printf("   (relative to %d iterations: %.6f)\n", results[k].convergence.back().first,
                  converged);
    }
  }

  if (args.Has("json")) {
    std::ostringstream out;
    out << "{\n  \"benchmark\": \"refine\",\n  \"device\": \"" << device << "\",\n  \"backend\": \""
        << mvs::ToString(options.backend) << "\",\n  \"iterations\": " << options.num_iterations
        << ",\n  \"repetitions\": " << reps << ",\n  \"frame_median_ms\": " << frame_median_ms
        << ",\n  \"frame_min_ms\": " << frame_min_ms << ",\n  \"levels\": [";
    for (size_t k = 0; k < results.size(); ++k) {
      const LevelResult& r = results[k];
      out << (k ? ",\n" : "\n") << "    {\"level\": " << k << ", \"width\": " << r.width
          << ", \"height\": " << r.height << ", \"edges\": " << r.edges
          << ", \"median_ms\": " << r.median_ms << ", \"min_ms\": " << r.min_ms
          << ", \"abs_rel_in\": " << r.abs_rel_in << ", \"abs_rel_out\": " << r.abs_rel_out
          << ", \"energy_in\": " << r.energy_in << ", \"energy_out\": " << r.energy_out
          << ", \"convergence\": [";
      for (size_t c = 0; c < r.convergence.size(); ++c) {
        out << (c ? ", " : "") << "[" << r.convergence[c].first << ", " << r.convergence[c].second
            << "]";
      }
      out << "]}";
    }
    out << "\n  ]\n}\n";
    io::WriteFileAtomically(args.Get("json"), out.str());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return urbanmvs::benchmarks::BenchmarkMain("refine_benchmark", Run, argc, argv);
}
