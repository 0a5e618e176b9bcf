# Suite C: the backend tests, then tuning runs on KITTI 04 (full resolution, 51 frames, all with the refiner
# unless named otherwise): refiner iterations (time vs quality), the geometric and depth-normal consistency
# weights, the schedule, and the seed prior with 5 % LiDAR seeds; last, the paper's ablation.
# Sweep configs are written to $OUT/cfg: configs/kitti.yaml plus the swept keys. Data: pack_kitti.py
# --keep-colmap.
C="$OUT/cfg"
mkdir -p "$C"
cfg() {  # name line...: configs/kitti.yaml (its last section is patch_match:) plus the lines
  n=$1; shift
  { cat configs/kitti.yaml; for l in "$@"; do echo "$l"; done; } >"$C/$n.yaml"
}
run mvs_cuda_test 240 $B mvs_cuda_test
run refine_cuda_test 120 $B refine_cuda_test
P="$B patch_match_benchmark --backend cuda --quiet"
run pm_kitti_ref 120 $P --config configs/kitti.yaml --refine --json "$OUT/json/pm_kitti_ref.json"
run pm_kitti 120 $P --config configs/kitti.yaml --json "$OUT/json/pm_kitti.json"
D=.devdata/kitti_odometry_04
U="$B urbanmvs-gpu seed-study $D --backend cuda --providers lidar --counts 0,all --seed-fraction 0.05 --quiet"
run seeds5 120 $U --config configs/kitti.yaml --out "$OUT/json/seeds5"
for it in 20 30 60; do
  run refine_bench_it$it 60 $B refine_benchmark --backend cuda --iterations $it --json "$OUT/json/refine_it$it.json"
done
for it in 20 30; do
  cfg ref_it$it "refine:" "  num_iterations: $it"
  run pm_ref_it$it 120 $P --config "$C/ref_it$it.yaml" --refine --json "$OUT/json/pm_ref_it$it.json"
done
cfg ref_lambda5 "refine:" "  lambda: 5.0"
cfg ref_lambda10 "refine:" "  lambda: 10.0"
cfg ref_gamma3 "refine:" "  gamma: 3.0"
cfg ref_gamma8 "refine:" "  gamma: 8.0"
for c in ref_lambda5 ref_lambda10 ref_gamma3 ref_gamma8; do
  run pm_$c 120 $P --config "$C/$c.yaml" --refine --json "$OUT/json/pm_$c.json"
done
for s in lambda_cons=0.03 lambda_cons=0.3 lambda_cons=1.0 tau=3 tau=8 lambda_rep=0.1 lambda_rep=0.4 \
  geom_pass_iterations=2 num_geom_iterations=3 num_photo_iterations=4 num_planar_iterations=4 \
  detail_margin=0.05 detail_margin=0.2 prior_sigma_angle_deg=10 sigma_color=6 good_threshold=0.6; do
  run pm_$s 120 $P --config configs/kitti.yaml --refine --set $s --json "$OUT/json/pm_$s.json"
done
for w in 2 8; do
  cfg sw$w "  seed_prior_weight: $w"
  run seeds5_sw$w 120 $U --config "$C/sw$w.yaml" --out "$OUT/json/seeds5_sw$w"
done
run ablation 240 $B urbanmvs-gpu ablation $D --config configs/kitti.yaml --out "$OUT/RESULTS.md" --json "$OUT/json/ablation.json" --quiet
