"""PatchMatch depth of one KITTI frame, scored against its LiDAR scan.

    PYTHONPATH=build/python python3 examples/python/depth_map.py ../shared/data/kitti_odometry_04 10 [cuda]

On the CPU the frames are read at a quarter of the resolution (about half a minute on two cores); with
cuda, at full resolution.
"""
import sys

import numpy as np

import urbanmvs

path = sys.argv[1]
frame = int(sys.argv[2]) if len(sys.argv) > 2 else 10
backend = sys.argv[3] if len(sys.argv) > 3 else "cpu"
# The frame and two neighbours on each side (its source views), with the scans for scoring.
sequence = urbanmvs.read_dataset(path, first_frame=frame - 2, last_frame=frame + 2, load_scans=True)
if backend == "cpu":
    sequence = urbanmvs.downsample(sequence, 4)
maps = urbanmvs.patch_match(sequence, config="configs/kitti.yaml", backend=backend)
depth = maps[2].depth  # H x W float32, metres
metrics = urbanmvs.depth_metrics(depth, urbanmvs.lidar_depth(sequence, 2))
print(f"frame {sequence[2].name} ({depth.shape[1]}x{depth.shape[0]}): {np.count_nonzero(depth)} pixels "
      f"with depth, AbsRel {metrics['abs_rel']:.3f}, RMSE {metrics['rmse']:.2f} m")
np.save("depth.npy", depth)
