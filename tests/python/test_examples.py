# The examples (scripts/examples): the sweep on a dask LocalCluster gives the single renderer's images.
import os
import sys

import numpy as np
import pytest

import hairshade
from conftest import SOURCE_DIR

EXAMPLES = str(SOURCE_DIR / "scripts" / "examples")
sys.path.insert(0, EXAMPLES)
import sweep  # noqa: E402


def test_sweep_cells_cover_the_grid():
    cells = sweep.cells()
    assert len(cells) == len(sweep.MELANIN) * len(sweep.BETA_R)
    assert {(i, j) for i, j, _ in cells} == {(i, j) for i in range(5) for j in range(4)}
    darkest = [o["sigma_a"] for i, j, o in cells if i == len(sweep.MELANIN) - 1][0]
    lightest = [o["sigma_a"] for i, j, o in cells if i == 0][0]
    assert all(d > l for d, l in zip(darkest, lightest)), (darkest, lightest)


def test_dask_sweep_equals_one_renderer(renderer, tiny):
    distributed = pytest.importorskip("distributed")  # scripts/install_deps.sh installs python3-distributed
    import dask_sweep

    # the worker processes import dask_sweep (and hairshade) as this process does
    os.environ["PYTHONPATH"] = os.pathsep.join([EXAMPLES] + sys.path)
    few = sweep.cells()[::7]  # three cells
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster:
        with distributed.Client(cluster) as client:
            futures = [client.submit(dask_sweep.render_cell, tiny, i, j, o, "auto", pure=False) for i, j, o in few]
            results = client.gather(futures)
    assert [(i, j) for i, j, _ in results] == [(i, j) for i, j, _ in few]
    for (i, j, overrides), (_, _, image) in zip(few, results):
        assert image.dtype == np.uint8 and image.shape == (36, 48, 3)
        assert np.array_equal(image, renderer.render(tiny, set=overrides).display), (i, j)
