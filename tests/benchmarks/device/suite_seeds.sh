# Suite S: what a seeded run keeps of its seeds (issue 13) on odometry 04 and drive 0013: the seed
# fallback's settings scored after one PatchMatch run each (seed_fallback_benchmark), then the seed study
# with configs/kitti.yaml as committed (LiDAR at 5 % and 50 % of each scan, tracked keypoints). Data:
# pack_kitti.py of odometry 04 and the drive 0013 copy as it is.
#   SEED_SETS   dataset folders under .devdata (default: both)
#   SEED_BENCH  0 skips the benchmark; SEED_BASE 0 skips the studies with configs/kitti.yaml as it is
F="$B seed_fallback_benchmark"
U="$B urbanmvs-gpu"
SETS=${SEED_SETS:-"kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync"}
for D in $SETS; do
  S=$(basename $D)
  if [ "${SEED_BENCH:-1}" != 0 ]; then
    run fb_${S}_5 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --json "$OUT/json/fb_${S}_5.json"
  fi
  [ "${SEED_BASE:-1}" != 0 ] || continue
  run study_${S}_5 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 0,100,300,1000,all --seed-fraction 0.05 --out "$OUT/json/study_${S}_5" --quiet
  run study_${S}_50 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 1000,all --seed-fraction 0.5 --out "$OUT/json/study_${S}_50" --quiet
  run study_${S}_kp 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers tracked_keypoints --counts all --seed-fraction 0.05 --out "$OUT/json/study_${S}_kp" --quiet
done
# Accumulated LiDAR (SEED_ACCUMULATE="1 2": seeds.lidar.accumulate_frames), 5 % of each scan, all seeds.
for K in ${SEED_ACCUMULATE:-}; do
  { cat configs/kitti.yaml; printf 'seeds:\n  lidar:\n    accumulate_frames: %s\n' "$K"; } >"$OUT/acc$K.yaml"
  for D in $SETS; do
    S=$(basename $D)
    run study_${S}_acc$K 300 $U seed-study .devdata/$D --config "$OUT/acc$K.yaml" --backend cuda --providers lidar --counts all --seed-fraction 0.05 --out "$OUT/json/study_${S}_acc$K" --quiet
  done
done
