// The sharded pipeline (see shard_plan.h for why each piece is exact):
//   1. every rank reads the cameras and poses of the whole range and plans the same shards;
//   2. each rank runs the pipeline's depth stage (seeds, PatchMatch, refiner:
//      pipeline::Reconstructor::Estimate) over its shard and halo, keeps its owned frames
//      (ranks > 0 park them on disk, map_spill.h);
//   3. fusion runs rank after rank: rank r restores the fusion state rank r - 1 sent, pushes its
//      owned frames and sends the state on (the last rank finishes the sequence);
//   4. fused points go to the ranks owning their tiles (one all-to-all); each owner inserts them in
//      rank order (= frame order) into its shard map and finalizes it;
//   5. rank 0 merges the shard maps into MAP_DIR (tile files are moved, not rewritten).
#include "sharded_reconstruct.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <utility>

#include "args.h"
#include "reconstruct_setup.h"
#include "urbanmvs/core/error.h"
#include "urbanmvs/core/log.h"
#include "urbanmvs/core/progress.h"
#include "urbanmvs/core/timer.h"
#include "urbanmvs/distributed/device_binding.h"
#include "urbanmvs/distributed/map_spill.h"
#include "urbanmvs/distributed/point_exchange.h"
#include "urbanmvs/distributed/shard_plan.h"
#include "urbanmvs/fusion/streaming_fusion.h"
#include "urbanmvs/map/map_merge.h"
#include "urbanmvs/map/tile_map.h"
#include "urbanmvs/mvs/patch_match.h"
#include "urbanmvs/pipeline/reconstructor.h"

namespace fs = std::filesystem;

namespace urbanmvs::distributed {
namespace {

using cli::UsageError;

const char kUsage[] =
    "usage: mpirun -np N urbanmvs-mpi [DATASET] --out MAP_DIR [--config FILE] [--frames A:B]\n"
    "                                 [--backend cpu|cuda] [--gpus G] [--seeds PROVIDER] "
    "[--quiet]\n"
    "\n"
    "`urbanmvs reconstruct` on N MPI ranks; the map equals the single-process one. Rank r owns a\n"
    "block of frames and runs PatchMatch on it plus the frames its maps depend on; fusion passes\n"
    "its state from rank to rank; every map tile is owned by one rank, which receives the points\n"
    "that fall in it and writes it. Rank 0 writes MAP_DIR's manifest (on several machines MAP_DIR\n"
    "must be on a shared file system). Export the map with `urbanmvs export MAP_DIR`.\n"
    "Flags as for `urbanmvs reconstruct` (no --resume), and\n"
    "  --gpus G          G GPUs per host: the k-th rank of a host uses GPU k mod G (of those in\n"
    "                    CUDA_VISIBLE_DEVICES, if set); without it every rank uses the first GPU\n";

constexpr int kFusionStateTag = 1;

// Frames of the shard [shard.compute_begin, shard.compute_end) with their images. A dataset is
// read again for just that range; the poses are taken from the whole-range read `info`, since a
// reader may place the world origin at the first frame it reads.
Sequence LoadShard(const cli::Args& args, const pipeline::ReconstructOptions& options,
                   const Sequence& info, const Shard& shard) {
  if (shard.num_computed() == 0) return Sequence();
  if (args.Positional().empty())
    return pipeline::SubSequence(info, shard.compute_begin, shard.compute_end);
  pipeline::ReconstructOptions range = options;
  range.dataset.first_frame = info.frames[shard.compute_begin].index;
  range.dataset.last_frame = info.frames[shard.compute_end - 1].index;
  std::string source;
  Sequence part = cli::LoadReconstructSequence(args, range, &source);
  if (part.size() != shard.num_computed()) {
    throw InputError(source, StrCat("frames ", range.dataset.first_frame, "..",
                                    range.dataset.last_frame, " hold ", part.size(),
                                    " frames, the whole range had ", shard.num_computed()));
  }
  for (int k = 0; k < part.size(); ++k) {
    const Frame& ref = info.frames[shard.compute_begin + k];
    Frame& f = part.frames[k];
    if (f.index != ref.index) {
      throw InputError(source, StrCat("frame ", k, " of the shard is number ", f.index,
                                      ", expected ", ref.index));
    }
    const Pose correction = ref.T_world_camera * f.T_world_camera.inverse();
    f.T_world_camera = ref.T_world_camera;
    if (part.HasRight())
      part.right_frames[k].T_world_camera = correction * part.right_frames[k].T_world_camera;
  }
  return part;
}

struct RankReport {
  double patch_match_seconds = 0;
  double wait_seconds = 0;  // for the fusion state
  double fusion_seconds = 0;
  double exchange_seconds = 0;
  size_t points_fused = 0, points_sent_away = 0, points_received = 0;
  size_t tiles = 0;
  std::string device = "-";  // CUDA_VISIBLE_DEVICES chosen with --gpus

  std::string Encode() const {
    return StrCat(patch_match_seconds, " ", wait_seconds, " ", fusion_seconds, " ",
                  exchange_seconds, " ", points_fused, " ", points_sent_away, " ", points_received,
                  " ", tiles, " ", device);
  }
  static RankReport Decode(const std::string& text) {
    RankReport r;
    char device[256] = "-";
    std::sscanf(text.c_str(), "%lf %lf %lf %lf %zu %zu %zu %zu %255s", &r.patch_match_seconds,
                &r.wait_seconds, &r.fusion_seconds, &r.exchange_seconds, &r.points_fused,
                &r.points_sent_away, &r.points_received, &r.tiles, device);
    r.device = device;
    return r;
  }
};

}  // namespace

int RunShardedReconstruct(int argc, char** argv, Communicator& comm) {
  const int rank = comm.rank(), ranks = comm.size();
  const cli::Args args(argc, argv, {"out", "config", "frames", "backend", "seeds", "gpus"},
                       {"quiet"});
  if (args.Help()) {
    if (rank == 0) std::cout << kUsage;
    return 0;
  }
  if (args.Positional().size() > 1) throw UsageError("expected at most one DATASET");
  if (!args.Has("out")) throw UsageError("--out MAP_DIR is required");
  if (args.Has("quiet") || rank != 0) SetLogLevel(LogLevel::kWarning);
  if (rank != 0) {
    SetLogSink([rank](LogLevel, const std::string& m) {
      std::cerr << "[urbanmvs rank " << rank << "] " << m << "\n";
    });
  }
  Timer total;
  RankReport report;
  if (args.Has("gpus")) {
    // Before anything starts CUDA: the backend runs on the first visible device.
    const char* visible = std::getenv("CUDA_VISIBLE_DEVICES");
    report.device =
        VisibleDeviceForRank(comm.local_rank(), args.GetInt("gpus", 0), visible ? visible : "");
    setenv("CUDA_VISIBLE_DEVICES", report.device.c_str(), 1);
  }
  const cli::ReconstructSetup setup = cli::ReadReconstructSetup(args);
  const pipeline::ReconstructOptions& options = setup.options;
  const fs::path out = args.Get("out");
  if (rank == 0 && fs::exists(out / "manifest.txt")) {
    throw InputError((out / "manifest.txt").string(),
                     "the folder already holds a map; choose another folder");
  }

  // --- Plan -----------------------------------------------------------------------------------
  std::string source;
  const Sequence info = cli::LoadReconstructSequence(args, options, &source, /*load_images=*/false);
  const int n = info.size();
  // The halo the selected sources truly need (all ranks select the same sources from the same
  // poses), usually well inside the bound mvs::PatchMatchReach.
  std::vector<Pose> poses;
  for (const Frame& f : info.frames) poses.push_back(f.T_world_camera);
  const std::vector<Shard> shards =
      PlanShards(mvs::PatchMatchDependencies(poses, options.patch_match), ranks,
                 mvs::PatchMatchChain(options.patch_match));
  int halo = 0;
  for (const Shard& s : shards) {
    halo = std::max({halo, s.begin - s.compute_begin, s.compute_end - s.end});
  }
  const int reach = mvs::PatchMatchReach(options.patch_match);
  const Shard& shard = shards[rank];
  LogInfo(StrCat("urbanmvs-mpi: ", source, ", ", n, " frames on ", ranks,
                 " ranks; PatchMatch halo ", halo, " frames (bound ", reach, ")\n",
                 DescribeShards(shards)));

  // --- PatchMatch over the shard --------------------------------------------------------------
  const Sequence part = LoadShard(args, options, info, shard);
  const map::MapFrame map_frame = map::LocalMapFrame(options.map.world_up);
  const fs::path shard_dir = out / "shards" / StrCat("rank_", rank);
  map::TileMap tile_map(shard_dir.string(), options.map, map_frame, map::OpenMode::kOverwrite);
  PointRouter router(ranks, [&](const Eigen::Vector3f& p) {
    return tile_map.TileOf(map_frame.T_map_world * p.cast<double>());
  });
  fusion::StreamingFusion fusion(options.fusion);
  // Ranks > 0 park their owned frames' maps on disk until the fusion state arrives.
  const fs::path spill_dir = out / "shards" / StrCat("pending_rank_", rank);
  std::unique_ptr<MapSpill> spill;
  if (rank > 0) spill = std::make_unique<MapSpill>(spill_dir.string());
  std::vector<int> pending;
  auto fuse = [&](int frame, DepthNormalMaps&& maps) {
    const Timer timer;
    for (fusion::FusedBatch& b :
         fusion.Push(frame, part.frames[frame - shard.compute_begin], std::move(maps))) {
      report.points_fused += b.cloud.size();
      router.Add(b.cloud);
    }
    report.fusion_seconds += timer.Seconds();
  };
  const pipeline::Reconstructor reconstructor(options);
  mvs::PatchMatchStats patch_match;
  if (shard.num_computed() > 0) {
    Progress progress(StrCat("rank ", rank, " PatchMatch"), shard.num_computed());
    reconstructor.Estimate(
        part,
        [&](int i, DepthNormalMaps&& maps) {
          const int frame = shard.compute_begin + i;
          progress.Advance();
          // A halo frame: computed for the owned frames' sake only.
          if (frame < shard.begin || frame >= shard.end) return;
          if (rank == 0) {
            fuse(frame, std::move(maps));  // rank 0 starts the fusion: no state to wait for
          } else {
            spill->Put(frame, maps);
            pending.push_back(frame);
          }
        },
        &patch_match);
    progress.Finish();
  }
  report.patch_match_seconds = patch_match.total;

  // --- Fusion, rank after rank ----------------------------------------------------------------
  if (rank > 0) {
    const Timer wait;
    fusion.RestoreState(comm.Receive(rank - 1, kFusionStateTag));
    report.wait_seconds = wait.Seconds();
    for (const int frame : pending) fuse(frame, spill->Take(frame));
    pending.clear();
    std::error_code ec;
    fs::remove(spill_dir, ec);
  }
  if (rank + 1 < ranks) {
    comm.Send(rank + 1, kFusionStateTag, fusion.SaveState());
  } else {
    const Timer timer;
    for (fusion::FusedBatch& b : fusion.Finish()) {
      report.points_fused += b.cloud.size();
      router.Add(b.cloud);
    }
    report.fusion_seconds += timer.Seconds();
  }
  if (rank == 0) LogInfo("urbanmvs-mpi: fusion done on every rank; exchanging border points");

  // --- Border points to the tile owners -------------------------------------------------------
  const Timer exchange;
  std::vector<std::string> outgoing(ranks);
  for (int r = 0; r < ranks; ++r) {
    outgoing[r] = EncodePoints(router.outgoing()[r]);
    if (r != rank) report.points_sent_away += router.outgoing()[r].size();
  }
  router = PointRouter(ranks, nullptr);  // frees the routed points
  std::vector<std::string> incoming = comm.AllToAll(outgoing);
  outgoing.clear();
  // Rank order is frame order (fusion ran rank after rank), so every voxel sums its points in the
  // order of a single-process run.
  for (int r = 0; r < ranks; ++r) {
    const PointCloud cloud = DecodePoints(incoming[r], StrCat("points from rank ", r));
    incoming[r].clear();
    report.points_received += cloud.size();
    tile_map.Insert(cloud);
  }
  tile_map.Finalize(n);
  report.tiles = tile_map.Tiles().size();
  report.exchange_seconds = exchange.Seconds();

  // --- One map --------------------------------------------------------------------------------
  const std::vector<std::string> reports = comm.AllGather(report.Encode());
  if (rank != 0) return 0;
  std::vector<std::string> shard_dirs;
  for (int r = 0; r < ranks; ++r)
    shard_dirs.push_back((out / "shards" / StrCat("rank_", r)).string());
  const map::MergeStats merged = map::MergeMaps(out.string(), shard_dirs, n);
  std::error_code ec;
  fs::remove_all(out / "shards", ec);
  const double seconds = total.Seconds();

  std::printf("%-5s %-13s %-13s %11s %9s %9s %9s %11s %11s %6s %4s\n", "rank", "owned", "computed",
              "PatchMatch", "wait", "fusion", "exchange", "fused pts", "sent away", "tiles", "GPU");
  size_t fused_points = 0;
  for (int r = 0; r < ranks; ++r) {
    const RankReport rr = RankReport::Decode(reports[r]);
    const Shard& s = shards[r];
    fused_points += rr.points_fused;
    std::printf("%-5d %-13s %-13s %10.2fs %8.2fs %8.2fs %8.2fs %11zu %11zu %6zu %4s\n", r,
                s.empty() ? "-" : StrCat(s.begin, "..", s.end - 1).c_str(),
                s.empty() ? "-" : StrCat(s.compute_begin, "..", s.compute_end - 1).c_str(),
                rr.patch_match_seconds, rr.wait_seconds, rr.fusion_seconds, rr.exchange_seconds,
                rr.points_fused, rr.points_sent_away, rr.tiles, rr.device.c_str());
  }
  std::printf(
      "reconstructed %s on %d ranks: %d frames, %zu fused points, %lld map voxels in %d tiles\n",
      source.c_str(), ranks, n, fused_points, merged.voxels, merged.tiles);
  std::printf("throughput: %.4f frames/s (%d frames, %d ranks, %.2f s)\n",
              n / std::max(seconds, 1e-9), n, ranks, seconds);
  std::printf("map: %s (export it with `urbanmvs export %s`)\n", out.string().c_str(),
              out.string().c_str());
  return 0;
}

}  // namespace urbanmvs::distributed
