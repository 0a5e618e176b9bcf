"""How much 300 and all LiDAR seeds per frame improve PatchMatch, next to the seeds alone (5 % of each
scan as seeds, scored on the other 95 %).

    PYTHONPATH=build/python python3 examples/python/seed_study.py ../shared/data/kitti_odometry_04 [cuda]

On the CPU: frames 5-12 at a quarter of the resolution (about two minutes on two cores); with cuda, every
frame at full resolution.
"""
import sys

import urbanmvs

backend = sys.argv[2] if len(sys.argv) > 2 else "cpu"
if backend == "cpu":
    sequence = urbanmvs.downsample(
        urbanmvs.read_dataset(sys.argv[1], first_frame=5, last_frame=12, load_scans=True), 4)
else:
    sequence = urbanmvs.read_dataset(sys.argv[1], load_scans=True)
runs = urbanmvs.seed_study(sequence, providers=["lidar"], counts=[0, 300, -1], seed_fraction=0.05,
                           config="configs/kitti.yaml", backend=backend)
for run in runs:
    print(f"{run['provider']:6} {run['method']:11} {run['count']:5} seeds/frame {run['seeds_per_frame']:7.1f}"
          f"  AbsRel {run['abs_rel']:.4f}  RMSE {run['rmse']:.3f} m")
