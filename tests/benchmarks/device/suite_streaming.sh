# Suite S: frames read on demand and the parallel map side (issue 15). On odometry 04 (pack_kitti.py):
# urbanmvs-gpu reconstruct of the current build and of .bundle/bin/urbanmvs-gpu_before (an earlier build,
# add_variant.sh) alternately, twice each, timed with their CPU time and peak RSS, with --timeline, and one
# digest of every tile's content per run (the same map from both); fusion_map_benchmark of both builds at
# KITTI size on the machine's cores. Then a long drive: the synthetic street at 1242x375, LONG_FRAMES frames
# (default 2000), reconstructed by the current build with the timeline's resident-memory counter.
D=.devdata/kitti_odometry_04
R="reconstruct $D --config configs/kitti.yaml --backend cuda --quiet"
digest() { (cd "$1/tiles" && for f in *.umvc; do echo "$(echo "$f" | sed 's/_g[0-9]*//') $(md5sum <"$f" | cut -c1-12)"; done) | LC_ALL=C sort | md5sum | cut -c1-12; }
if [ -d "$D" ]; then
  for k in 1 2; do
    for build in urbanmvs-gpu_before urbanmvs-gpu; do
      [ -x .bundle/bin/$build ] || continue
      rm -rf /tmp/m_${build}_$k
      timed ${build}_$k 200 $B $build $R --out /tmp/m_${build}_$k --timeline "$OUT/json/tl_${build}_$k.json"
      echo "tiles digest ${build}_$k: $(digest /tmp/m_${build}_$k), $(ls /tmp/m_${build}_$k/tiles | wc -l) files" | tee -a "$LOG"
    done
  done
fi
for build in fusion_map_benchmark_before fusion_map_benchmark; do
  [ -x .bundle/bin/$build ] || continue
  run $build 300 $B $build --frames 200 --width 1242 --height 375 --budget-mb 512 --report-every 100 \
    --json "$OUT/json/$build.json"
done
N=${LONG_FRAMES:-2000}
rm -rf /tmp/long /tmp/long_map
timed simulate 300 $B urbanmvs-gpu simulate /tmp/long --frames "$N" --supersampling 1 --keypoints 0 --no-lidar --grey
# kitti.yaml reads the scans (dataset.load_scans); the street is rendered without them.
sed 's/load_scans: true/load_scans: false/' configs/kitti.yaml >/tmp/kitti_no_scans.yaml
timed long_drive "${LONG_SECONDS:-480}" $B urbanmvs-gpu reconstruct /tmp/long --config /tmp/kitti_no_scans.yaml \
  --backend cuda --out /tmp/long_map --timeline "$OUT/json/tl_long.json"
du -sh /tmp/long /tmp/long_map | tee -a "$LOG"
# The resident memory after every 100th fused frame, and the seconds since the first (frames per second).
python3 - "$OUT/json/tl_long.json" <<'PY' | tee -a "$LOG"
import json, sys
events = json.load(open(sys.argv[1]))
events = events["traceEvents"] if isinstance(events, dict) else events
rss = [e for e in events if e.get("ph") == "C" and e.get("name") == "resident MiB"]
t0 = rss[0]["ts"] if rss else 0
for k, e in enumerate(rss, 1):
    if k == 1 or k % 100 == 0 or k == len(rss):
        v = list(e["args"].values())[0]
        print("rss frame %5d: %7.1f MiB at %7.1f s" % (k, v, (e["ts"] - t0) / 1e6))
PY
grep -E "^=== .*rc=|tiles digest|host time|reconstruct \[|^timeline|^  [a-z ]+ +[0-9]+ |busy per|resident|time per frame|reconstructed|^fusion |^map insert|^total" "$LOG" | tail -90
