# KITTI odometry / raw recordings (camera 2, LiDAR for evaluation), on the GPU. Keys not given here keep the
# defaults of configs/default.yaml (the paper's parameters; that file documents every key).
dataset:
  camera: 2
  load_scans: true

patch_match:
  backend: cuda
  min_depth: 0.6     # protocol of docs/PROTOCOL.md
  max_depth: 96.0
  min_baseline: 0.05 # KITTI stops at traffic lights: frames closer than 5 cm are not used as sources
  # A stronger geometric term than the paper's (tau 2, lambda_rep 0.1, N_geom 2). Chosen on odometry 04 and
  # confirmed on drive 0013, where the paper's term is 0.03 AbsRel worse. lambda_rep 0.4 (from 0.2) pulls each
  # depth toward its sources' maps: the multi-view-consistent share grows on both sets (04 0.812 -> 0.828,
  # 0013 0.429 -> 0.468) at the same dense AbsRel (docs/BENCHMARKS.md, 2026-12-22).
  tau: 8.0
  lambda_rep: 0.4
  num_geom_iterations: 3
  # KITTI's LiDAR seeds are accurate (AbsRel 0.02): a seed gives way only to clearly better photometric
  # evidence (5 % of the scan as seeds, 51 frames on the GPU: the seeded AbsRel was 56 % of the unseeded
  # run's with the default weight 4, 47 % with 8; docs/BENCHMARKS.md).
  seed_prior_weight: 8.0
  # The road plane from the rig: KITTI's cameras sit 1.65 m above the road. The plane is one more
  # hypothesis of every pixel update, and no surface lies more than 0.5 m below it (a car that drives
  # ahead at the recording car's speed has no parallax and would otherwise land underground).
  # Chosen on drive 0013 and confirmed on odometry 04 (docs/BENCHMARKS.md, 2026-12-22).
  ground_height: 1.65
  ground_floor_tolerance: 0.5

# The refiner (the paper's Ref) with a sparser graph than its defaults (20 neighbours, 60 iterations): 9.6
# instead of 24.8 ms per frame for the three levels on the H100, dense AbsRel 0.1293 instead of 0.1283 on
# odometry 04, and within 1 % of the energy of a 20x longer solve (docs/BENCHMARKS.md, 2026-12-13).
refine:
  max_neighbors: 8
  num_iterations: 70
