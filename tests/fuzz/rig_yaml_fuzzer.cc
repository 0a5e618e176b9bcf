// Fuzz target: the sensor rig YAML (calib/include/urbanmvs/calib/rig.h), parsed and validated, its
// chains of parents composed, and written back: a rig that was read must read back from its YAML.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "fuzz_input.h"
#include "urbanmvs/calib/rig.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace urbanmvs;
  calib::Rig rig;
  if (!fuzz::Accepts([&] { rig = calib::RigFromYaml(fuzz::Bytes(data, size), "rig.yaml"); })) {
    return 0;
  }
  for (const calib::RigSensor& sensor : rig.sensors) rig.RigFromSensor(sensor.name);
  const std::string yaml = calib::RigToYaml(rig);
  try {
    const calib::Rig back = calib::RigFromYaml(yaml, "written.yaml");
    if (calib::RigToYaml(back) != yaml) {
      std::fprintf(stderr, "the written rig reads back as another rig:\n%s", yaml.c_str());
      std::abort();
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "the written rig does not read back: %s\n%s", e.what(), yaml.c_str());
    std::abort();
  }
  return 0;
}
