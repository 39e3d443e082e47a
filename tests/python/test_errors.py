# Bad input raises ValueError with the engine's message, the one the CLI prints (exit 2).
import numpy as np
import pytest

import hairshade
from conftest import run_cli, write_scene


def cli_message(*args, stdin=None):
    r = run_cli(*args, stdin=stdin)
    assert r.returncode == 2, (r.returncode, r.stderr)
    line = r.stderr.strip().splitlines()[-1]
    assert line.startswith("hairshade: "), line
    return line[len("hairshade: "):]


@pytest.mark.parametrize("bad", [
    {"camera": {"yaw_deg": 25, "fov_deg": 500}},
    {"lights": {"preset": "studio", "count": 0}},
    {"unknown_key": 1},
    {"hair": {"procedural": {"style": "bald"}}},
])
def test_bad_scene_raises_the_cli_message(renderer, tiny, tmp_path, bad):
    tiny.update(bad)
    scene = write_scene(tmp_path / "bad.json", tiny)
    expected = cli_message("render", "--scene", scene, "--quiet", "--out", str(tmp_path / "x.png"))
    with pytest.raises(ValueError) as from_file:
        renderer.render(scene)
    assert str(from_file.value) == expected
    with pytest.raises(ValueError) as from_dict:
        renderer.render(tiny)
    assert str(from_dict.value) == expected


def test_bad_set_raises_the_cli_message(renderer, tiny, tmp_path):
    scene = write_scene(tmp_path / "scene.json", tiny)
    expected = cli_message("render", "--scene", scene, "--set", "render.exposur=1", "--out", str(tmp_path / "x.png"))
    with pytest.raises(ValueError) as e:
        renderer.render(scene, set={"render.exposur": 1})
    assert str(e.value) == expected
    assert "unknown key 'exposur'" in expected


def test_missing_files_raise(renderer, tmp_path):
    with pytest.raises(ValueError, match="cannot open scene file .*nowhere.json"):
        renderer.render(str(tmp_path / "nowhere.json"))
    with pytest.raises(ValueError, match="nowhere.hair"):
        hairshade.load_hair(tmp_path / "nowhere.hair")
    with pytest.raises(ValueError, match="nowhere.exr"):
        hairshade.fit_env(tmp_path / "nowhere.exr", lights=4)


def test_bad_arrays_raise(renderer, tiny):
    points = np.zeros((4, 3), np.float32)
    points[:, 1] = -np.arange(4)
    with pytest.raises(ValueError, match="strand 1 has fewer than two points"):
        renderer.render(tiny, hair={"points": points, "strand_offsets": [0, 3, 4]})
    with pytest.raises(ValueError, match=r"points: expected shape \(N, 3\)"):
        renderer.render(tiny, hair={"points": points[:, :2], "strand_offsets": [0, 4]})
    with pytest.raises(ValueError, match="radius of point 2 is not positive"):
        renderer.render(tiny, hair={"points": points, "strand_offsets": [0, 4], "radii": [0.1, 0.1, -1, 0.1]})
    with pytest.raises(ValueError, match="unknown key 'colour'"):
        renderer.render(tiny, hair={"points": points, "strand_offsets": [0, 4], "colour": points})
    with pytest.raises(ValueError, match=r"lights.srbf\[0\].lambda must be in \(0, 8\]"):
        renderer.render(tiny, lights={"centres": [[0, 1, 0]], "widths": [9.0], "rgb": [[1, 1, 1]]})
    with pytest.raises(ValueError, match="one row a light"):
        renderer.render(tiny, lights={"centres": [[0, 1, 0]], "widths": [1, 2], "rgb": [[1, 1, 1]]})
    with pytest.raises(ValueError, match="env: expected an"):
        hairshade.fit_env(np.zeros((8, 16)), lights=2)


def test_bad_queries_raise_the_cli_message():
    expected = cli_message("eval", stdin='{"queries": [{"op": "convolve", "wo": [1, 0, 0], "xi": [0, 1, 0], '
                                         '"lambda": 9}]}')
    assert "lambda = 9 is outside [0.01, 8]" in expected
    with pytest.raises(ValueError, match=r"lambda\[0\] = 9.* is outside \[0.01, 8\]"):
        hairshade.convolve([1, 0, 0], [0, 1, 0], 9.0)
    with pytest.raises(ValueError, match=r"wo\[1\]: zero vector has no direction"):
        hairshade.S([0, 1, 0], [[1, 0, 0], [0, 0, 0]])
    expected = cli_message("eval", stdin='{"params": {"eta": 0.5}, "queries": []}')
    with pytest.raises(ValueError) as e:
        hairshade.S([0, 1, 0], [1, 0, 0], params={"eta": 0.5})
    assert str(e.value) == expected
