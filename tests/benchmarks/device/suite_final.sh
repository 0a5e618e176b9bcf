# Suite F: the record of configs/kitti.yaml as committed: the backend tests, the refiner's time (its
# defaults and kitti.yaml's refine: section), the PatchMatch benchmark with and without the refiner (and the
# refiner's defaults for comparison), the 5 % LiDAR seed criterion and the seed-count sweep, the ablation and a
# full reconstruction. Data: pack_kitti.py --keep-colmap.
run mvs_cuda_test 240 $B mvs_cuda_test
run refine_cuda_test 120 $B refine_cuda_test
run refine_bench_default 60 $B refine_benchmark --backend cuda --json "$OUT/json/refine_default.json"
run refine_bench_kitti 60 $B refine_benchmark --backend cuda --config configs/kitti.yaml --json "$OUT/json/refine_kitti.json"
for it in 40 60 80; do  # kitti.yaml's graph with other iteration counts
  sed "s/^  num_iterations: .*/  num_iterations: $it/" configs/kitti.yaml >"$OUT/ref_it$it.yaml"
  run refine_bench_it$it 60 $B refine_benchmark --backend cuda --config "$OUT/ref_it$it.yaml" --json "$OUT/json/refine_it$it.json"
done
P="$B patch_match_benchmark --backend cuda --quiet"
run pm_kitti_ref_it40 120 $P --config "$OUT/ref_it40.yaml" --refine --json "$OUT/json/pm_kitti_ref_it40.json"
run pm_kitti_ref 120 $P --config configs/kitti.yaml --refine --json "$OUT/json/pm_kitti_ref.json"
run pm_kitti 120 $P --config configs/kitti.yaml --json "$OUT/json/pm_kitti.json"
sed -e 's/^  max_neighbors: .*/  max_neighbors: 20/' -e 's/^  num_iterations: .*/  num_iterations: 60/' configs/kitti.yaml >"$OUT/ref_default.yaml"
run pm_kitti_ref_default 120 $P --config "$OUT/ref_default.yaml" --refine --json "$OUT/json/pm_kitti_ref_default.json"
run pm_kitti_ref_geom2 120 $P --config configs/kitti.yaml --refine --set num_geom_iterations=2 --json "$OUT/json/pm_kitti_ref_geom2.json"
run pm_kitti_ref_geom2_lrep0.3 120 $P --config configs/kitti.yaml --refine --set num_geom_iterations=2,lambda_rep=0.3 --json "$OUT/json/pm_kitti_ref_geom2_lrep03.json"
run pm_paper 120 $P --json "$OUT/json/pm_paper.json"
run pm_paper_ref 120 $P --refine --json "$OUT/json/pm_paper_ref.json"
D=.devdata/kitti_odometry_04
U="$B urbanmvs-gpu"
run seeds_lidar5 180 $U seed-study $D --config configs/kitti.yaml --backend cuda --providers lidar --counts 0,all --seed-fraction 0.05 --out "$OUT/json/seeds_lidar5" --quiet
run seed_study 300 $U seed-study $D --config configs/kitti.yaml --backend cuda --providers lidar,keypoints --counts 0,100,1000,10000,all --out "$OUT/json/seed_study" --quiet
run ablation 240 $U ablation $D --config configs/kitti.yaml --out "$OUT/RESULTS.md" --json "$OUT/json/ablation.json" --quiet
run reconstruct 120 $U reconstruct $D --config configs/kitti.yaml --backend cuda --out /tmp/map04
