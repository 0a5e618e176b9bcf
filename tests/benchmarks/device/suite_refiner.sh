# Suite E: the refiner's time against its effect, for the graph size (max_neighbors) and the iteration count:
# refine_benchmark (synthetic street, 1226x370 and two coarser levels) for the time, and the PatchMatch
# benchmark with the refiner on KITTI 04 (51 frames, configs/kitti.yaml + the refine: keys) for the quality.
# Configs are written to $OUT/cfg.
C="$OUT/cfg"
mkdir -p "$C"
P="$B patch_match_benchmark --backend cuda --quiet --refine"
for nb in 20 16 12 8; do
  for it in 60 40 30; do
    n=nb${nb}_it$it
    { cat configs/kitti.yaml; echo "refine:"; echo "  max_neighbors: $nb"; echo "  num_iterations: $it"; } >"$C/$n.yaml"
    run refine_$n 60 $B refine_benchmark --backend cuda --config "$C/$n.yaml" --json "$OUT/json/refine_$n.json"
    run pm_$n 120 $P --config "$C/$n.yaml" --json "$OUT/json/pm_$n.json"
  done
done
