"""The seed study from Python: LiDAR seeds beat the unseeded run and appear next to the seeds alone."""
import urbanmvs
from conftest import SMALL


def test_lidar_seeds_against_the_unseeded_run_and_the_seeds_alone(street):
    sequence, _ = street
    seen = []
    runs = urbanmvs.seed_study(sequence, providers=["lidar"], counts=[0, -1], seed_fraction=0.3,
                               config=SMALL, progress=seen.append)
    assert [(r["provider"], r["method"]) for r in runs] == [
        ("none", "patchmatch"), ("lidar", "patchmatch"), ("lidar", "seeds_only")]
    assert len(seen) == 3
    unseeded, seeded, alone = runs
    assert seeded["seeds_per_frame"] > 100
    assert seeded["abs_rel"] < 0.7 * unseeded["abs_rel"], (seeded, unseeded)
    assert alone["num_gt"] == seeded["num_gt"]  # scored on the same pixels
