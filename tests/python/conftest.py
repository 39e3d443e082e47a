# Shared fixtures of the Python module's tests: one headless renderer, the CLI, tiny scenes (<= 64^2).
import copy
import json
import os
import subprocess
from pathlib import Path

import pytest

import hairshade

SOURCE_DIR = Path(os.environ.get("HAIRSHADE_SOURCE_DIR", Path(__file__).resolve().parents[2]))
CLI = os.environ.get("HAIRSHADE_BIN", str(SOURCE_DIR / "build" / "bin" / "hairshade"))

# A small procedural head under three studio lights: a fraction of a second a render on llvmpipe.
TINY = {
    "hair": {"procedural": {"style": "head", "strands": 200, "segments": 8, "radius": 0.02, "seed": 1}},
    "lights": {"preset": "studio", "count": 3},
    "params": {"eta": 1.55, "beta_R_deg": 7.5, "sigma_a": [0.54, 0.91, 1.78]},
    "camera": {"yaw_deg": 25, "pitch_deg": 8, "fov_deg": 30},
    "shadows": {"enabled": False},
    "render": {"width": 48, "height": 36, "method": "xu", "samples": 4, "tone_curve": "aces"},
}


@pytest.fixture(scope="session")
def renderer():
    return hairshade.Renderer(backend="auto")


@pytest.fixture
def tiny():
    return copy.deepcopy(TINY)


def write_scene(path, scene):
    Path(path).write_text(json.dumps(scene))
    return str(path)


def run_cli(*args, stdin=None):
    """Runs the hairshade program; returns the CompletedProcess (text)."""
    return subprocess.run([CLI, *args], input=stdin, capture_output=True, text=True, timeout=300)


def cli_render(scene_path, out, *extra):
    r = run_cli("render", "--scene", str(scene_path), "--quiet", "--out", str(out), *extra)
    assert r.returncode == 0, r.stderr
    return out
