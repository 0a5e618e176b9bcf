"""Datasets as numpy arrays: frames, cameras, poses, scans; errors that name the file."""
import numpy as np
import pytest

import urbanmvs
from conftest import data_path


def test_synthetic_street_frames_are_views_of_the_images(street):
    sequence, depth = street
    assert len(sequence) == 6 and len(depth) == 6
    frame = sequence[0]
    assert frame.image.shape == (64, 160, 3) and frame.image.dtype == np.uint8
    # Two reads see the same memory: views, not copies.
    assert np.shares_memory(frame.image, sequence[0].image)
    assert frame.K.shape == (3, 3) and frame.K[2, 2] == 1.0
    assert frame.pose.shape == (4, 4)
    assert np.allclose(frame.pose[3], [0, 0, 0, 1])
    assert [f.index for f in sequence] == list(range(6))
    assert sequence[-1].index == 5
    with pytest.raises(IndexError):
        sequence[6]
    assert depth[0].shape == (64, 160) and depth[0].dtype == np.float32
    assert (depth[0] > 0).mean() > 0.5
    assert sequence.has_scans and sequence.scan(0).shape[1] == 4


def test_downsample_halves_images_and_cameras(street):
    sequence, _ = street
    half = urbanmvs.downsample(sequence, 2)
    assert half[0].image.shape == (32, 80, 3)
    assert half[0].K[0, 0] == pytest.approx(sequence[0].K[0, 0] / 2, rel=0.02)
    assert np.allclose(half[3].pose, sequence[3].pose)
    with pytest.raises(ValueError, match="factor"):
        urbanmvs.downsample(sequence, 3)


def test_kitti_odometry_04_frames_poses_and_scans():
    sequence = urbanmvs.read_dataset(data_path("kitti_odometry_04"), first_frame=3, last_frame=5,
                                     load_scans=True)
    assert [f.index for f in sequence] == [3, 4, 5]
    frame = sequence[0]
    assert (frame.width, frame.height) == (1226, 370)
    assert frame.image.shape[:2] == (370, 1226)
    assert 700 < frame.K[0, 0] < 720  # KITTI's focal length
    # The car drives forward: about a metre per frame along the camera's z.
    step = np.linalg.norm(sequence[1].pose[:3, 3] - sequence[0].pose[:3, 3])
    assert 0.5 < step < 3.0
    scan = sequence.scan(0)
    assert scan.dtype == np.float32 and scan.shape[0] > 10000
    gt = urbanmvs.lidar_depth(sequence, 0)
    assert gt.shape == (370, 1226)
    assert 15000 < np.count_nonzero(gt) < 25000  # ~20k ground-truth pixels (docs/PROTOCOL.md)


def test_a_missing_dataset_is_an_input_error_naming_it(tmp_path):
    missing = tmp_path / "no_such_drive"
    with pytest.raises(urbanmvs.InputError, match="no_such_drive"):
        urbanmvs.read_dataset(str(missing))
    with pytest.raises(ValueError, match="dataset.step"):
        urbanmvs.read_dataset(str(missing), step=0)
