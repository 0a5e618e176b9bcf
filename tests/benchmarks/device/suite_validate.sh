# Suite V: configs/kitti.yaml on both sets through the CLI alone (urbanmvs-gpu; issues 13, 14, 15): the LiDAR seed
# study (5 % and 50 % of each scan, one accumulated neighbour), the stereo provider on odometry 04, a full
# reconstruction of each set (time per frame), and the unseeded run with kitti.yaml's keys changed one at a time
# (seed-study --counts 0: scored on 95 % of each scan). Data: pack_kitti.py --right of odometry 04 and the drive
# 0013 copy as it is.
#   VALIDATE_VARIANTS  "name=key:value;key:value ..." (patch_match keys; default below)
#   VALIDATE_STUDIES   0 runs the variants alone
#   Runs on the sets present under .devdata (both together exceed what one call can carry).
U="$B urbanmvs-gpu"
D04=kitti_odometry_04
D13=kitti_raw_2011_09_26_drive_0013_f0-59/2011_09_26/2011_09_26_drive_0013_sync
SETS=
for D in $D04 $D13; do [ -d .devdata/$D ] && SETS="$SETS $D"; done
for D in $SETS; do
  [ "${VALIDATE_STUDIES:-1}" != 0 ] || break
  S=$(basename $D)
  run rec_$S 200 $U reconstruct .devdata/$D --config configs/kitti.yaml --backend cuda --out /tmp/map_$S
  run study_${S}_5 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts 0,300,1000,all --seed-fraction 0.05 --out "$OUT/json/study_${S}_5" --quiet
  run study_${S}_50 300 $U seed-study .devdata/$D --config configs/kitti.yaml --backend cuda --providers lidar --counts all --seed-fraction 0.5 --out "$OUT/json/study_${S}_50" --quiet
  { cat configs/kitti.yaml; printf 'seeds:\n  lidar:\n    accumulate_frames: 1\n'; } >"$OUT/acc1.yaml"
  run study_${S}_acc1 300 $U seed-study .devdata/$D --config "$OUT/acc1.yaml" --backend cuda --providers lidar --counts all --seed-fraction 0.05 --out "$OUT/json/study_${S}_acc1" --quiet
done
[ ! -d .devdata/$D04 ] || [ "${VALIDATE_STUDIES:-1}" = 0 ] || run study_${D04}_stereo 300 $U seed-study .devdata/$D04 --config configs/kitti.yaml --backend cuda --providers stereo --counts all --seed-fraction 0.05 --out "$OUT/json/study_${D04}_stereo" --quiet
VARIANTS=${VALIDATE_VARIANTS:-paper=tau:2.0;lambda_rep:0.1;num_geom_iterations:2 tau2=tau:2.0 lrep01=lambda_rep:0.1 geom2=num_geom_iterations:2 src3=num_sources:3}
for V in $VARIANTS; do
  vname=${V%%=*}
  cp configs/kitti.yaml "$OUT/$vname.yaml"
  for kv in $(echo "${V#*=}" | tr ';' ' '); do
    k=${kv%%:*}; v=${kv#*:}
    if grep -q "^  $k:" "$OUT/$vname.yaml"; then
      sed -i "s/^  $k:.*/  $k: $v/" "$OUT/$vname.yaml"
    else
      sed -i "s/^patch_match:$/patch_match:\n  $k: $v/" "$OUT/$vname.yaml"
    fi
  done
  for D in $SETS; do
    S=$(basename $D)
    run v_${S}_$vname 150 $U seed-study .devdata/$D --config "$OUT/$vname.yaml" --backend cuda --providers lidar --counts 0 --seed-fraction 0.05 --out "$OUT/json/v_${S}_$vname" --quiet
  done
done
for f in "$OUT"/json/*/seed_study.csv; do echo "# $f"; cat "$f"; done > "$OUT/all_studies.csv"
