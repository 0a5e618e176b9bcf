# Suite A: backend tests of PatchMatch and the refiner, the refiner benchmark, and the PatchMatch benchmark
# with and without the refiner (paper parameters and configs/kitti.yaml), plus a half-resolution sweep of the
# CPU KITTI test's setting (mvs_kitti_test: frames 8-16 at half resolution).
run mvs_cuda_test 240 $B mvs_cuda_test
run refine_cuda_test 240 $B refine_cuda_test
run refine_benchmark 240 $B refine_benchmark --backend cuda --json "$OUT/json/refine.json"
P="$B patch_match_benchmark --backend cuda --quiet"
run pm_paper 120 $P --json "$OUT/json/pm_paper.json"
run pm_paper_ref 120 $P --refine --json "$OUT/json/pm_paper_ref.json"
run pm_kitti 120 $P --config configs/kitti.yaml --json "$OUT/json/pm_kitti.json"
run pm_kitti_ref 120 $P --config configs/kitti.yaml --refine --json "$OUT/json/pm_kitti_ref.json"
run pm_kitti_geom3_ref 120 $P --config configs/kitti.yaml --refine --set geom_pass_iterations=3 --json "$OUT/json/pm_kitti_geom3_ref.json"
run pm_kitti_ref_1stream 200 $P --config configs/kitti.yaml --refine --streams 1 --json "$OUT/json/pm_kitti_ref_1stream.json"
H0="$P --config configs/kitti.yaml --downscale 1"
H="$H0 --frames 8:16"
run half 60 $H --json "$OUT/json/half.json"
run half_ref 60 $H --refine --json "$OUT/json/half_ref.json"
run half_geom3 60 $H --set geom_pass_iterations=3 --json "$OUT/json/half_geom3.json"
run half_ngeom3 60 $H --set num_geom_iterations=3 --json "$OUT/json/half_ngeom3.json"
run half_all 60 $H0 --json "$OUT/json/half_all.json"
run half_all_ref 60 $H0 --refine --json "$OUT/json/half_all_ref.json"
run pm_exact_memcheck 150 env LD_LIBRARY_PATH=$PWD/.bundle/lib "$SAN" --tool memcheck --print-limit 10 ./.bundle/bin/patch_match_benchmark --backend cuda --quiet --frames 0:3 --set cuda_exact_arithmetic=true
