# Arrays in and out of the module: hair files round-trip, hair and lights from arrays render as from files.
import json

import numpy as np
import pytest

import hairshade
from conftest import SOURCE_DIR, cli_render, run_cli, write_scene

HAIR = SOURCE_DIR / "data" / "hair" / "guides.hair"
STUDIO = SOURCE_DIR / "data" / "envmaps" / "studio.exr"


def test_hair_arrays_round_trip(tmp_path):
    hair = hairshade.load_hair(HAIR)
    assert hair["points"].dtype == np.float32 and hair["points"].shape == (48 * 17, 3)
    assert hair["strand_offsets"].dtype == np.uint32 and hair["strand_offsets"].shape == (49,)
    assert hair["strand_offsets"][0] == 0 and hair["strand_offsets"][-1] == 48 * 17
    assert hair["radii"].shape == (48 * 17,) and np.allclose(hair["radii"], 0.02)
    hairshade.save_hair(tmp_path / "copy.hair", hair)
    again = hairshade.load_hair(tmp_path / "copy.hair")
    assert sorted(again) == sorted(hair)
    for key in hair:
        assert np.array_equal(again[key], hair[key]), key
    # arrays made in Python: two strands of three points, the starts only, radii per point
    points = np.array([[0, 0, 0], [0, -1, 0], [0, -2, 0], [1, 0, 0], [1, -1, 0], [1, -2, 0]], np.float64)
    made = {"points": points, "strand_offsets": [0, 3], "radii": np.full(6, 0.05)}
    hairshade.save_hair(tmp_path / "made.hair", made)
    back = hairshade.load_hair(tmp_path / "made.hair")
    assert np.array_equal(back["points"], points.astype(np.float32))
    assert list(back["strand_offsets"]) == [0, 3, 6]


def test_hair_from_arrays_renders_as_from_the_file(renderer, tiny, tmp_path):
    tiny["hair"] = {"file": str(HAIR), "children": {"count": 4, "seed": 2}}
    scene = write_scene(tmp_path / "scene.json", tiny)
    cli = hairshade.read_image(cli_render(scene, tmp_path / "cli.exr"))
    from_file = renderer.render(scene)
    arrays = hairshade.load_hair(HAIR)
    from_arrays = renderer.render(scene, hair=arrays)
    assert from_file.stats["strands"] == 48 * 5 and from_arrays.stats["strands"] == 48 * 5
    assert np.array_equal(from_file.linear, cli[:, :, :3])
    assert np.array_equal(from_arrays.linear, from_file.linear)
    assert from_arrays.stats["hair"].startswith("hair arrays")
    # the arrays are the hair: moved, the image changes
    moved = dict(arrays, points=arrays["points"] * np.float32(1.1))
    assert not np.array_equal(renderer.render(scene, hair=moved, set={"hair.placement": "none"}).linear,
                              from_arrays.linear)


def test_lights_from_arrays_render_as_the_scene_list(renderer, tiny, tmp_path):
    lights = {"centres": np.array([[0.3, 0.8, 0.5], [-0.6, 0.2, 0.7]]), "widths": np.array([2.0, 0.5]),
              "rgb": np.array([[3.0, 2.5, 2.0], [0.5, 0.6, 1.0]], np.float32)}
    tiny["lights"] = {"srbf": [{"xi": c.tolist(), "lambda": float(w), "L": l.tolist()}
                               for c, w, l in zip(lights["centres"], lights["widths"], lights["rgb"])]}
    scene = write_scene(tmp_path / "scene.json", tiny)
    cli = hairshade.read_image(cli_render(scene, tmp_path / "cli.exr"))
    frame = renderer.render(dict(tiny, lights={"preset": "studio"}), lights=lights)
    assert frame.stats["light_count"] == 2
    assert np.array_equal(frame.linear, cli[:, :, :3])


def test_fit_env_equals_the_cli_fit(tmp_path):
    fit = hairshade.fit_env(STUDIO, lights=3, fit_width=32)
    assert fit["centres"].shape == (3, 3) and fit["widths"].shape == (3,) and fit["rgb"].shape == (3, 3)
    assert np.allclose(np.linalg.norm(fit["centres"], axis=1), 1.0, atol=1e-5)
    for key in ["radiance_rel_l2", "fit_radiance_rel_l2", "diffuse_rel_error", "glossy_rel_error"]:
        assert 0.0 < fit[key] < 2.0, (key, fit[key])
    # the CLI's fit (fit_width 128) of the same map and count: the same lights and errors
    out = tmp_path / "lights.json"
    r = run_cli("fit-env", "--in", str(STUDIO), "--lights", "3", "--out", str(out), "--quiet")
    assert r.returncode == 0, r.stderr
    cli = json.loads(out.read_text())
    ours = hairshade.fit_env(str(STUDIO), lights=3)
    assert np.array_equal(ours["centres"], np.array([l["xi"] for l in cli["srbf"]], np.float32))
    assert np.array_equal(ours["widths"], np.array([l["lambda"] for l in cli["srbf"]], np.float32))
    assert np.array_equal(ours["rgb"], np.array([l["L"] for l in cli["srbf"]], np.float32))
    assert ours["diffuse_rel_error"] == cli["fit"]["diffuse_rel_error"]
    assert ours["glossy_rel_error"] == cli["fit"]["glossy_rel_error"]
    # a map as an array fits as the file does
    from_array = hairshade.fit_env(hairshade.read_image(STUDIO)[:, :, :3], lights=3, fit_width=32)
    assert np.array_equal(from_array["centres"], fit["centres"])
