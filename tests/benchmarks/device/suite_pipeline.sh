# Suite B: the CLI on the GPU (urbanmvs-gpu): the paper's ablation, the seed study, a full reconstruction.
# Data: pack_kitti.py --keep-colmap.
D=.devdata/kitti_odometry_04
U="$B urbanmvs-gpu"
run ablation 240 $U ablation $D --config configs/kitti.yaml --out "$OUT/RESULTS.md" --json "$OUT/json/ablation.json" --quiet
run seeds_lidar5 120 $U seed-study $D --config configs/kitti.yaml --backend cuda --providers lidar --counts 0,all --seed-fraction 0.05 --out "$OUT/json/seeds_lidar5" --quiet
run seed_study 200 $U seed-study $D --config configs/kitti.yaml --backend cuda --providers lidar,keypoints --counts 0,100,1000,10000,all --out "$OUT/json/seed_study" --quiet
run reconstruct 120 $U reconstruct $D --config configs/kitti.yaml --backend cuda --out /tmp/map04
