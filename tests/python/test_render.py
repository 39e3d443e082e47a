# hairshade.Renderer against `hairshade render`: the same scene gives the same image, bit for bit, by every method.
import os

import numpy as np
import pytest

import hairshade
from conftest import cli_render, write_scene

# The GL methods (the two baselines of issue 16 too), and the path tracer (its own options through pathtrace=,
# the CLI's --spp ...).
METHODS = ["xu", "table", "reference", "directional", "kajiya-kay", "pathtrace"]


def method_scene(tiny, method):
    tiny["render"]["method"] = method
    if method == "reference":
        tiny["render"]["reference_directions"] = 96
    return tiny


@pytest.mark.parametrize("method", METHODS)
def test_module_image_equals_cli_bit_for_bit(renderer, tiny, tmp_path, method):
    scene = write_scene(tmp_path / "scene.json", method_scene(tiny, method))
    extra = ["--spp", "2", "--threads", "1"] if method == "pathtrace" else []
    png = cli_render(scene, tmp_path / "cli.png", *extra)
    exr = cli_render(scene, tmp_path / "cli.exr", *extra)
    options = {"spp": 2, "threads": 1} if method == "pathtrace" else None
    frame = renderer.render(scene, pathtrace=options)
    assert frame.linear.dtype == np.float32 and frame.linear.shape == (36, 48, 3)
    assert frame.display.dtype == np.uint8 and frame.display.shape == (36, 48, 3)
    cli_linear = hairshade.read_image(exr)
    cli_display = np.rint(hairshade.read_image(png)[:, :, :3] * 255.0).astype(np.uint8)
    assert frame.linear.max() > 0.0, "no light in the image"
    assert np.array_equal(frame.linear, cli_linear[:, :, :3]), np.abs(frame.linear - cli_linear[:, :, :3]).max()
    assert np.array_equal(frame.display, cli_display), np.abs(frame.display.astype(int) - cli_display).max()
    assert frame.stats["method"] == method
    assert frame.stats["width"] == 48 and frame.stats["strands"] == 200


def test_dict_scene_equals_file_scene_and_set_equals_cli_set(renderer, tiny, tmp_path):
    scene = write_scene(tmp_path / "scene.json", tiny)
    cli = hairshade.read_image(cli_render(scene, tmp_path / "cli.exr", "--set", "camera.yaw_deg=60",
                                          "--set", "sigma_a=0.2,0.3,0.4"))
    frame = renderer.render(tiny, set={"camera.yaw_deg": 60, "sigma_a": [0.2, 0.3, 0.4]})
    assert np.array_equal(frame.linear, cli[:, :, :3])
    # the same renderer after another scene: unchanged
    renderer.render(tiny, set={"shadows.enabled": True})
    again = renderer.render(tiny, set=["camera.yaw_deg=60", "sigma_a=0.2,0.3,0.4"])
    assert np.array_equal(again.linear, frame.linear)


def test_shadows_equal_cli(renderer, tiny, tmp_path):
    tiny["shadows"] = {"enabled": True, "extinction": 0.6, "resolution": 32}
    scene = write_scene(tmp_path / "scene.json", tiny)
    cli = hairshade.read_image(cli_render(scene, tmp_path / "cli.exr"))
    frame = renderer.render(scene)
    assert np.array_equal(frame.linear, cli[:, :, :3])
    plain = renderer.render(scene, set={"shadows.enabled": False})
    assert plain.linear.sum() > frame.linear.sum(), "self-shadowing darkens the hair"


def test_exposure_changes_display_not_linear(renderer, tiny):
    tiny["render"]["background"] = False
    a = renderer.render(tiny)
    b = renderer.render(tiny, set={"render.exposure": 1})
    assert np.array_equal(a.linear, b.linear)
    assert b.display.astype(int).sum() > a.display.astype(int).sum()


def test_save_writes_what_the_cli_writes(renderer, tiny, tmp_path):
    scene = write_scene(tmp_path / "scene.json", tiny)
    frame = renderer.render(scene)
    frame.save(tmp_path / "module.png")
    frame.save(str(tmp_path / "module.exr"))
    cli_render(scene, tmp_path / "cli.png")
    assert np.array_equal(hairshade.read_image(tmp_path / "module.png"), hairshade.read_image(tmp_path / "cli.png"))
    assert np.array_equal(hairshade.read_image(tmp_path / "module.exr")[:, :, :3], frame.linear)
    with pytest.raises(ValueError, match="must be .png or .exr"):
        frame.save(tmp_path / "module.jpg")


def test_backends(renderer, tiny):
    first = renderer.render(tiny).linear
    for backend in ["egl", "osmesa"]:
        try:
            r = hairshade.Renderer(backend=backend)
        except ValueError as e:  # a machine without this backend says why
            assert backend in str(e).lower() or "opengl" in str(e).lower(), e
            continue
        assert r.backend.startswith(backend)
        assert r.render(tiny).linear.max() > 0.0
        # the first renderer after another one's context (of another GL library, osmesa): as before
        assert np.array_equal(renderer.render(tiny).linear, first)
    with pytest.raises(ValueError, match="headless"):
        hairshade.Renderer(backend="glfw")
    with pytest.raises(ValueError):
        hairshade.Renderer(backend="vulkan")


def test_a_dict_with_base_dir_renders_as_its_file(renderer):
    small = {"render.width": 40, "render.height": 30, "hair.procedural.strands": 150, "lights.count": 2,
             "shadows.enabled": False}
    path = hairshade.default_scene_path()
    from_file = renderer.render(path, set=small)
    from_dict = renderer.render(hairshade.default_scene(), set=small, base_dir=os.path.dirname(path))
    assert "studio.exr fitted with 2 SRBFs" in from_dict.stats["lights"]
    assert np.array_equal(from_dict.linear, from_file.linear)
    with pytest.raises(ValueError, match="studio.exr"):  # relative to the working directory otherwise
        renderer.render(hairshade.default_scene(), set=small)
    with pytest.raises(ValueError, match="base_dir: only for a scene given as a dict"):
        renderer.render(path, base_dir="/")
