#!/bin/sh
# Executables for the GPU machine, which has none of our dependencies, packed for the device tool's `carry`:
# configures build/ with URBANMVS_STATIC_DEPS=ON, builds the targets, copies them with their non-system libraries
# (../shared/tools/bundle-for-device) into .bundle/, strips them, packs .bundle/ into .device/bundle.tar.xz, and
# configures build/ back to shared linking (the default), also when a step fails.
#   sh tests/benchmarks/device/make_bundle.sh [TARGET ...]
# Default targets: urbanmvs-gpu patch_match_benchmark seed_fallback_benchmark mvs_cuda_test refine_cuda_test.
# On the GPU machine: `tar xJf .device/bundle.tar.xz`, then tests/benchmarks/device/run_gpu_suite.sh SUITE.
set -eu
cd "$(dirname "$0")/../../.."
targets=${*:-urbanmvs-gpu patch_match_benchmark seed_fallback_benchmark mvs_cuda_test refine_cuda_test}
restore() { cmake -S . -B build -DURBANMVS_STATIC_DEPS=OFF >/dev/null; }
trap restore EXIT
cmake -S . -B build -DURBANMVS_STATIC_DEPS=ON >/dev/null
cmake --build build --parallel "$(nproc)" --target $targets
paths=""
for t in $targets; do
  # (Not the copy that the downstream test installs under build/tests/downstream.)
  p=$(find build -type f -name "$t" -perm -u+x -not -path "*/CMakeFiles/*" -not -path "build/tests/downstream/*" | head -1)
  if [ -z "$p" ]; then
    echo "make_bundle: no executable named $t under build/" >&2
    exit 1
  fi
  paths="$paths $p"
done
rm -rf .bundle
../shared/tools/bundle-for-device .bundle $paths
strip .bundle/bin/*
mkdir -p .device
tar cf - .bundle | xz -9 -T"$(nproc)" >.device/bundle.tar.xz
echo "make_bundle: .device/bundle.tar.xz, $(du -h .device/bundle.tar.xz | cut -f1) (carry it with the data)"
