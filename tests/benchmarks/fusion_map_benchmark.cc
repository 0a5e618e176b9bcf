// Fusion and the tile map over a long synthetic street: fused points per second, map insertion,
// tile write throughput, and the resident memory of the process, which must stay flat however long
// the sequence (the fusion window and the map's memory budget bound it). Frames are rendered
// lazily, one at a time, from the analytic street (exact depth and normals, a little depth noise)
// and fed straight into fusion: no PatchMatch, so 5,000 frames run in minutes. Prints a table and
// writes JSON.
//
//   fusion_map_benchmark [--frames 5000] [--width 320] [--height 96] [--noise 0.002]
//                        [--voxel 0.1] [--tile 20] [--budget-mb 64] [--checkpoint-every 500]
//                        [--report-every 500] [--out DIR] [--export] [--json OUT] [--quiet]
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include "args.h"
#include "benchmark_main.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/memory_usage.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/export/map_export.h"
#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/sim/render.h"
#include "urbanmvs/sim/scene.h"
#include "urbanmvs/sim/synthetic_street.h"

namespace fs = std::filesystem;
using namespace urbanmvs;

namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

struct Report {
  int frame = 0;
  double rss_mib = 0;
  double map_resident_mib = 0;
  int64_t tiles = 0, tiles_in_memory = 0;
  int64_t fused_points = 0;
  double seconds = 0;
};

DepthNormalMaps MapsOf(const sim::RenderedView& view, double noise, std::mt19937* rng) {
  std::normal_distribution<float> gauss(0.f, static_cast<float>(noise));
  DepthNormalMaps m;
  m.depth = view.depth;
  m.normal = view.normal;
  for (size_t i = 0; i < m.depth.size(); ++i) {
    float& d = m.depth.data()[i];
    if (d > 0.f && noise > 0) d *= 1.f + gauss(*rng);
  }
  return m;
}

int Run(int argc, char** argv) {
  cli::Args args(argc, argv,
                 {"frames", "width", "height", "noise", "voxel", "tile", "budget-mb",
                  "checkpoint-every", "report-every", "out", "json"},
                 {"export", "quiet"});
  if (args.Help()) {
    std::cout << "usage: fusion_map_benchmark [--frames 5000] [--width 320] [--height 96] [--noise "
                 "0.002]\n"
                 "  [--voxel 0.1] [--tile 20] [--budget-mb 64] [--checkpoint-every 500]\n"
                 "  [--report-every 500] [--out DIR] [--export] [--json OUT] [--quiet]\n";
    return 0;
  }
  if (args.Has("quiet")) SetLogLevel(LogLevel::kWarning);
  sim::SyntheticStreetOptions so;
  so.num_frames = args.GetInt("frames", 5000);
  so.width = args.GetInt("width", 320);
  so.height = args.GetInt("height", 96);
  so.render_lidar = false;
  so.render_right = false;
  so.keypoints_per_frame = 0;
  std::string error;
  if (!so.Check(&error)) throw cli::UsageError("street: " + error);
  const double noise = args.GetDouble("noise", 0.002);
  const int report_every = std::max(1, args.GetInt("report-every", 500));
  const int checkpoint_every = std::max(1, args.GetInt("checkpoint-every", 500));

  map::TileMapOptions mo;
  mo.voxel_size = args.GetDouble("voxel", 0.1);
  mo.tile_size = args.GetDouble("tile", 20.0);
  mo.memory_budget_mb = args.GetDouble("budget-mb", 64.0);
  const std::string out =
      args.Get("out", (fs::temp_directory_path() / "urbanmvs_fusion_map_benchmark").string());
  fusion::FusionOptions fo;

  // The street is laid out for the whole sequence; frames are rendered when they are pushed.
  const sim::Scene scene(sim::MakeStreetLayout(so));
  const PinholeCamera camera = sim::StreetCamera(so);
  sim::RenderOptions ro;
  ro.supersampling = 1;
  ro.color = true;

  std::printf("street %dx%d, %d frames, voxel %.2f m, tile %.0f m, budget %.0f MiB, map in %s\n",
              so.width, so.height, so.num_frames, mo.voxel_size, mo.tile_size, mo.memory_budget_mb,
              out.c_str());
  map::TileMap tile_map(out, mo, map::LocalMapFrame(map::WorldUp::kMinusY),
                        map::OpenMode::kOverwrite);
  fusion::StreamingFusion fusion(fo);
  std::mt19937 rng(1);
  std::vector<double> render_ms, fuse_ms, insert_ms;
  std::vector<Report> reports;
  int64_t fused_points = 0, accurate = 0, scored = 0;
  const Timer total;
  double fuse_seconds = 0, insert_seconds = 0, checkpoint_seconds = 0;

  auto insert = [&](std::vector<fusion::FusedBatch>&& batches) {
    for (fusion::FusedBatch& b : batches) {
      fused_points += static_cast<int64_t>(b.cloud.size());
      // Accuracy on a sample: every 25th reference, every 16th point, against the analytic scene.
      if (b.frame % 25 == 0) {
        const Pose T = sim::StreetPose(so, b.frame);
        const Pose T_inv = T.inverse();
        for (size_t i = 0; i < b.cloud.size(); i += 16) {
          const Eigen::Vector3d p = b.cloud.points[i].cast<double>();
          sim::SurfaceHit hit;
          const bool found =
              scene.Intersect(T.translation(), (p - T.translation()).normalized(), 1e4, &hit);
          const double e = found ? std::abs((p - hit.point).dot(hit.normal)) : INFINITY;
          accurate += e <= std::max(0.05, 0.01 * (T_inv * p).z());
          ++scored;
        }
      }
      const Timer t;
      tile_map.Insert(b.cloud);
      insert_seconds += t.Seconds();
      insert_ms.push_back(t.Milliseconds());
    }
  };

  std::printf("\n%8s %10s %12s %8s %8s %12s %10s %9s\n", "frame", "RSS MiB", "map MiB", "tiles",
              "in mem", "points", "points/s", "elapsed");
  for (int k = 0; k < so.num_frames; ++k) {
    Timer t;
    const sim::RenderedView view = sim::RenderView(scene, camera, sim::StreetPose(so, k), ro);
    Frame frame;
    frame.index = k;
    frame.name = StrCat(k, ".png");
    frame.camera = camera;
    frame.T_world_camera = sim::StreetPose(so, k);
    frame.image = view.image;
    DepthNormalMaps maps = MapsOf(view, noise, &rng);  // the depth noise is not fusion's time
    render_ms.push_back(t.Milliseconds());
    t.Restart();
    std::vector<fusion::FusedBatch> batches = fusion.Push(k, frame, std::move(maps));
    fuse_seconds += t.Seconds();
    fuse_ms.push_back(t.Milliseconds());
    insert(std::move(batches));
    if ((k + 1) % checkpoint_every == 0) {
      const Timer c;
      tile_map.Checkpoint(k + 1, fusion.SaveState());
      checkpoint_seconds += c.Seconds();
    }
    if ((k + 1) % report_every == 0 || k + 1 == so.num_frames) {
      Report r;
      r.frame = k + 1;
      r.rss_mib = ResidentMiB();
      r.map_resident_mib = tile_map.stats().resident_bytes / (1024.0 * 1024.0);
      r.tiles = tile_map.stats().tiles;
      r.tiles_in_memory = tile_map.stats().tiles_in_memory;
      r.fused_points = fused_points;
      r.seconds = total.Seconds();
      reports.push_back(r);
      std::printf("%8d %10.1f %12.1f %8lld %8lld %12lld %10.0f %8.1fs\n", r.frame, r.rss_mib,
                  r.map_resident_mib, static_cast<long long>(r.tiles),
                  static_cast<long long>(r.tiles_in_memory), static_cast<long long>(r.fused_points),
                  fused_points / std::max(1e-9, fuse_seconds), r.seconds);
      std::fflush(stdout);
    }
  }
  {
    const Timer t;
    std::vector<fusion::FusedBatch> batches = fusion.Finish();
    fuse_seconds += t.Seconds();
    insert(std::move(batches));
  }
  const Timer finalize_timer;
  tile_map.Finalize(so.num_frames);
  const double finalize_seconds = finalize_timer.Seconds();
  const map::TileMapStats& ms = tile_map.stats();

  // RSS flatness: the spread of the reports after the first (the window and the budget fill up).
  double rss_min = INFINITY, rss_max = 0;
  for (size_t i = 1; i < reports.size(); ++i) {
    rss_min = std::min(rss_min, reports[i].rss_mib);
    rss_max = std::max(rss_max, reports[i].rss_mib);
  }
  if (reports.size() < 2) rss_min = rss_max = reports.back().rss_mib;

  double export_seconds = 0, export_mib = 0;
  int export_tiles = 0;
  if (args.Has("export")) {
    map_export::ExportOptions eo;
    const map_export::ExportSummary s = map_export::ExportMap(out, out + "/export", eo);
    export_seconds = s.seconds;
    export_mib = s.bytes / (1024.0 * 1024.0);
    export_tiles = s.tiles;
  }

  const double fused_per_s = fused_points / std::max(1e-9, fuse_seconds);
  const double inserted_per_s = ms.points_inserted / std::max(1e-9, insert_seconds);
  const double write_mib = ms.bytes_written / (1024.0 * 1024.0);
  const double write_mib_s = write_mib / std::max(1e-9, ms.write_seconds);
  const double accuracy = scored ? static_cast<double>(accurate) / scored : 0;
  const fusion::FusionStats& fs_stats = fusion.stats();

  std::printf("\n%-22s %-26s %14s %22s %s\n", "case", "size", "median/frame", "throughput",
              "quality");
  std::printf("%-22s %-26s %11.2f ms %16.2f fps %s\n", "render (not counted)",
              StrCat(so.width, "x", so.height).c_str(), Median(render_ms),
              1000.0 / Median(render_ms), "-");
  std::printf("%-22s %-26s %11.2f ms %14.0f pts/s %.4f within max(5cm,1%%), completeness %.3f\n",
              "fusion", StrCat(so.num_frames, " frames, W=", fo.window_radius).c_str(),
              Median(fuse_ms), fused_per_s, accuracy, fs_stats.Completeness());
  std::printf("%-22s %-26s %11.2f ms %14.0f pts/s %lld voxels in %lld tiles\n", "map insert",
              StrCat(ms.points_inserted, " points").c_str(), Median(insert_ms), inserted_per_s,
              static_cast<long long>(ms.voxels), static_cast<long long>(ms.tiles));
  std::printf("%-22s %-26s %14s %15.1f MiB/s %lld flushes, %lld reloads, %.1f MiB\n", "tile writes",
              StrCat(ms.checkpoints, " checkpoints").c_str(), "-", write_mib_s,
              static_cast<long long>(ms.flushes), static_cast<long long>(ms.reloads), write_mib);
  if (args.Has("export")) {
    std::printf("%-22s %-26s %14s %15.1f MiB/s %d tiles, %.1f MiB\n", "export (PCD)", "", "-",
                export_mib / std::max(1e-9, export_seconds), export_tiles, export_mib);
  }
  std::printf(
      "%-22s %-26s %14s %22s min %.1f / max %.1f MiB after frame %d (map budget %.0f MiB, "
      "peak map %.1f MiB)\n",
      "resident memory", "", "-", "-", rss_min, rss_max, reports.size() > 1 ? reports[0].frame : 0,
      mo.memory_budget_mb, ms.peak_resident_bytes / (1024.0 * 1024.0));
  std::printf("total %.1f s (fusion %.1f s, insert %.1f s, checkpoints %.1f s, finalize %.1f s)\n",
              total.Seconds(), fuse_seconds, insert_seconds, checkpoint_seconds, finalize_seconds);

  if (args.Has("json")) {
    std::ostringstream j;
    j << "{\n  \"benchmark\": \"fusion_map\",\n";
    j << "  \"street\": {\"width\": " << so.width << ", \"height\": " << so.height
      << ", \"frames\": " << so.num_frames << ", \"noise\": " << noise << "},\n";
    j << "  \"map\": {\"tile_size\": " << mo.tile_size << ", \"voxel_size\": " << mo.voxel_size
      << ", \"memory_budget_mb\": " << mo.memory_budget_mb << "},\n";
    j << "  \"fusion\": {\"points\": " << fused_points << ", \"seconds\": " << fuse_seconds
      << ", \"points_per_second\": " << fused_per_s
      << ", \"median_ms_per_frame\": " << Median(fuse_ms) << ", \"accuracy_sampled\": " << accuracy
      << ", \"completeness\": " << fs_stats.Completeness() << "},\n";
    j << "  \"insert\": {\"points\": " << ms.points_inserted << ", \"seconds\": " << insert_seconds
      << ", \"points_per_second\": " << inserted_per_s << "},\n";
    j << "  \"tile_writes\": {\"flushes\": " << ms.flushes << ", \"reloads\": " << ms.reloads
      << ", \"mib\": " << write_mib << ", \"seconds\": " << ms.write_seconds
      << ", \"mib_per_second\": " << write_mib_s << ", \"checkpoints\": " << ms.checkpoints
      << ", \"tiles\": " << ms.tiles << ", \"voxels\": " << ms.voxels << "},\n";
    if (args.Has("export")) {
      j << "  \"export\": {\"tiles\": " << export_tiles << ", \"mib\": " << export_mib
        << ", \"seconds\": " << export_seconds << "},\n";
    }
    j << "  \"rss_mib\": [";
    for (size_t i = 0; i < reports.size(); ++i) {
      j << (i ? ", " : "") << "{\"frame\": " << reports[i].frame
        << ", \"rss\": " << reports[i].rss_mib << ", \"map\": " << reports[i].map_resident_mib
        << ", \"tiles_in_memory\": " << reports[i].tiles_in_memory << "}";
    }
    j << "],\n  \"total_seconds\": " << total.Seconds() << "\n}\n";
    std::ofstream file(args.Get("json"));
    file << j.str();
    if (!file) throw InputError(args.Get("json"), "cannot write");
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return urbanmvs::benchmarks::BenchmarkMain("fusion_map_benchmark", Run, argc, argv);
}
