# Suite M: the map side of `reconstruct` (issue 15). urbanmvs-gpu reconstruct on odometry 04 with configs/kitti.yaml,
# the current build and .bundle/bin/urbanmvs-gpu-before (an earlier build) alternately, twice each, timed with
# their CPU time and with --timeline; checksums of every run's exported tiles (the same map from both); the
# current build with the earlier checkpoint schedule (every 10 frames); fusion_map_benchmark at KITTI size on
# the machine's cores. Data: pack_kitti.py of odometry 04.
D=.devdata/kitti_odometry_04
R="reconstruct $D --config configs/kitti.yaml --backend cuda --quiet"
for k in 1 2; do
  for build in urbanmvs-gpu-before urbanmvs-gpu; do
    [ -x .bundle/bin/$build ] || continue
    rm -rf /tmp/m_${build}_$k
    timed ${build}_$k 200 $B $build $R --out /tmp/m_${build}_$k --timeline "$OUT/json/tl_${build}_$k.json"
  done
done
rm -rf /tmp/m_every10
timed every10 200 $B urbanmvs-gpu $R --out /tmp/m_every10 --checkpoint-every 10 --checkpoint-seconds 0 \
  --timeline "$OUT/json/tl_every10.json"
for d in /tmp/m_*; do
  echo "checksum $d: export $(cd $d && find export -type f | sort | xargs cat | md5sum | cut -c1-12)" \
    "tiles $(cd $d && find tiles -type f | sort | xargs cat | md5sum | cut -c1-12)" | tee -a "$LOG"
done
run fusion_map 300 $B fusion_map_benchmark --frames 200 --width 1242 --height 375 --budget-mb 512 \
  --report-every 100 --json "$OUT/json/fusion_map.json"
grep -E "^=== .*rc=|host time|^checksum|^timeline|^  [a-z ]+ +[0-9]+ |busy per|time per frame|^fusion|^map insert|^total" "$LOG" | tail -90
