# Suite Y: the unseeded pipeline on the highway (odometry 04) and the city (drive 0013, frames 0-59) with
# configs/kitti.yaml and the refiner, as committed and with patch_match keys changed (issue 14). Data:
# pack_kitti.py of odometry 04 and the drive 0013 copy as it is.
#   CITY_VARIANTS  "name=key:value;key:value name2=..." (default below); "base" = kitti.yaml as it is
#   CITY_SETS      the sets to run (default both)
#   CITY_TESTS     0 skips mvs_cuda_test (run last)
P="$B patch_match_benchmark --backend cuda --quiet --config configs/kitti.yaml --refine"
SETS=${CITY_SETS:-"kitti_odometry_04 kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync"}
for V in ${CITY_VARIANTS:-base}; do
  name=${V%%=*}
  keys=$(echo "${V#*=}" | tr ';:' ',=')
  for D in $SETS; do
    S=$(basename $D)
    if [ "$name" = base ]; then
      run pm_${S}_$name 150 $P --sequence $D --json "$OUT/json/pm_${S}_$name.json"
    else
      run pm_${S}_$name 150 $P --sequence $D --set "$keys" --json "$OUT/json/pm_${S}_$name.json"
    fi
  done
done
[ "${CITY_TESTS:-1}" = 0 ] || run mvs_cuda_test 150 $B mvs_cuda_test
