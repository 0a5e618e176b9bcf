"""PatchMatch on chosen frames, seeded from numpy arrays; the KITTI metrics."""
import numpy as np
import pytest

import urbanmvs
from conftest import SMALL


def abs_rel(maps, depth, frames):
    return np.mean([urbanmvs.depth_metrics(maps[i].depth, depth[f])["abs_rel"]
                    for i, f in enumerate(frames)])


def test_depth_metrics_of_known_arrays():
    gt = np.array([[10.0, 20.0], [0.0, 40.0]], dtype=np.float32)
    pred = np.array([[11.0, 20.0], [5.0, 0.0]], dtype=np.float32)
    m = urbanmvs.depth_metrics(pred, gt)
    assert m["num_gt"] == 3 and m["num_evaluated"] == 2
    assert m["abs_rel"] == pytest.approx(0.05)
    assert m["rmse"] == pytest.approx(np.sqrt(0.5))
    assert m["completeness"] == pytest.approx(2 / 3)
    masked = urbanmvs.depth_metrics(pred, gt, mask=np.array([[0, 1], [1, 1]], dtype=np.uint8))
    assert masked["abs_rel"] == 0.0
    with pytest.raises(urbanmvs.InputError, match="ground truth is 2x1"):
        urbanmvs.depth_metrics(pred, gt[:1])


def test_patch_match_on_a_range_and_seeded_from_arrays(street):
    sequence, depth = street
    maps = urbanmvs.patch_match(sequence, config=SMALL, frames=(1, 5))
    assert len(maps) == 4
    assert maps[0].depth.shape == (64, 160) and maps[0].normal.shape == (64, 160, 3)
    assert maps[0].cost.dtype == np.float32
    unseeded = abs_rel(maps, depth, [1, 2, 3, 4])
    assert unseeded < 0.3

    # Seeds: 300 exact samples per frame from the ground truth.
    rng = np.random.default_rng(1)
    seeds = []
    for d in depth:
        v, u = np.nonzero(d > 0)
        pick = rng.choice(len(u), 300, replace=False)
        seeds.append(np.stack([u[pick], v[pick], d[v[pick], u[pick]]], axis=1))
    seeded = abs_rel(urbanmvs.patch_match(sequence, config=SMALL, frames=(1, 5), seeds=seeds),
                     depth, [1, 2, 3, 4])
    assert seeded < 0.8 * unseeded, (seeded, unseeded)


def test_bad_arguments_are_errors_with_the_library_message(street):
    sequence, _ = street
    with pytest.raises(urbanmvs.InputError, match="patch_match.no_such_key"):
        urbanmvs.patch_match(sequence, config={"patch_match": {"no_such_key": 1}})
    with pytest.raises(ValueError, match="num_scales"):
        urbanmvs.patch_match(sequence, config={"patch_match": {"num_scales": 0}})
    with pytest.raises(ValueError, match="N x 3"):
        urbanmvs.patch_match(sequence, config=SMALL, seeds=[np.zeros((4, 2))] * len(sequence))
    with pytest.raises(ValueError, match="not a finite point"):
        bad = [None] * len(sequence)
        bad[0] = np.array([[1.0, 2.0, np.nan]])
        urbanmvs.patch_match(sequence, config=SMALL, seeds=bad)
    with pytest.raises(ValueError, match="frames"):
        urbanmvs.patch_match(sequence, config=SMALL, frames=(3, 3))
