# The progress callback (stages and fractions, its exceptions raised) and the GIL released during long work.
import io
import threading
import time

import numpy as np
import pytest

import hairshade
from conftest import SOURCE_DIR

STUDIO = SOURCE_DIR / "data" / "envmaps" / "studio.exr"


def test_progress_follows_a_fit_and_a_render(renderer, tiny):
    calls = []
    hairshade.fit_env(STUDIO, lights=2, fit_width=16, progress=lambda stage, f: calls.append((stage, f)))
    stages = [s for s, _ in calls]
    assert "optimise" in stages and "measure" in stages, stages
    assert all(0.0 <= f <= 1.0 for _, f in calls)
    assert any(f == 1.0 for _, f in calls)
    calls.clear()
    tiny["render"]["method"] = "reference"
    tiny["render"]["reference_directions"] = 96
    tiny["shadows"] = {"enabled": True, "resolution": 16}
    renderer.render(tiny, progress=lambda stage, f: calls.append((stage, f)))
    assert len(calls) >= 2, calls
    assert all(0.0 <= f <= 1.0 for _, f in calls)


def test_a_failing_callback_raises_its_exception(tiny):
    def fail(stage, fraction):
        raise KeyError("stop here")

    with pytest.raises(KeyError, match="stop here"):
        hairshade.fit_env(STUDIO, lights=2, fit_width=16, progress=fail)


def test_the_gil_is_released_while_computing():
    # 20,000 convolutions (about 0.4 s of CPU) on a worker thread; this thread counts while they run. Held,
    # the GIL would stop this loop for the whole call (a tick or two at most, around the call's ends).
    n = 20000
    rng = np.random.default_rng(3)
    wo, xi = rng.normal(size=(n, 3)), rng.normal(size=(n, 3))
    started, done = threading.Event(), threading.Event()
    elapsed = []

    def work():
        started.set()
        t = time.perf_counter()
        hairshade.convolve(wo, xi, 0.2, threads=1)
        elapsed.append(time.perf_counter() - t)
        done.set()

    worker = threading.Thread(target=work)
    worker.start()
    started.wait()
    ticks = 0
    while not done.is_set():
        ticks += 1
        time.sleep(0.001)
    worker.join()
    assert elapsed[0] > 0.05, "too quick to tell"
    assert ticks >= 10, (ticks, elapsed)


def test_progress_drives_a_tqdm_bar():
    tqdm = pytest.importorskip("tqdm")  # scripts/install_deps.sh installs python3-tqdm
    out = io.StringIO()
    bar = tqdm.tqdm(total=1.0, file=out, mininterval=0)
    stages = set()

    def progress(stage, fraction):
        stages.add(stage)
        bar.set_description(stage, refresh=False)
        bar.n = fraction
        bar.refresh()

    hairshade.fit_env(STUDIO, lights=2, fit_width=16, progress=progress)
    bar.close()
    assert bar.n == 1.0 and "measure" in stages
    assert "measure" in out.getvalue()


def test_renders_from_several_threads_take_turns(renderer, tiny):
    # one renderer, its GL context on a thread of its own: renders from other threads give the same image
    expected = renderer.render(tiny).linear
    results = [None] * 3

    def work(k):
        results[k] = renderer.render(tiny).linear

    threads = [threading.Thread(target=work, args=(k,)) for k in range(3)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    for r in results:
        assert r is not None and np.array_equal(r, expected)
