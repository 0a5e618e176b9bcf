// The factories of the registered providers (one per provider file), collected by the table in
// registry.cc.
#pragma once

#include <memory>
#include <string>

#include "urbanmvs/io/config.h"
#include "urbanmvs/sensors/seed_provider.h"

namespace urbanmvs::sensors {

std::unique_ptr<SeedProvider> CreateNoSeedProvider(const io::Config& config,
                                                   const std::string& section);
std::unique_ptr<SeedProvider> CreateKeypointSeedProvider(const io::Config& config,
                                                         const std::string& section);
std::unique_ptr<SeedProvider> CreateTrackedKeypointSeedProvider(const io::Config& config,
                                                                const std::string& section);
std::unique_ptr<SeedProvider> CreateLidarSeedProvider(const io::Config& config,
                                                      const std::string& section);
std::unique_ptr<SeedProvider> CreateStereoSeedProvider(const io::Config& config,
                                                       const std::string& section);

}  // namespace urbanmvs::sensors
