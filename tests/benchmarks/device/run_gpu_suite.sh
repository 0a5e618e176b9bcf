#!/bin/sh
# Runs on the GPU machine over a copy of the working tree with .bundle (executables + libraries) and .devdata
# (pack_kitti.py output) carried: the CUDA tests and the benchmarks, logs and JSON under $OUT.
#   tests/benchmarks/device/run_gpu_suite.sh [SUITE]
set -u
B=./.bundle/run
OUT=${OUT:-/tmp/out}
mkdir -p "$OUT/json"
export URBANMVS_DATA=$PWD/.devdata
LOG="$OUT/log.txt"
run() {  # name timeout command... (run_ prefixes: the suites' own variables stay theirs)
  run_name=$1; run_t=$2; shift 2
  echo "=== $run_name: $*" | tee -a "$LOG"
  run_start=$(date +%s)
  timeout "$run_t" "$@" >>"$LOG" 2>&1; run_rc=$?
  echo "=== $run_name: rc=$run_rc, $(( $(date +%s) - run_start )) s" | tee -a "$LOG"
}
timed() {  # name timeout command...: wall, user and system seconds of the command and its children
  timed_name=$1; timed_t=$2; shift 2
  run "$timed_name" "$timed_t" python3 -c '
import resource, subprocess, sys, time
t = time.time(); rc = subprocess.call(sys.argv[1:]); wall = time.time() - t
r = resource.getrusage(resource.RUSAGE_CHILDREN)
print("host time: wall %.2f s, user %.2f s, system %.2f s, peak RSS %.0f MiB, rc %d" % (wall, r.ru_utime, r.ru_stime, r.ru_maxrss / 1024.0, rc))
sys.exit(rc)' "$@"
}
nvidia-smi --query-gpu=name,memory.total,driver_version,clocks.max.sm --format=csv | tee -a "$LOG"
SAN=$(command -v compute-sanitizer || ls /usr/local/cuda*/bin/compute-sanitizer 2>/dev/null | head -1)
. "$(dirname "$0")/suite_${1:-default}.sh"
tar czf "$OUT/json.tgz" -C "$OUT" json
grep -E "^===|per frame|^mean|^all 3|^lidar|^none" "$LOG" | tail -80
