# Suite S: what a seeded run keeps of its seeds (issue 13) on odometry 04 and drive 0013: the seed
# fallback's settings scored after one PatchMatch run each (seed_fallback_benchmark), then the seed study
# with settings in the pipeline. Data: pack_kitti.py of odometry 04 and the drive 0013 copy as it is.
#   SEED_SETS       dataset folders under .devdata (default: both)
#   SEED_FALLBACKS  cost:views pairs for the seed study (default 2.0:2)
#   SEED_BENCH      0 skips the benchmark
F="$B seed_fallback_benchmark"
U="$B urbanmvs-gpu"
SETS=${SEED_SETS:-"kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync"}
if [ "${SEED_BENCH:-1}" != 0 ]; then
  for D in $SETS; do
    S=$(basename $D)
    run fb_${S}_5 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --json "$OUT/json/fb_${S}_5.json"
    run fb_${S}_50 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.5 --json "$OUT/json/fb_${S}_50.json"
    run fb_${S}_5_300 200 $F .devdata/$D --config configs/kitti.yaml --backend cuda --quiet --seed-fraction 0.05 --count 300 --json "$OUT/json/fb_${S}_5_300.json"
  done
fi
for CV in ${SEED_FALLBACKS:-2.0:2}; do
  C=${CV%%:*}; V=${CV##*:}
  sed -e "/^  seed_fallback_cost:/d" -e "/^  seed_fallback_views:/d" \
      -e "s/^  seed_prior_weight: \(.*\)/  seed_prior_weight: \1\n  seed_fallback_cost: $C\n  seed_fallback_views: $V/" configs/kitti.yaml >"$OUT/fb_$CV.yaml"
  for D in $SETS; do
    S=$(basename $D)
    run study_${S}_$CV 300 $U seed-study .devdata/$D --config "$OUT/fb_$CV.yaml" --backend cuda --providers lidar --counts 0,300,1000,all --seed-fraction 0.05 --out "$OUT/json/study_${S}_$CV" --quiet
  done
done
