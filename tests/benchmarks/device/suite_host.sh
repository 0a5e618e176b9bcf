# Suite H: the host's share of a GPU run (issue 15: host CPU time per frame below the wall time). The CUDA
# agreement tests, then `urbanmvs-gpu reconstruct` with configs/kitti.yaml twice on each set present under
# .devdata, timed with its CPU time (user + system, from the kernel's accounting of the child), and the same
# with .bundle/bin/urbanmvs-gpu-before where the bundle carries an earlier build; then patch_match_benchmark
# (quality and time of the same build) on odometry 04, and with one stream on its first 11 frames.
run mvs_cuda_test 300 $B mvs_cuda_test
run refine_cuda_test 300 $B refine_cuda_test
for D in kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync; do
  [ -d .devdata/$D ] || continue
  S=$(basename $D)
  for build in urbanmvs-gpu urbanmvs-gpu-before; do
    [ -x .bundle/bin/$build ] || continue
    for k in 1 2; do
      rm -rf /tmp/map_host
      timed "host_${build}_${S}_$k" 200 $B $build reconstruct .devdata/$D --config configs/kitti.yaml --backend cuda --out /tmp/map_host
    done
  done
done
if [ -d .devdata/kitti_odometry_04 ]; then
  run pm_kitti 300 $B patch_match_benchmark --backend cuda --config configs/kitti.yaml --refine --quiet --json "$OUT/json/pm_kitti.json"
  # One stream: the stages' times add up per frame (host work included).
  timed pm_kitti_1stream 300 $B patch_match_benchmark --backend cuda --config configs/kitti.yaml --refine --quiet --streams 1 --frames 0:10 --json "$OUT/json/pm_kitti_1stream.json"
fi
grep -E "^=== host|host time|frames in|per frame" "$LOG" | tail -40
