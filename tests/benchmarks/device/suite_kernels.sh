# Suite K: variants of the PatchMatch kernels side by side (issue 15). Every patch_match_benchmark_<variant>
# (add_variant.sh) against patch_match_benchmark (the current code), configs/kitti.yaml with the refiner on
# odometry 04, two rounds in alternating order; the CUDA agreement test of each variant; the current code
# with 8 streams; a reconstruct run and a benchmark run with --timeline; Nsight Compute on the update kernel
# of the current code and of each variant (one launch per level, one stream). Data: pack_kitti.py.
VARIANTS=$(cd .bundle/bin && ls patch_match_benchmark_* 2>/dev/null | sed 's/^patch_match_benchmark_//')
PM="--backend cuda --quiet --config configs/kitti.yaml --refine"
pm() {  # name binary extra...
  n=$1; b=$2; shift 2
  run "$n" 150 $B "$b" $PM --json "$OUT/json/$n.json" "$@"
}
pm pm_current_1 patch_match_benchmark --timeline "$OUT/json/pm_current_timeline.json"
for v in $VARIANTS; do pm pm_${v}_1 patch_match_benchmark_$v; done
# VARIANT_TESTS: the variants whose mvs_cuda_test runs (default all; one that changes no arithmetic can skip it).
# QUICK=1: no 8-stream run, reconstruct run or Nsight Compute.
for v in ${VARIANT_TESTS-$VARIANTS}; do run mvs_cuda_test_$v 240 $B mvs_cuda_test_$v; done
for v in $VARIANTS; do pm pm_${v}_2 patch_match_benchmark_$v; done
pm pm_current_2 patch_match_benchmark
[ -n "${QUICK:-}" ] || pm pm_current_streams8 patch_match_benchmark --streams 8
if [ -z "${QUICK:-}" ]; then
  rm -rf /tmp/map_tl
  run reconstruct_04_timeline 200 $B urbanmvs-gpu reconstruct .devdata/kitti_odometry_04 --config configs/kitti.yaml \
    --backend cuda --out /tmp/map_tl --timeline "$OUT/json/reconstruct_04_timeline.json"
fi
NCU=$(command -v ncu || ls /usr/local/cuda*/bin/ncu /opt/nvidia/nsight-compute/*/ncu 2>/dev/null | head -1)
if [ -n "$NCU" ] && [ -z "${QUICK:-}" ]; then
  for b in patch_match_benchmark $(for v in $VARIANTS; do echo patch_match_benchmark_$v; done); do
    run ncu_$b 150 $NCU --section SpeedOfLight --section Occupancy --section LaunchStats --section MemoryWorkloadAnalysis \
      --metrics l1tex__t_bytes_pipe_lsu_mem_local_op_ld.sum,l1tex__t_bytes_pipe_lsu_mem_local_op_st.sum \
      -k regex:UpdateKernel --launch-skip 4 --launch-count 1 --filter-mode per-launch-config \
      $B $b --backend cuda --quiet --config configs/kitti.yaml --refine --streams 1 --frames 0:4
  done
fi
grep -E "^=== .*rc=|^\[  (PASSED|FAILED)|^per frame|^first frame|^timeline|^  [a-z ]+ +[0-9]+ " "$LOG" | tail -60
grep -E "^  [A-Za-z_:<>]*UpdateKernel|Duration|Registers Per|Achieved Occupancy|Theoretical Occupancy|L1/TEX Hit|L2 Hit|Local|local_op|Block Limit" "$LOG" | tail -80
