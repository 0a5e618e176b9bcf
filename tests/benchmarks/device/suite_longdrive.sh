# Suite L: a long drive (issue 15: RSS flat in the sequence length, frames per second along the way). The synthetic
# street at KITTI resolution, LONG_FRAMES frames (default 1000), rendered on the GPU machine's cores, reconstructed
# with configs/kitti.yaml; the timeline samples the resident memory after every fused frame, the progress lines
# give frames per second along the way. No data needed.
N=${LONG_FRAMES:-1000}
# First, where odometry 04 is packed: the same map with checkpoints by time and every 10 frames (one digest per
# tile of its file's content; the file names carry the generation of the write).
digest() { (cd "$1/tiles" && for f in *.umvc; do echo "$(echo "$f" | sed 's/_g[0-9]*//') $(md5sum <"$f" | cut -c1-12)"; done) | LC_ALL=C sort | md5sum | cut -c1-12; }
if [ -d .devdata/kitti_odometry_04 ] && [ -z "${LONG_ONLY:-}" ]; then
  for s in "--checkpoint-seconds 30" "--checkpoint-every 10 --checkpoint-seconds 0" "--checkpoint-every 1 --checkpoint-seconds 0"; do
    rm -rf /tmp/m04
    run "m04 $s" 200 $B urbanmvs-gpu reconstruct .devdata/kitti_odometry_04 --config configs/kitti.yaml --backend cuda \
      --quiet --out /tmp/m04 $s
    echo "tiles digest ($s): $(digest /tmp/m04), $(ls /tmp/m04/tiles | wc -l) files" | tee -a "$LOG"
  done
fi
rm -rf /tmp/long /tmp/long_map
run simulate 300 $B urbanmvs-gpu simulate /tmp/long --frames "$N" --supersampling 1 --keypoints 0 --no-lidar --grey
# kitti.yaml reads the scans (dataset.load_scans); the street is rendered without them.
sed 's/load_scans: true/load_scans: false/' configs/kitti.yaml >/tmp/kitti_no_scans.yaml
timed long_drive "${LONG_SECONDS:-480}" $B urbanmvs-gpu reconstruct /tmp/long --config /tmp/kitti_no_scans.yaml \
  --backend cuda --out /tmp/long_map --timeline "$OUT/json/tl_long.json"
du -sh /tmp/long_map | tee -a "$LOG"
grep -E "^=== .*rc=|tiles digest|host time|reconstruct \[|frames/s|^timeline|^  [a-z ]+ +[0-9]+ |busy per|resident|time per frame|reconstructed" "$LOG" | tail -60
