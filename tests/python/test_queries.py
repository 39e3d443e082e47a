# hairshade.S and hairshade.convolve over arrays equal `hairshade eval`'s answers to the same queries.
import json

import numpy as np
import pytest

import hairshade
from conftest import run_cli

PARAMS = {"eta": 1.55, "beta_R_deg": 7.5, "sigma_a": [0.3, 0.5, 1.2]}
RNG = np.random.default_rng(7)
WI = RNG.normal(size=(6, 3))
WO = RNG.normal(size=(6, 3))
LAM = np.array([0.05, 0.3, 1.0, 2.5, 4.0, 7.9])


def cli_eval(queries):
    r = run_cli("eval", "--threads", "2", stdin=json.dumps({"params": PARAMS, "queries": queries}))
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)["results"]


def expect_equal(ours, cli):
    for lobe in ["R", "TT", "TRT", "total"]:
        assert ours[lobe].shape == (len(cli), 3) and ours[lobe].dtype == np.float64
        assert np.array_equal(ours[lobe], np.array([c[lobe] for c in cli])), lobe


def test_S_equals_eval():
    cli = cli_eval([{"op": "S", "wi": a.tolist(), "wo": b.tolist()} for a, b in zip(WI, WO)])
    expect_equal(hairshade.S(WI, WO, params=PARAMS), cli)
    assert np.abs(np.array([c["total"] for c in cli])).sum() > 0.0
    # one direction repeated over the other's rows
    one = hairshade.S(WI[0], WO, params=PARAMS)
    assert np.array_equal(one["total"][0], np.array(cli[0]["total"]))


@pytest.mark.parametrize("method,extra", [("xu", {}), ("xu", {"m": 6}), ("xu", {"variant": "improved"}),
                                          ("table", {}), ("table", {"variant": "seed"}),
                                          ("reference", {"tolerance": 1e-4})])
def test_convolve_equals_eval(method, extra):
    queries = [dict({"op": "convolve", "wo": a.tolist(), "xi": b.tolist(), "lambda": float(l), "method": method},
                    **extra) for a, b, l in zip(WO, WI, LAM)]
    cli = cli_eval(queries)
    ours = hairshade.convolve(WO, WI, LAM, method=method, params=PARAMS, threads=2, **extra)
    expect_equal(ours, cli)
    if method == "reference":
        assert ours["converged"].dtype == np.bool_ and ours["converged"].shape == (6,)
