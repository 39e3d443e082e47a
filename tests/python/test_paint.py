# The painted state through the module: a paint file (hair.paint) renders as the CLI renders it.
import struct

import numpy as np
import pytest

import hairshade
from conftest import SOURCE_DIR, cli_render, write_scene

HAIR = SOURCE_DIR / "data" / "hair" / "guides.hair"


def write_paint(path, points, strands, painted):
    """A paint file as engine/hair/point_modifiers.h describes it: "HSPAINT1", the hair's point and strand
    counts, the painted points' count, then each point's index and its four scales (sigma_a r, g, b and
    beta_R), little-endian. `painted`: {point index: (r, g, b, beta_R scale)}."""
    data = b"HSPAINT1" + struct.pack("<III", points, strands, len(painted))
    for i in sorted(painted):
        data += struct.pack("<I4f", i, *painted[i])
    path.write_bytes(data)
    return str(path)


def test_painted_tips_render_as_the_cli_renders_them(renderer, tiny, tmp_path):
    tiny["hair"] = {"file": str(HAIR)}
    tiny["render"]["background"] = False  # the hair's light alone
    offsets = hairshade.load_hair(HAIR)["strand_offsets"]
    strands, points = len(offsets) - 1, int(offsets[-1])
    # the outer half of every strand lightened and warmed, as the editor's default brush paints
    painted = {i: (0.25, 0.3, 0.4, 1.0)
               for s in range(strands) for i in range((int(offsets[s]) + int(offsets[s + 1])) // 2, int(offsets[s + 1]))}
    paint = write_paint(tmp_path / "tips.paint", points, strands, painted)
    scene = write_scene(tmp_path / "scene.json", tiny)
    plain = renderer.render(scene).linear
    module = renderer.render(scene, set={"hair.paint": paint}).linear
    cli = hairshade.read_image(cli_render(scene, tmp_path / "cli.exr", "--set", "hair.paint=" + paint))
    assert np.array_equal(module, cli[:, :, :3])
    changed = np.any(module != plain, axis=2)
    assert changed.sum() >= 20, "the painted tips show"
    assert module[changed].sum() > 1.05 * plain[changed].sum(), "lightened tips: brighter where they show"
    # a paint file made for another hair is refused, naming the file
    other = write_paint(tmp_path / "other.paint", points + 1, strands, {})
    with pytest.raises(ValueError) as e:
        renderer.render(scene, set={"hair.paint": other})
    assert "other.paint" in str(e.value)
