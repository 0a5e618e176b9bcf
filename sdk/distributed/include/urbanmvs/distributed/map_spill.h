// Depth maps parked on disk. A rank other than the first finishes PatchMatch long before the fusion
// state reaches it (fusion runs rank after rank), so it would otherwise hold the maps of every
// frame it owns in memory (about 9 MB per KITTI frame: 1250 frames of a 10,000-frame drive on 8
// ranks would be 11 GB per rank). It writes them here instead and reads them back in frame order.
#pragma once

#include <string>

#include "urbanmvs/core/maps.h"

namespace urbanmvs::distributed {

class MapSpill {
 public:
  // Files go to `directory` (created if missing).  Throws InputError(directory, problem) if it
  // cannot be created.
  explicit MapSpill(std::string directory);

  // Writes the depth, normal and cost maps of `frame` (what fusion reads; empty maps = a frame
  // without estimates) to <directory>/maps_<frame>.bin, atomically.
  void Put(int frame, const DepthNormalMaps& maps) const;
  // Reads the maps of `frame` back and deletes the file. Throws InputError(path, problem) if the
  // file is missing, truncated, of another format or has sizes that do not add up.
  DepthNormalMaps Take(int frame) const;

  std::string PathOf(int frame) const;

 private:
  std::string directory_;
};

}  // namespace urbanmvs::distributed
