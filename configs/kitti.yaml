# KITTI odometry / raw recordings (camera 2, LiDAR for evaluation), on the GPU. Keys not given here keep the
# defaults of configs/default.yaml (the paper's parameters; that file documents every key).
dataset:
  camera: 2
  load_scans: true

patch_match:
  backend: cuda
  min_depth: 0.6     # BASELINES.md protocol
  max_depth: 96.0
  min_baseline: 0.05 # KITTI stops at traffic lights: frames closer than 5 cm are not used as sources
  # A stronger geometric term than the paper's (tau 2, lambda_rep 0.1): tau = 5 px is the ACMP code's clamp.
  # On odometry 04 this cut the dense AbsRel from 0.161 to 0.139 (docs/BENCHMARKS.md, 2026-12-12).
  tau: 5.0
  lambda_rep: 0.2
