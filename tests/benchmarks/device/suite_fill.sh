# Suite F: the seeded chain with the LiDAR fallback's gaps filled along the image's edges (issue 13): the
# fallback rules scored after one PatchMatch run (seed_fallback_benchmark, 5 % of each scan), the seed study with
# configs/kitti.yaml as committed (5 % and 50 % of each scan, one accumulated neighbour), and the same 5 % study
# with the linear interpolation as the fallback (seeds.lidar.fill.reach_deg 0), side by side. Runs on the sets
# present under .devdata (pack_kitti.py output; both together exceed what one call can carry).
F="$B seed_fallback_benchmark"
U="$B urbanmvs-gpu"
D04=kitti_odometry_04
D13=kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync
{ cat configs/kitti.yaml; printf 'seeds:\n  lidar:\n    fill:\n      reach_deg: 0\n'; } >"$OUT/linear.yaml"
{ cat configs/kitti.yaml; printf 'seeds:\n  lidar:\n    accumulate_frames: 1\n'; } >"$OUT/acc1.yaml"
for D in $D04 $D13; do
  [ -d .devdata/$D ] || continue
  S=$(basename $D)
  run fb_${S}_5 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --json "$OUT/json/fb_${S}_5.json"
  run study_${S}_5 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 0,100,300,1000,all --seed-fraction 0.05 --out "$OUT/json/study_${S}_5" --quiet
  run study_${S}_5_linear 300 $U seed-study .devdata/$D --config "$OUT/linear.yaml" --backend cuda --providers lidar --counts 300,all --seed-fraction 0.05 --out "$OUT/json/study_${S}_5_linear" --quiet
  run study_${S}_50 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 1000,all --seed-fraction 0.5 --out "$OUT/json/study_${S}_50" --quiet
  run study_${S}_acc1 300 $U seed-study .devdata/$D --config "$OUT/acc1.yaml" --backend cuda --providers lidar --counts all --seed-fraction 0.05 --out "$OUT/json/study_${S}_acc1" --quiet
done
for f in "$OUT"/json/*/seed_study.csv; do echo "# $f"; cat "$f"; done > "$OUT/all_studies.csv"
grep -A40 '^seed fallback' "$OUT/log.txt" | grep -v '^\[' > "$OUT/fallback_tables.txt"
cat "$OUT/all_studies.csv" "$OUT/fallback_tables.txt"
# Stereo seeds (SGBM, its holes filled along the image's edges) where the pack has the right images.
if [ -d .devdata/$D04/image_3 ]; then
  run study_${D04}_stereo 300 $U seed-study .devdata/$D04 --config configs/kitti.yaml --backend cuda --providers stereo --counts all --seed-fraction 0.05 --out "$OUT/json/study_${D04}_stereo" --quiet
  for f in "$OUT"/json/study_${D04}_stereo/seed_study.csv; do echo "# $f"; cat "$f"; done
fi
