# Suite D: the geometric cost kept as the pixel's cost (the refiner's confidence), against the previous
# build (patch_match_benchmark_old in .bundle/bin, the photometric cost kept), on KITTI 04 (full resolution,
# 51 frames, with the refiner) for the geometric weights around configs/kitti.yaml; then the backend test,
# the 5 % LiDAR seed study with seed_prior_weight 8 and the ablation with the new build. Data: pack_kitti.py
# --keep-colmap.
C="$OUT/cfg"
mkdir -p "$C"
run mvs_cuda_test 240 $B mvs_cuda_test
for bin in patch_match_benchmark patch_match_benchmark_old; do
  P="$B $bin --backend cuda --quiet --config configs/kitti.yaml --refine"
  for s in tau=5 tau=8 tau=8,lambda_rep=0.3 tau=8,num_geom_iterations=3 tau=5,num_geom_iterations=3; do
    run ${bin}_$s 120 $P --set $s --json "$OUT/json/${bin}_$s.json"
  done
done
P="$B patch_match_benchmark --backend cuda --quiet --config configs/kitti.yaml"
run pm_new_noref_tau8 120 $P --set tau=8 --json "$OUT/json/pm_new_noref_tau8.json"
run pm_new_tau8_lambda_rep0.4 120 $P --refine --set tau=8,lambda_rep=0.4 --json "$OUT/json/pm_new_tau8_lrep0.4.json"
run pm_new_tau12 120 $P --refine --set tau=12 --json "$OUT/json/pm_new_tau12.json"
D=.devdata/kitti_odometry_04
{ cat configs/kitti.yaml; echo "  seed_prior_weight: 8"; } >"$C/sw8.yaml"
run seeds5_sw8 120 $B urbanmvs-gpu seed-study $D --backend cuda --providers lidar --counts 0,all --seed-fraction 0.05 --quiet --config "$C/sw8.yaml" --out "$OUT/json/seeds5_sw8"
run ablation 240 $B urbanmvs-gpu ablation $D --config configs/kitti.yaml --out "$OUT/RESULTS.md" --json "$OUT/json/ablation.json" --quiet
