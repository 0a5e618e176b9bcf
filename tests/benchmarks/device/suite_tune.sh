# Suite C: tuning runs on KITTI 04 (full resolution, 51 frames): refiner iterations (time vs quality), the
# depth-normal consistency weight, and the seed prior with 5 % LiDAR seeds. Sweep configs: .carry/sweep/*.yaml
# (configs/kitti.yaml plus the swept keys). Data: pack_kitti.py without COLMAP.
run mvs_cuda_test 240 $B mvs_cuda_test
S=.carry/sweep
for it in 15 20 30 60; do
  run refine_bench_it$it 60 $B refine_benchmark --backend cuda --iterations $it --json "$OUT/json/refine_it$it.json"
done
P="$B patch_match_benchmark --backend cuda --quiet"
# Baselines on this card (the sweep may land on another card than earlier runs).
run pm_kitti 120 $P --config configs/kitti.yaml --json "$OUT/json/pm_kitti.json"
run pm_kitti_ref 120 $P --config configs/kitti.yaml --refine --json "$OUT/json/pm_kitti_ref.json"
for c in ref_it15 ref_it20 ref_it30 ref_it20_nb12; do
  run pm_$c 120 $P --config $S/$c.yaml --refine --json "$OUT/json/pm_$c.json"
done
run pm_kitti_nogc 120 $P --config configs/kitti.yaml --no-gc --json "$OUT/json/pm_kitti_nogc.json"
for c in lc0.03 lc0.3 lc1.0; do
  run pm_$c 120 $P --config $S/$c.yaml --json "$OUT/json/pm_$c.json"
done
D=.devdata/kitti_odometry_04
U="$B urbanmvs-gpu seed-study $D --backend cuda --providers lidar --counts all --seed-fraction 0.05 --quiet"
for c in sp0.02 sp0.15 sn0; do
  run seeds5_$c 120 $U --config $S/$c.yaml --out "$OUT/json/seeds5_$c"
done
