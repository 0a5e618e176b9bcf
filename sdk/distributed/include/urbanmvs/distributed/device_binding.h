// Which GPU a rank uses when several ranks share a host with several GPUs. The CUDA backend runs on
// the first device it sees, so the launcher narrows CUDA_VISIBLE_DEVICES per rank before CUDA
// starts.
#pragma once

#include <string>

namespace urbanmvs::distributed {

// The CUDA_VISIBLE_DEVICES value for the rank with index `local_rank` among the ranks of its host,
// with `gpus` GPUs per host: device local_rank mod gpus, counted among the devices `visible` lists
// (the CUDA_VISIBLE_DEVICES the run started with; "" = all, numbered 0..gpus-1). Throws
// std::invalid_argument for gpus < 1, local_rank < 0, or a `visible` list with fewer than `gpus`
// devices.
std::string VisibleDeviceForRank(int local_rank, int gpus, const std::string& visible);

}  // namespace urbanmvs::distributed
