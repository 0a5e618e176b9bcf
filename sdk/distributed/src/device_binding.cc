#include "urbanmvs/distributed/device_binding.h"

#include <sstream>
#include <stdexcept>
#include <vector>

#include "urbanmvs/core/log.h"

namespace urbanmvs::distributed {

std::string VisibleDeviceForRank(int local_rank, int gpus, const std::string& visible) {
  if (gpus < 1) throw std::invalid_argument(StrCat("--gpus is ", gpus, ", must be >= 1"));
  if (local_rank < 0)
    throw std::invalid_argument(StrCat("local rank is ", local_rank, ", must be >= 0"));
  const int k = local_rank % gpus;
  if (visible.empty()) return std::to_string(k);
  std::vector<std::string> devices;
  std::stringstream s(visible);
  std::string item;
  while (std::getline(s, item, ',')) {
    if (!item.empty()) devices.push_back(item);
  }
  if (static_cast<int>(devices.size()) < gpus) {
    throw std::invalid_argument(StrCat("CUDA_VISIBLE_DEVICES='", visible, "' lists ",
                                       devices.size(), " device(s), --gpus asks for ", gpus));
  }
  return devices[k];
}

}  // namespace urbanmvs::distributed
