#!/usr/bin/python3
# The contact sheet's sweep on dask.distributed: a LocalCluster by default, or an existing scheduler; each
# worker holds one headless renderer, the images come back as numpy arrays.
#   PYTHONPATH=build/python /usr/bin/python3 scripts/examples/dask_sweep.py --workers 2 --out sheet.png
#   PYTHONPATH=build/python /usr/bin/python3 scripts/examples/dask_sweep.py --scheduler tcp://10.0.0.5:8786
# (on a cluster every worker needs the module importable: the same PYTHONPATH, or `cmake --install`.)
import argparse
import time

from dask.distributed import Client, LocalCluster, get_worker

from sweep import base_scene, cells, contact_sheet, grid


def render_cell(scene, row, column, overrides, backend):
    """One cell on this worker's renderer (made on the worker's first task, kept for the next)."""
    import hairshade

    worker = get_worker()
    renderer = getattr(worker, "hairshade_renderer", None)
    if renderer is None:
        renderer = worker.hairshade_renderer = hairshade.Renderer(backend=backend)
    return row, column, renderer.render(scene, set=overrides).display


def sweep(client, scene, cell, backend):
    futures = [client.submit(render_cell, scene, i, j, dict(cell, **overrides), backend, pure=False)
               for i, j, overrides in cells()]
    return client.gather(futures)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scheduler", help="address of a running dask scheduler (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster worker processes (one thread each)")
    ap.add_argument("--out", default="contact_sheet_dask.png", help="the sheet (PNG)")
    ap.add_argument("--size", type=int, nargs=2, default=[200, 150], metavar=("W", "H"), help="a cell's size")
    ap.add_argument("--strands", type=int, default=4000, help="procedural strands")
    ap.add_argument("--backend", default="auto", help="auto, egl or osmesa")
    a = ap.parse_args()
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        # LIBGL/llvmpipe threads per worker: the workers share the machine's cores
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    scene, cell = base_scene(*a.size, a.strands)
    client.run(lambda: __import__("hairshade"))  # every worker can import the module (fails early otherwise)
    warm = time.perf_counter()
    client.gather([client.submit(render_cell, scene, 0, 0, cell, a.backend, pure=False, workers=[w])
                   for w in client.scheduler_info()["workers"]])  # one renderer a worker, made before timing
    warm = time.perf_counter() - warm
    t = time.perf_counter()
    results = sweep(client, scene, cell, a.backend)
    seconds = time.perf_counter() - t
    n = len(client.scheduler_info()["workers"])
    contact_sheet(grid(results), a.out, f"hairshade on dask: eumelanin (rows) x β_R (columns), {n} workers")
    print(f"{len(results)} renders in {seconds:.2f} s on {n} dask workers (renderers made in {warm:.1f} s); "
          f"wrote {a.out}")
    client.close()


if __name__ == "__main__":
    main()
