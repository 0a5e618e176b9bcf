# Suite D: the seed study with configs/kitti.yaml as committed (issue 13): LiDAR at 5 % (100, 300, 1000, all seeds per
# frame) and 50 % of each scan, one accumulated neighbour, and stereo seeds where the pack has the right images.
# Runs on the sets present under .devdata.
U="$B urbanmvs-gpu"
for D in kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync; do
  [ -d .devdata/$D ] || continue
  S=$(basename $D)
  run s5_$S 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 100,300,1000,all --seed-fraction 0.05 --out "$OUT/json/s5_$S" --quiet
  run s50_$S 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 1000,all --seed-fraction 0.5 --out "$OUT/json/s50_$S" --quiet
  { cat configs/kitti.yaml; printf 'seeds:\n  lidar:\n    accumulate_frames: 1\n'; } >"$OUT/acc1.yaml"
  run acc1_$S 300 $U seed-study .devdata/$D --config "$OUT/acc1.yaml" --backend cuda --providers lidar --counts all --seed-fraction 0.05 --out "$OUT/json/acc1_$S" --quiet
  [ -d .devdata/$D/image_3 ] && run stereo_$S 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers stereo --counts all --seed-fraction 0.05 --out "$OUT/json/stereo_$S" --quiet
done
# The fallback's rules scored after one PatchMatch run (5 % of each scan, all seeds).
for D in kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync; do
  [ -d .devdata/$D ] || continue
  S=$(basename $D)
  run fb_$S 200 $B seed_fallback_benchmark .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --json "$OUT/json/fb_$S.json"
done
for f in "$OUT"/json/*/seed_study.csv; do echo "# $f"; cat "$f"; done > "$OUT/all_studies.csv"
grep -A40 '^seed fallback' "$OUT/log.txt" | grep -v '^\[' > "$OUT/fallback_tables.txt"
