# KITTI odometry / raw recordings (camera 2, LiDAR for evaluation), on the GPU. Keys not given here keep the
# defaults of configs/default.yaml (which documents every key).
dataset:
  camera: 2
  load_scans: true

patch_match:
  backend: cuda
  min_depth: 0.6     # BASELINES.md protocol
  max_depth: 96.0
  min_baseline: 0.05 # KITTI stops at traffic lights: frames closer than 5 cm are not used as sources
