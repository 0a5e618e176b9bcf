# Suite A: backend tests of PatchMatch and the refiner, the refiner benchmark, and the PatchMatch benchmark
# with and without the refiner (paper parameters and configs/kitti.yaml). Data: pack_kitti.py without COLMAP.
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
run pm_exact_memcheck 300 env LD_LIBRARY_PATH=$PWD/.bundle/lib "$SAN" --tool memcheck --print-limit 10 ./.bundle/bin/patch_match_benchmark --backend cuda --quiet --frames 0:4 --set cuda_exact_arithmetic=true
