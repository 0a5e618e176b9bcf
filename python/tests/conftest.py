"""Shared fixtures: the built module (PYTHONPATH, set by ctest), the KITTI samples and small streets."""
import os
import pathlib

import pytest

import urbanmvs

SOURCE_DIR = pathlib.Path(os.environ.get("URBANMVS_SOURCE_DIR", pathlib.Path(__file__).parents[2]))


def data_path(relative):
    """A path under URBANMVS_DATA (default ../shared/data beside the source tree), or skip the test."""
    root = pathlib.Path(os.environ.get("URBANMVS_DATA", SOURCE_DIR.parent / "shared" / "data"))
    path = root / relative
    if not path.exists():
        pytest.skip(f"{path} not found (set URBANMVS_DATA)")
    return str(path)


# A schedule small enough for the CPU: two scales, one geometric pass, two sources.
SMALL = {
    "patch_match": {"backend": "cpu", "num_scales": 2, "num_geom_iterations": 1, "num_sources": 2,
                    "num_threads": 2},
    "refine": {"num_iterations": 10},
    "fusion": {"num_threads": 1},
}


@pytest.fixture(scope="session")
def street():
    """The synthetic street at 160 x 64, 6 frames: (Sequence, exact depth maps)."""
    return urbanmvs.synthetic_street(160, 64, 6)
