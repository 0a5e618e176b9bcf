# Suite S: what a seeded run keeps of its seeds (issue 13) on odometry 04 and drive 0013: the seed
# fallback's settings scored after one PatchMatch run each (seed_fallback_benchmark), then the seed study
# with the settings in the pipeline. Data: pack_kitti.py of odometry 04 and the drive 0013 copy as it is.
F="$B seed_fallback_benchmark"
U="$B urbanmvs-gpu"
for D in kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59; do
  S=${D%%_f0-59}
  run fb_${S}_5 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --json "$OUT/json/fb_${S}_5.json"
  run fb_${S}_50 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.5 --json "$OUT/json/fb_${S}_50.json"
  run fb_${S}_5_300 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --count 300 --json "$OUT/json/fb_${S}_5_300.json"
done
for V in 1 2; do
  sed "s/^  seed_prior_weight: 8.0/  seed_prior_weight: 8.0\n  seed_fallback_cost: 2.0\n  seed_fallback_views: $V/" configs/kitti.yaml >"$OUT/fb_views$V.yaml"
  for D in kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59; do
    S=${D%%_f0-59}
    run study_${S}_views${V} 300 $U seed-study .devdata/$D --config "$OUT/fb_views$V.yaml" --backend cuda --providers lidar --counts 0,300,1000,all --seed-fraction 0.05 --out "$OUT/json/study_${S}_v$V" --quiet
  done
done
run mvs_cuda_test 120 $B mvs_cuda_test
