// Which disk a folder is on and how full it is, for the messages of failed writes: "No space left
// on device" alone does not say which device.
#pragma once

#include <string>

namespace urbanmvs::map::internal {

// "disk /dev/vda1 (ext4) mounted on /data: 0 of 2147483648 bytes free" for a path on it; the mount
// point comes from walking up the path to where the device changes, the device and type from
// /proc/self/mountinfo where there is one. Never throws: what cannot be found is left out.
std::string DescribeDisk(const std::string& path);

}  // namespace urbanmvs::map::internal
