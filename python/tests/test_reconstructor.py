"""The Reconstructor with Python callbacks: progress, cancel and resume to the same map, errors."""
import numpy as np
import pytest

import urbanmvs
from conftest import SMALL


def points_of(map_dir):
    m = urbanmvs.read_map(map_dir)
    assert m["complete"]
    return sorted((t["x"], t["y"], t["points"].tobytes(), t["counts"].tobytes()) for t in m["tiles"])


def test_a_run_reports_every_frame_and_the_points_it_fused(street, tmp_path):
    sequence, _ = street
    r = urbanmvs.Reconstructor(SMALL)
    progress, depth_frames, fused = [], [], []
    report = r.run(sequence, str(tmp_path / "map"), progress=lambda done, total: progress.append((done, total)),
                   on_depth=lambda frame, maps: depth_frames.append((frame, maps.depth.shape)),
                   on_points=lambda points: fused.append(len(points)))
    assert progress == [(k, 6) for k in range(1, 7)]
    assert depth_frames == [(k, (64, 160)) for k in range(6)]
    assert report["complete"] and not report["cancelled"]
    assert report["points"] == sum(fused) > 1000
    tiles = urbanmvs.read_map(str(tmp_path / "map"))["tiles"]
    assert len(tiles) == report["tiles"]
    assert sum(int(t["counts"].sum()) for t in tiles) == report["points"]
    assert all(t["points"].shape == (len(t["counts"]), 3) for t in tiles)


def test_returning_false_from_progress_cancels_and_the_run_resumes_to_the_same_map(street, tmp_path):
    sequence, _ = street
    r = urbanmvs.Reconstructor(SMALL)
    r.run(sequence, str(tmp_path / "whole"))
    report = r.run(sequence, str(tmp_path / "parts"), progress=lambda done, total: done < 3)
    assert report["cancelled"] and report["fused_frames"] == 3
    assert urbanmvs.read_map(str(tmp_path / "parts"))["next_frame"] == 3
    resumed = r.run(sequence, str(tmp_path / "parts"), resume=True)
    assert resumed["complete"] and resumed["first_fused"] == 3
    assert points_of(str(tmp_path / "parts")) == points_of(str(tmp_path / "whole"))


def test_an_exception_in_a_callback_stops_the_run_and_keeps_the_checkpoint(street, tmp_path):
    sequence, _ = street
    r = urbanmvs.Reconstructor(SMALL)

    def fail(done, total):
        if done == 2:
            raise RuntimeError("stop here")

    with pytest.raises(RuntimeError, match="stop here"):
        r.run(sequence, str(tmp_path / "map"), progress=fail)
    assert r.run(sequence, str(tmp_path / "map"), resume=True)["complete"]


def test_a_folder_read_on_demand_gives_the_map_of_the_frames_in_memory(street, tmp_path):
    sequence, _ = street
    folder = str(tmp_path / "kitti")
    urbanmvs.write_kitti_odometry(sequence, folder)
    r = urbanmvs.Reconstructor(SMALL)
    recording = r.open(folder)
    assert recording.reads_on_demand and len(recording) == 6 and recording.source == folder
    assert r.run(recording, str(tmp_path / "on_demand"))["complete"]
    assert r.run(r.load(folder), str(tmp_path / "in_memory"))["complete"]
    assert points_of(str(tmp_path / "on_demand")) == points_of(str(tmp_path / "in_memory"))
    with pytest.raises(urbanmvs.InputError, match="missing"):
        r.open(str(tmp_path / "missing"))


def test_the_effective_options_read_back(tmp_path):
    r = urbanmvs.Reconstructor({"patch_match": {"num_scales": 2}}, seeds="lidar", backend="cpu")
    text = r.config
    assert "patch_match:" in text and "  num_scales: 2" in text and "provider: lidar" in text
    path = tmp_path / "config.yaml"
    path.write_text(text)
    again = urbanmvs.Reconstructor(str(path))
    assert again.config == text


def test_bad_options_and_folders_are_errors():
    with pytest.raises(ValueError, match="fusion.min_views"):
        urbanmvs.Reconstructor({"fusion": {"min_views": 0}})
    with pytest.raises(urbanmvs.InputError, match="no_such_provider"):
        urbanmvs.Reconstructor(seeds="no_such_provider")
    with pytest.raises(ValueError, match="backend"):
        urbanmvs.Reconstructor(backend="tpu")
    with pytest.raises(urbanmvs.InputError):
        urbanmvs.read_map("/nonexistent/map")
