#!/usr/bin/env python3
"""Writes the fuzz targets' seed corpora (tests/fuzz/corpus/<target>/): a few small valid and invalid inputs each.
Crash inputs found by fuzzing are added next to them by hand (named crash_*), and replayed by the suite."""
import json
import os
import struct

os.chdir(os.path.join(os.path.dirname(os.path.abspath(__file__)), "corpus"))
for d in ["hair_file", "data_file", "scene", "eval", "preset", "script", "lights", "env_map"]:
    os.makedirs(d, exist_ok=True)


def hair(hairs, d_seg, pts, arrays, segs=None, thick=None, d_thick=0.02, transp=None, cols=None):
    h = b"HAIR" + struct.pack("<IIIIff", hairs, len(pts), arrays, d_seg, d_thick, 0.0)
    h += struct.pack("<fff", 0.5, 0.4, 0.3) + b"seed".ljust(88, b"\0")
    assert len(h) == 128
    if segs:
        h += b"".join(struct.pack("<H", s) for s in segs)
    h += b"".join(struct.pack("<fff", *p) for p in pts)
    for arr, fmt in ((thick, "<f"), (transp, "<f")):
        if arr:
            h += b"".join(struct.pack(fmt, t) for t in arr)
    if cols:
        h += b"".join(struct.pack("<fff", *c) for c in cols)
    return h


def data(strands):
    b = struct.pack("<i", len(strands))
    for s in strands:
        b += struct.pack("<i", len(s)) + b"".join(struct.pack("<fff", *p) for p in s)
    return b


def write(path, content):
    mode = "wb" if isinstance(content, bytes) else "w"
    with open(path, mode) as f:
        f.write(content)


def js(obj, extra=""):
    return json.dumps(obj) + extra


pts = [(0, 0, 0), (0, -1, 0), (0, -2, 0.1), (1, 0, 0), (1, -1, 0), (1, -2, -0.1)]
write("hair_file/two_hairs_d_segments.hair", hair(2, 2, pts, 2))
write("hair_file/segments_thickness_colours.hair",
      hair(2, 0, pts[:5], 1 | 2 | 4 | 8 | 16, segs=[2, 1], thick=[0.01] * 5, transp=[0.1] * 5,
           cols=[(0.5, 0.3, 0.2)] * 5))
write("hair_file/truncated_points.hair", hair(2, 2, pts, 2)[:150])
write("data_file/two_strands.data", data([pts[:3], pts[3:]]))
write("data_file/single_point_skipped.data", data([pts[:1], pts[1:4]]))
write("data_file/truncated.data", data([pts[:3], pts[3:]])[:30])

write("scene/sheet_studio.json", js({
    "hair": {"procedural": {"style": "sheet", "strands": 8, "segments": 4, "radius": 0.02, "seed": 1}},
    "lights": {"preset": "studio", "count": 3}, "camera": {"yaw_deg": 0, "pitch_deg": 0, "fov_deg": 30},
    "render": {"samples": 4, "width": 64, "height": 48}}))
write("scene/curly_srbf_overrides.json", js({
    "hair": {"procedural": {"style": "curly", "strands": 16, "segments": 8}},
    "lights": {"srbf": [{"xi": [0, 1, 0], "lambda": 0.5, "L": [1, 1, 1]}]},
    "params": {"eta": 1.55, "sigma_a": [0.5, 0.9, 1.8]}, "shadows": {"enabled": True},
    "head": {"enabled": True, "albedo": [0.4, 0.3, 0.2]}, "shading": {"multiple_scattering": True}},
    "\n--\neta=1.6\nrender.exposure=1\ncamera.yaw_deg=30\nsigma_a=0.3,0.5,1.2\nhair.procedural.seed=7\n"))
write("scene/missing_files.json", js({"hair": {"file": "missing.hair", "scale": 2},
                                      "lights": {"env": "missing.exr", "count": 4}}))

write("eval/s_and_xu.json", js({
    "params": {"eta": 1.55, "alpha_R_deg": -7.5, "beta_R_deg": 7.5, "sigma_a": [0.42, 0.70, 1.37]},
    "queries": [{"op": "S", "wi": [0.0, -1.0, 0.05], "wo": [0.26, 1.0, 0.05]},
                {"op": "convolve", "wo": [0.1, 0.95, 0.3], "xi": [-0.2, 0.9, 0.4], "lambda": 0.3, "method": "xu",
                 "m": 8}]}))
write("eval/eccentric.json", js({
    "params": {"eccentricity": 0.9, "eta": 1.9},
    "queries": [{"op": "S", "wi": [0, 1, 0], "wo": [0, 1, 0]},
                {"op": "convolve", "wo": [0, 0, 1], "xi": [0, 0, -1], "lambda": 0.01, "tolerance": 1e-3}]}))
write("eval/bad_query.json", js({"queries": [{"op": "convolve", "wo": [0, 0, 0], "xi": [1, 0, 0], "lambda": 9}]}))

write("preset/full.json", js({
    "hairshade_preset": 1, "description": "seed",
    "params": {"eta": 1.55, "beta_R_deg": 7.5, "sigma_a": [0.54, 0.91, 1.78]},
    "lobe_gains": [1, 0.5, 2], "lobe_on": [True, False, True], "exposure": 0.5}))
write("preset/params_only.json", js({"params": {}}))
write("preset/bad_gain.json", js({"params": {"alpha_R_deg": -7}, "lobe_gains": [1, -1, 2]}))

write("script/edits.json", js([
    {"panel": False}, {"screenshot": "base.png", "size": [32, 24]}, {"set": "sigma_a=3,3,0.2"}, {"undo": 1},
    {"redo": True}, {"lobe": "TT", "on": False, "gain": 0.5}, {"orbit": [10, 5]}, {"zoom": 1.25}, {"pan": [3, 4]},
    {"method": "table"}, {"view": "TRT"}, {"exposure": 1}, {"melanin": [0.5, 0.1]}, {"report": "x"}]))
write("script/paint_and_files.json", js([
    {"paint": [[1, 2], [10, 12]], "radius": 8, "sigma_a_scale": [1, 0.5, 0.5], "strength": 1},
    {"save_preset": "p.json"}, {"load_preset": "p.json"}, {"hair": "procedural:curly"}, {"env": "map.exr"},
    {"env_rotation": 30}, {"lights": 8}, {"refinement": {"items_per_step": 1, "bands": 4, "steps_per_frame": 1}},
    {"viewport_scale": 0.5}, {"wait": 2}, {"wait_ms": 5}, {"shadows": True}, {"frame": True},
    {"window_screenshot": "w.png"}]))
write("script/unknown_action.json", js([{"explode": 1}]))

write("lights/two.json", js({"srbf": [{"xi": [0, 1, 0], "lambda": 0.5, "L": [1, 1, 1]},
                                      {"xi": [1, 1, 0], "lambda": 2, "L": [0.5, 0.2, 0]}]}))
write("lights/zero_xi.json", js({"srbf": [{"xi": [0, 0, 0], "lambda": 0.5, "L": [1, 1, 1]}]}))


def env(width, height, channels, repair, values):  # tests/fuzz/fuzz_env_map.cpp's input layout
    return bytes([width, height, channels - 1, repair]) + b"".join(struct.pack("<f", v) for v in values)


write("env_map/rgb_8x4.bin", env(8, 4, 3, 0, [0.1 * i for i in range(96)]))
write("env_map/grey_repair_4x2.bin", env(4, 2, 1, 1, [1, float("nan"), -2, float("inf"), 0.5, -0.001, 3, 1]))
write("env_map/rgba_2x1.bin", env(2, 1, 4, 0, [1, 2, 3, 1, 4, 5, 6, 1]))
write("env_map/not_two_to_one.bin", env(3, 3, 3, 0, [1] * 27))
