#!/bin/sh
# Adds a build of the working tree as a variant to the bundle that make_bundle.sh made: builds the targets
# statically as make_bundle.sh does, copies each to .bundle/bin/TARGET_SUFFIX (stripped; the libraries in
# .bundle/lib are the same), repacks .device/bundle.tar.xz and configures build/ back to shared linking.
#   sh tests/benchmarks/device/make_bundle.sh ...           # the current code
#   (change the code)
#   sh tests/benchmarks/device/add_variant.sh SUFFIX TARGET ...
# suite_kernels.sh then runs every patch_match_benchmark_SUFFIX beside patch_match_benchmark.
set -eu
cd "$(dirname "$0")/../../.."
[ $# -ge 2 ] || { sed -n 2,7p "$0"; exit 2; }
suffix=$1; shift
[ -d .bundle/bin ] || { echo "add_variant: no .bundle (run make_bundle.sh first)" >&2; exit 1; }
restore() { cmake -S . -B build -DURBANMVS_STATIC_DEPS=OFF >/dev/null; }
trap restore EXIT
cmake -S . -B build -DURBANMVS_STATIC_DEPS=ON >/dev/null
cmake --build build --parallel "$(nproc)" --target "$@"
for t in "$@"; do
  p=$(find build -type f -name "$t" -perm -u+x -not -path "*/CMakeFiles/*" -not -path "build/tests/downstream/*" | head -1)
  [ -n "$p" ] || { echo "add_variant: no executable named $t under build/" >&2; exit 1; }
  missing=$(ldd "$p" | awk '/=> \//{print $1}' | while read -r lib; do
    case "$lib" in linux-vdso*|ld-linux*|libc.so*|libm.so*|libmvec*|libpthread*|libdl.so*|librt.so*|libstdc++*|libgcc_s*|libcuda.so*|libnvidia*) ;;
      *) [ -e ".bundle/lib/$lib" ] || echo "$lib" ;; esac; done)
  [ -z "$missing" ] || { echo "add_variant: $t needs libraries the bundle lacks: $missing" >&2; exit 1; }
  cp -L "$p" ".bundle/bin/${t}_$suffix"
  strip ".bundle/bin/${t}_$suffix"
done
tar cf - .bundle | xz -9 -T"$(nproc)" >.device/bundle.tar.xz
echo "add_variant: ${suffix}: $*; .device/bundle.tar.xz $(du -h .device/bundle.tar.xz | cut -f1)"
