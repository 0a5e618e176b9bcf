// How a sequence is split over the ranks of a distributed run (urbanmvs-mpi), and which rank owns
// which map tile. Pure functions: no MPI here, so the plan is unit-tested on its own.
//
// Frames. Rank r owns a contiguous block [begin, end) of the sequence (near-equal blocks in rank
// order) and runs PatchMatch over a wider block [compute_begin, compute_end): the owned frames plus
// a halo on each side, so that every owned frame's depth and normal maps equal those of a run over
// the whole sequence (PatchMatch draws its random numbers by frame number, so a frame's maps depend
// only on the frames it reads). The halo is either the bound PatchMatchReach, from the options
// alone, or the frames the sources PatchMatch will select truly reach (mvs::PatchMatchDependencies,
// from the poses; usually far fewer: sources are the nearest frames, i +- 1, i +- 2, unless the car
// stops). Frames outside the owned block are computed and discarded.
//
// Fusion needs no halo: its state (the window's maps and used-pixel masks, fusion::StreamingFusion
// SaveState) travels from rank r to rank r + 1 once rank r has pushed its last owned frame, and
// rank r + 1 continues exactly where rank r left off. A halo the size of the fusion window would
// not be exact: whether a pixel is emitted depends on the used-pixel masks that every earlier
// reference left, a chain that reaches back to the first frame. The cost is that fusion, the cheap
// stage, runs rank after rank while PatchMatch, the expensive one, runs on all ranks at once.
//
// Tiles. Every tile of the map is owned by exactly one rank (TileOwner: a hash of the tile
// coordinates, so neighbouring tiles spread over the ranks); points a rank fuses in a tile it does
// not own are sent to the owner, which alone writes that tile.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "urbanmvs/core/pose.h"
#include "urbanmvs/mvs/patch_match_options.h"
#include "urbanmvs/mvs/source_views.h"  // PatchMatchDependencies, ComputeRange

namespace urbanmvs::distributed {

struct Shard {
  int rank = 0;
  int begin = 0, end = 0;  // owned frames [begin, end), positions in the sequence
  // Frames PatchMatch runs on, a superset of the owned ones.
  int compute_begin = 0, compute_end = 0;

  int num_owned() const { return end - begin; }
  int num_computed() const { return compute_end - compute_begin; }
  bool empty() const { return begin == end; }
};

// One shard per rank, in rank order. Ranks beyond the number of frames get an empty shard (they
// still own tiles). Throws std::invalid_argument for num_frames < 0, num_ranks < 1 or reach < 0.
std::vector<Shard> PlanShards(int num_frames, int num_ranks, int reach);

// The same blocks of owned frames, with the halo the dependencies need: starting from the owned
// block, `chain` times the block grows to hold the sources of its frames (each link reads the
// sources' maps of the stage before), and finally to hold every frame within the search radius of
// its frames (their source selection and the sources' images). Throws std::invalid_argument for
// num_ranks < 1, chain < 0 or a source outside the sequence.
std::vector<Shard> PlanShards(const std::vector<mvs::FrameDependency>& dependencies, int num_ranks,
                              int chain);

// The rank that owns tile (x, y): deterministic (the same on every rank and in every run), total
// (every tile has an owner in [0, num_ranks)) and spread evenly. Throws std::invalid_argument for
// num_ranks < 1.
int TileOwner(int tile_x, int tile_y, int num_ranks);

// "rank 1: frames 4..7 (computes 1..7)" lines, one per shard, for the log.
std::string DescribeShards(const std::vector<Shard>& shards);

}  // namespace urbanmvs::distributed
