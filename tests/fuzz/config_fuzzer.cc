// Fuzz target: the YAML config, read as the commands read it: the sections of the layers below the
// CLI into their Options structs (plus one struct with every kind of field the reader supports,
// nested sections included), the unknown-key check over the CLI's list of sections, each struct's
// Check(), and the effective values printed back with ToYaml, which must read back to the same
// text.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "config_sections.h"
#include "fuzz_input.h"
#include "urbanmvs/calib/lidar_camera.h"
#include "urbanmvs/fusion/fusion_options.h"
#include "urbanmvs/io/config.h"
#include "urbanmvs/io/dataset.h"
#include "urbanmvs/map/tile_map_options.h"

namespace urbanmvs::fuzz {

// Every field type of io::ConfigReader, two levels deep.
struct FieldKinds {
  bool flag = false;
  int count = 0;
  float ratio = 0.5f;
  double length = 1.0;
  uint64_t seed = 0;
  std::string name;
  map::WorldUp up = map::WorldUp::kZ;
};
struct Outer {
  FieldKinds inner;
};
struct NestedKinds {
  FieldKinds inner;
  Outer outer;
  double scale = 2.0;
};

template <class V>
void VisitFields(FieldKinds& o, V& v) {
  v("flag", o.flag);
  v("count", o.count);
  v("ratio", o.ratio);
  v("length", o.length);
  v("seed", o.seed);
  v("name", o.name);
  v("up", o.up);
}
template <class V>
void VisitFields(Outer& o, V& v) {
  v.Section("inner", o.inner);
}
template <class V>
void VisitFields(NestedKinds& o, V& v) {
  v.Section("inner", o.inner);
  v.Section("outer", o.outer);
  v("scale", o.scale);
}

struct AllOptions {
  io::DatasetOptions dataset;
  map::TileMapOptions map;
  fusion::FusionOptions fusion;
  calib::LidarCameraOptions calib;
  NestedKinds nested;

  void Read(const io::Config& config) {
    config.Read("dataset", &dataset);
    config.Read("map", &map);
    config.Read("fusion", &fusion);
    config.Read("calib", &calib);
    config.Read("fuzz", &nested);
  }
  std::string Yaml() const {
    return io::ToYaml("dataset", dataset) + io::ToYaml("map", map) + io::ToYaml("fusion", fusion) +
           io::ToYaml("calib", calib) + io::ToYaml("fuzz", nested);
  }
};

}  // namespace urbanmvs::fuzz

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  fuzz::AllOptions options;
  const bool read = fuzz::Accepts([&] {
    const io::Config config = io::Config::FromString(fuzz::Bytes(data, size), "fuzz.yaml");
    options.Read(config);
    config.CheckNoUnusedKeys(cli::ConfigSections());
  });
  if (!read) return 0;
  std::string error;
  options.dataset.Check(&error);
  options.map.Check(&error);
  options.fusion.Check(&error);
  options.calib.Check(&error);
  // What a run prints as its effective config must be a config that gives the same run.
  const std::string yaml = options.Yaml();
  fuzz::AllOptions back;
  try {
    back.Read(io::Config::FromString(yaml, "effective.yaml"));
  } catch (const InputError& e) {
    std::fprintf(stderr, "the effective config does not read back: %s\n%s", e.what(), yaml.c_str());
    std::abort();
  }
  if (back.Yaml() != yaml) {
    std::fprintf(stderr, "the effective config reads back as other values:\n%s---\n%s",
                 yaml.c_str(), back.Yaml().c_str());
    std::abort();
  }
  return 0;
}
