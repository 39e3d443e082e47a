#!/usr/bin/env python3
"""Speed against accuracy (issue 16 §1): every configuration a point, frame time against image error, per scene.

Each scene is the default scene (its camera, head, self-shadowing, dual scattering) with one of two hairs (the
default procedural head; data/hair/curly.hair) under one map (the default scene's studio map; Blender's forest and
courtyard) and one colour (eumelanin 0.3, 1.3, 8: the default brown's sigma_a scaled, as ground_truth_report.py
does), without the background. For each scene:
  - the truth: `render --method pathtrace --max-depth 4 --pixel-filter msaa4` (the CLI, which prints its error
    estimates per pixel and over 8x8 blocks), cached in --work with its log;
  - every configuration, varied one knob at a time around the base (xu improved, 16 lights, 4 shades a pixel,
    dual scattering on, no level of detail): xu's seed variant at m 2, 3, 4, 6; N 4 .. 128 lights; shades 1, 2;
    level of detail; multiple scattering off; table; reference at 384 .. 24,576 directions; the two baselines
    (directional, kajiya-kay); then the neighbourhood of the front (pairs of the front's xu knobs combined);
  - frame time: the Python module's frame wall time (visibility + shading + display, render() to finished; the
    scene's hair, lights and self-shadowing are built before it and not counted), median of --repeat frames in a
    row (--timing rounds: one frame of each configuration a round) after one untimed frame that compiles the
    programs, all in one process (the references: one frame);
  - error over the pixels the truth covers (hair and head): relative L1, relative RMS, and the relative L1 of
    8x8 block means (no packaged perceptual measure such as FLIP is installed here: see the report), against the
    truth and against the scene's densest reference, which is a ground truth too: cached in --work/truth with its
    frame time, keyed by the scene, its settings and the shader sources.
Writes --out/speed_accuracy.{csv,md,png}. --reuse takes truths and configurations already in --work; --reuse-truths
the ground truths alone (the path-traced truths and the densest references; --truths-only makes both).

Needs a build with the Python module (scripts/build.sh; build/python), /usr/bin/python3 with numpy, matplotlib
and OpenImageIO, and the Blender maps (scripts/extract_blender_hdris.sh).
Usage: nice -n 19 /usr/bin/python3 scripts/pareto_report.py [--quick] [--reuse] [--size 96x72] [--maps ...]
       [--hairs default,curly] [--colours 0.3,1.3,8] [--configs all|core] [--reference-dirs 384,1536,6144,24576]
"""
import argparse
import copy
import datetime
import hashlib
import json
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
from report_images import read_rgb
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "build" / "bin" / "hairshade"
sys.path.insert(0, str(ROOT / "build" / "python"))
BROWN = np.array([0.54, 0.91, 1.78])  # the default scene's sigma_a, eumelanin 1.3
COLOUR_NAMES = {0.3: "blond", 1.3: "brown", 8.0: "black"}
# ASG 2013 (Xu et al., "Anisotropic spherical Gaussians", SIGGRAPH Asia 2013): the lighting error of an environment
# fitted with n spherical Gaussians, relative L2, as the issue quotes it (the two ends of their curve)
ASG_ANCHOR = [(1, 9.2), (15, 0.11)]


def sigma_a(eumelanin):
    return [round(float(v), 4) for v in BROWN * eumelanin / 1.3]


def read_exr(path):
    return read_rgb(path, "pareto_report")


def key_of(*parts):
    return hashlib.sha1(json.dumps(parts, sort_keys=True).encode()).hexdigest()[:16]


# ---- scenes


def scene_file(work, hair, map_name, eumelanin, size, hdri):
    """A scene file in --work: the default scene with the hair, map and colour, absolute paths, no background."""
    s = json.loads((ROOT / "data" / "scenes" / "default.json").read_text())
    s.pop("description", None)
    if hair == "curly":
        s["hair"] = {"file": str(ROOT / "data" / "hair" / "curly.hair")}
    if map_name == "studio":
        s["lights"]["env"] = str(ROOT / "data" / "envmaps" / "studio.exr")
    else:
        s["lights"]["env"] = str(hdri / f"{map_name}.exr")
    s["params"]["sigma_a"] = sigma_a(eumelanin)
    w, h = size
    # each configuration as given: the default scene's render.error_budget would replace it by its own choice
    s["render"].update({"width": w, "height": h, "background": False, "error_budget": 0})
    tag = f"{map_name}_{hair}_{COLOUR_NAMES.get(eumelanin, eumelanin)}"
    path = work / "scenes" / f"{tag}.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(s, indent=1))
    return tag, path


def estimates(log):
    m = re.search(r"error estimate: ([0-9.e+-]+)% relative L1 over the hair per pixel, ([0-9.e+-]+)% over", log)
    return (float(m.group(1)), float(m.group(2))) if m else (float("nan"), float("nan"))


def imported_truth(folder, sc, depth):
    """A truth ground_truth_report.py made (its --work: <map>_<colour>_pathtrace_depth_<d>.exr, the default hair of the
    default scene at the same size, sigma_a and map; 2048 spp), with its estimates from scripts/reports/ground_truth.md
    (d<d> columns), or None when it has none for this scene."""
    if folder is None or sc["hair"] != "default":
        return None
    path = Path(folder) / f"{sc['map']}_{sc['colour']}_pathtrace_depth_{depth}.exr"
    if not path.exists():
        return None
    est = (float("nan"), float("nan"))
    spp = 0
    for line in (ROOT / "scripts" / "reports" / "ground_truth.md").read_text().splitlines():
        cells = [c.strip() for c in line.strip("|").split("|")]
        if len(cells) == 9 and cells[0].split()[0] == sc["map"] and cells[2] == sc["colour"]:
            spp, est = int(cells[6]), (float(cells[7].rstrip("%")), float(cells[8].rstrip("%")))
    return read_exr(path), est, spp, path


def truth(work, tag, scene, spp, depth, reuse, binary=BIN):
    """The path-traced truth of a scene (cached with its command and log), its estimates (%) and seconds. The cache
    key leaves out the binary's path (another build of the same path tracer may make it: --truth-bin)."""
    cmd = [str(binary), "render", "--scene", str(scene), "--method", "pathtrace", "--spp", str(spp), "--max-depth",
           str(depth), "--pixel-filter", "msaa4", "--quiet"]
    k = key_of(cmd[1:], scene.read_text())
    out, side = work / "truth" / f"{tag}_{k}.exr", work / "truth" / f"{tag}_{k}.json"
    out.parent.mkdir(parents=True, exist_ok=True)
    if reuse and out.exists() and side.exists():
        kept = json.loads(side.read_text())
        return read_exr(out), kept["estimates"], kept["seconds"], True
    t0 = time.time()
    r = subprocess.run(cmd + ["--out", str(out)], capture_output=True, text=True)
    seconds = time.time() - t0
    if r.returncode != 0:
        sys.exit(f"pareto_report: the truth of {tag} failed: {r.stderr.strip()}")
    est = estimates(r.stdout + r.stderr)
    side.write_text(json.dumps({"cmd": cmd, "seconds": seconds, "estimates": est, "log": r.stdout + r.stderr}))
    return read_exr(out), est, seconds, False


# ---- configurations

BASE = {"render.method": "xu", "xu.variant": "improved", "lights.count": 16, "render.max_shades": 4,
        "shading.multiple_scattering": True, "render.lod_min_width_px": 0}


def configurations(kind, reference_dirs):
    """(name, family, knob, value, sets) around the base, one knob at a time."""
    c = [("xu improved (base)", "xu improved", "base", "", {})]
    ms = [4] if kind == "quick" else [2, 3, 4, 6]
    for m in ms:
        c.append((f"xu seed m={m}", "xu seed", "m", m, {"xu.variant": "seed", "render.quadrature_intervals": m}))
    ns = [4] if kind == "quick" else [4, 8, 32, 64, 128]
    for n in ns:
        c.append((f"xu N={n}", "xu improved", "N", n, {"lights.count": n}))
    for s in ([1] if kind == "quick" else [1, 2]):
        c.append((f"xu shades={s}", "xu improved", "shades", s, {"render.max_shades": s}))
    if kind != "quick":
        for px in [0.5, 1.0]:
            c.append((f"xu LOD {px:g}px", "xu improved", "LOD", px, {"render.lod_min_width_px": px}))
        c.append(("xu MS off", "xu improved", "MS", "off", {"shading.multiple_scattering": False}))
        c.append(("table", "table", "method", "table", {"render.method": "table"}))
    for d in reference_dirs:
        c.append((f"reference {d}", "reference", "directions", d,
                  {"render.method": "reference", "render.reference_directions": d}))
    c.append(("directional", "directional", "method", "directional", {"render.method": "directional"}))
    c.append(("kajiya-kay", "kajiya-kay", "method", "kajiya-kay", {"render.method": "kajiya-kay"}))
    return c


def sets_of(extra):
    s = dict(BASE)
    s.update(extra)
    return {k: v for k, v in s.items()}


COMPILED = set()  # the shading programs this process's renderer has built (they persist across scenes)


def program_of(sets, scene):
    """What a first frame builds: the shading program, and for table its convolution table (the scene's fibre)."""
    m = sets["render.method"]
    if m == "reference":
        return ("reference",)
    return (m, sets["xu.variant"], sets.get("render.quadrature_intervals", 4), sets["shading.multiple_scattering"],
            scene if m == "table" else "")


def code_key():
    """The shader sources (glsl/, the exact model and the density march the references evaluate): part of the key of
    a cached reference, so that a change of the model renders it anew."""
    h = hashlib.sha1()
    for f in sorted((ROOT / "glsl").iterdir()):
        if f.is_file():
            h.update(f.name.encode() + f.read_bytes())
    return h.hexdigest()[:16]


def measure(renderer, work, tag, scene, name, extra, reuse, repeat, as_truth=False, rounds=False):
    """Renders a configuration: an untimed frame first where its shading program is not built yet in this process
    (llvmpipe compiles it in the frame), then `repeat` frames in a row, each timed, the image the last one's (the
    references: one frame, as one of 24,576 directions takes minutes). Consecutive frames of one configuration share
    its lights' fit and self-shadowing, which the renderer keeps from the frame before; interleaved with other
    configurations each frame would build them again (rounds: one frame here, the others timed in rounds by the
    caller). as_truth: the scene's densest reference, a
    ground truth of the reference column: cached in --work/truth with the shader sources in its key, and taken from
    there whenever it is (as the path-traced truth with --reuse or --reuse-truths). Returns (image, [ms], cached)."""
    sets = sets_of(extra)
    frames = 1 if (sets["render.method"] == "reference" or rounds) else repeat
    if as_truth:
        k = key_of(scene.read_text(), sets, code_key())
        base = work / "truth" / f"{tag}_reference_{k}"
    else:
        k = key_of(scene.read_text(), sets, frames)
        base = work / "configs" / f"{tag}_{k}"
    base.parent.mkdir(parents=True, exist_ok=True)
    if reuse and Path(str(base) + ".npy").exists() and Path(str(base) + ".json").exists():
        return np.load(str(base) + ".npy"), json.loads(Path(str(base) + ".json").read_text())["ms"], True
    ms, img = [], None
    if program_of(sets, tag) not in COMPILED:  # never timed: it compiles (and builds xu's one-time tables)
        frame = renderer.render(str(scene), set=sets)
        COMPILED.add(program_of(sets, tag))
        img = frame.linear
    while len(ms) < frames:
        frame = renderer.render(str(scene), set=sets)
        ms.append(frame.stats["wall_ms"])
        img = frame.linear
    img = np.asarray(img, dtype=np.float64)[:, :, :3]
    np.save(str(base) + ".npy", img)
    Path(str(base) + ".json").write_text(json.dumps({"name": name, "sets": sets, "ms": ms}))
    return img, ms, False


# ---- errors


def errors(a, b):
    """Relative L1, relative RMS and relative L1 of 8x8 block means of a against b, over the pixels b covers."""
    mask = b.sum(axis=2) > 0
    l1 = float(np.abs(a - b)[mask].sum() / max(b[mask].sum(), 1e-30))
    rms = float(np.sqrt(((a - b)[mask] ** 2).sum() / max((b[mask] ** 2).sum(), 1e-30)))
    n = 8
    h, w = (b.shape[0] // n) * n, (b.shape[1] // n) * n
    A = a[:h, :w].reshape(h // n, n, w // n, n, 3).mean(axis=(1, 3))
    B = b[:h, :w].reshape(h // n, n, w // n, n, 3).mean(axis=(1, 3))
    block = float(np.abs(A - B).sum() / max(B.sum(), 1e-30))
    return l1, rms, block


def pareto(points):
    """Indices of the points (time, error) no other point beats in both (ties in time: the lower error)."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], float("inf")
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


# ---- the run


def reuse_truths(args):
    return args.reuse or args.reuse_truths


def scene_dirs(args, si):
    """The reference directions of the si-th scene."""
    ref_dirs = [int(d) for d in args.reference_dirs.split(",") if d]
    return ref_dirs if (args.reference_scenes == 0 or si < args.reference_scenes) else \
        [int(d) for d in args.reference_dirs_rest.split(",") if d]


def reference_truth(args, work, renderer, si, sc):
    """The scene's densest reference, made or taken from --work/truth: (name, image, [ms], cached)."""
    d = max(scene_dirs(args, si))
    name = f"reference {d}"
    extra = {"render.method": "reference", "render.reference_directions": d}
    img, ms, cached = measure(renderer, work, sc["tag"], sc["path"], name, extra, reuse_truths(args), 1, as_truth=True)
    return name, img, ms, cached


def scene_truths(args, work, renderer, si, sc):
    """--truths-only: the scene's path-traced truth and densest reference, made where --work lacks them."""
    spp = args.spp_blond if sc["eumelanin"] < 1.0 else args.spp
    _, est, t_sec, cached = truth(work, sc["tag"], sc["path"], spp, args.depth, reuse_truths(args), args.truth_bin)
    print(f"pareto_report: {sc['tag']}: truth {t_sec:.0f} s{' (cached)' if cached else ''}, estimate "
          f"{est[0]:.2f}% a pixel, {est[1]:.2f}% over 8x8 blocks", flush=True)
    name, _, ms, cached = reference_truth(args, work, renderer, si, sc)
    print(f"pareto_report: {sc['tag']}: {name} {ms[0] / 1000:.0f} s{' (cached)' if cached else ''}", flush=True)
    return sc, [], None


def chart_scene(args, work, renderer, si, sc):
    """One scene's points: its truth, every configuration's image, time and errors, the front. Returns (the scene
    with its truth's and reference's facts, its csv rows, its figure)."""
    rows = []
    spp = args.spp_blond if sc["eumelanin"] < 1.0 else args.spp
    imported = imported_truth(args.import_truths, sc, args.depth)
    if imported:
        t_img, est, spp, source = imported
        t_sec, t_cached = float("nan"), True
        print(f"pareto_report: {sc['tag']}: truth from {source}", flush=True)
    else:
        print(f"pareto_report: {sc['tag']}: truth ({spp} spp, depth {args.depth}) ...", flush=True)
        t_img, est, t_sec, t_cached = truth(work, sc["tag"], sc["path"], spp, args.depth, reuse_truths(args),
                                            args.truth_bin)
        source = "rendered by this script"
    print(f"pareto_report: {sc['tag']}: truth {t_sec:.0f} s{' (cached)' if t_cached else ''}, estimate "
          f"{est[0]:.2f}% a pixel, {est[1]:.2f}% over 8x8 blocks", flush=True)
    sc.update({"truth_spp": spp, "truth_estimate": est, "truth_seconds": t_sec, "truth_source": str(source)})
    dirs = scene_dirs(args, si)
    configs = configurations("quick" if args.quick else "full", dirs)
    results = []

    def run(cfg):
        name, family, knob, value, extra = cfg
        try:
            if family == "reference" and value == max(dirs):  # the reference column's truth
                _, img, ms, cached = reference_truth(args, work, renderer, si, sc)
            else:
                img, ms, cached = measure(renderer, work, sc["tag"], sc["path"], name, extra, args.reuse,
                                          args.repeat, rounds=args.timing == "rounds")
        except ValueError as e:  # the engine's input error: reported, the configuration left out
            print(f"pareto_report: {sc['tag']}: {name} failed: {e}", flush=True)
            return False
        print(f"pareto_report: {sc['tag']}: {name} {np.median(ms):.0f} ms{' (cached)' if cached else ''}", flush=True)
        results.append({"name": name, "family": family, "knob": knob, "value": value, "extra": extra, "img": img,
                        "ms": ms, "cached": cached})
        return True

    for cfg in configs:
        run(cfg)
    ref_name = max((r for r in results if r["family"] == "reference"), key=lambda r: r["value"])["name"]
    ref_row = next(r for r in results if r["name"] == ref_name)
    ref_img = ref_row["img"]
    sc.update({"reference": ref_name, "reference_seconds": ref_row["ms"][0] / 1000.0,
               "reference_cached": ref_row["cached"], "truth_cached": t_cached})

    def score(r):
        r["frame_ms"] = float(np.median(r["ms"]))
        r["l1"], r["rms"], r["block"] = errors(r["img"], t_img)
        r["l1_ref"], r["rms_ref"], r["block_ref"] = errors(r["img"], ref_img)

    for r in results:
        score(r)
    # the neighbourhood of the front: pairs of the xu front members' knob changes, combined
    xu_front = [results[i] for i in pareto([(r["frame_ms"], r["l1"]) for r in results])
                if results[i]["family"].startswith("xu") and results[i]["extra"]]
    tried = {json.dumps(sets_of(r["extra"]), sort_keys=True) for r in results}
    combos = []
    for i in range(len(xu_front)):
        for j in range(i + 1, len(xu_front)):
            a, b = xu_front[i]["extra"], xu_front[j]["extra"]
            if set(a) & set(b):
                continue
            merged = dict(a, **b)
            if json.dumps(sets_of(merged), sort_keys=True) not in tried:
                combos.append((xu_front[i]["name"] + " + " + xu_front[j]["name"].replace("xu ", ""),
                               xu_front[j]["family"] if "seed" in xu_front[j]["family"] else xu_front[i]["family"],
                               "combined", "", merged))
    for cfg in combos[:args.neighbours]:
        if run(cfg):
            score(results[-1])
    # --timing rounds: `repeat` rounds over every configuration but the references, one frame each a round, so
    # that the load of a shared machine, which changes over minutes, falls on them alike (references: their one
    # frame); consecutive: measure() took them
    if args.timing == "rounds":
        timed = [r for r in results if r["family"] != "reference"]
        tkey = key_of(sc["path"].read_text(), [sets_of(r["extra"]) for r in timed], args.repeat)
        tfile = work / "timing" / f"{sc['tag']}_{tkey}.json"
        tfile.parent.mkdir(parents=True, exist_ok=True)
        if args.reuse and tfile.exists():
            rounds = json.loads(tfile.read_text())
        else:
            rounds = {r["name"]: [] for r in timed}
            for k in range(args.repeat):
                print(f"pareto_report: {sc['tag']}: timing round {k + 1} of {args.repeat} ...", flush=True)
                for r in timed:
                    rounds[r["name"]].append(
                        renderer.render(str(sc["path"]), set=sets_of(r["extra"])).stats["wall_ms"])
            tfile.write_text(json.dumps(rounds))
        for r in timed:
            r["ms"] = rounds[r["name"]]
            r["frame_ms"] = float(np.median(r["ms"]))
    front = pareto([(r["frame_ms"], r["l1"]) for r in results])
    front_ref = pareto([(r["frame_ms"], r["l1_ref"]) for r in results if r["name"] != ref_name])
    nonref = [r for r in results if r["name"] != ref_name]
    for k, r in enumerate(results):
        r["front"] = k in front
    for k, r in enumerate(nonref):
        r["front_ref"] = k in front_ref
    results_ref = ref_name
    for r in results:
        rows.append({"scene": sc["tag"], "map": sc["map"], "hair": sc["hair"], "colour": sc["colour"],
                     "config": r["name"], "family": r["family"], "knob": r["knob"], "value": r["value"],
                     "frame_ms": r["frame_ms"], "frame_ms_all": r["ms"], "l1_truth": r["l1"],
                     "rms_truth": r["rms"], "block_l1_truth": r["block"], "l1_ref": r["l1_ref"],
                     "rms_ref": r["rms_ref"], "block_l1_ref": r["block_ref"], "front_truth": r["front"],
                     "front_ref": r.get("front_ref", False), "reference": results_ref})
    figure = (sc, [dict([(k, v) for k, v in r.items() if k != "img"] + [("reference_name", ref_name)])
                   for r in results])
    return sc, rows, figure


# ---- one renderer a process: --jobs worker processes (spawned, so that none inherits a GL context), each its own

WORKER = {}


def worker_start(args, work):
    import hairshade  # the module of this build (build/python)
    WORKER.update({"args": args, "work": work, "renderer": hairshade.Renderer()})


def worker_scene(job):
    si, sc = job
    w = WORKER
    return (scene_truths if w["args"].truths_only else chart_scene)(w["args"], w["work"], w["renderer"], si, sc)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true", help="one scene (studio, default hair, brown), few configurations, "
                    "a noisier truth; writes into --work unless --out is given")
    ap.add_argument("--reuse", action="store_true", help="take truths and configurations already in --work")
    ap.add_argument("--reuse-truths", action="store_true",
                    help="take the ground truths already in --work (the path-traced truths and the densest references), "
                         "render and time every configuration anew")
    ap.add_argument("--timing", choices=["consecutive", "rounds"], default="consecutive",
                    help="consecutive: a configuration's --repeat frames in a row (its lights and shadows built once); "
                         "rounds: one frame of each configuration a round, --repeat rounds (fairer on a machine whose "
                         "load changes over minutes; every frame builds its lights and shadows again)")
    ap.add_argument("--size", default="96x72")
    ap.add_argument("--maps", default="studio,forest,courtyard",
                    help="studio (the default scene's own map) and Blender maps")
    ap.add_argument("--hairs", default="default,curly")
    ap.add_argument("--colours", default="0.3,1.3,8", help="eumelanin concentrations")
    ap.add_argument("--spp", type=int, default=2048, help="the truth's samples a pixel (blond: --spp-blond)")
    ap.add_argument("--spp-blond", type=int, default=4096,
                    help="blond hair's truth needs more samples for a 1%% block estimate (ground_truth.md)")
    ap.add_argument("--depth", type=int, default=4)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--reference-dirs", default="384,1536,6144,24576")
    ap.add_argument("--reference-scenes", type=int, default=0,
                    help="render all of --reference-dirs on the first this many scenes only (0: all), "
                         "--reference-dirs-rest on the others")
    ap.add_argument("--reference-dirs-rest", default="384,1536")
    ap.add_argument("--jobs", type=int, default=1,
                    help="scenes charted at once, each in a process of its own (llvmpipe one thread each unless "
                         "LP_NUM_THREADS is set); a scene's frames are timed in its process")
    ap.add_argument("--neighbours", type=int, default=4, help="combinations of the front's xu knobs tried a scene")
    ap.add_argument("--work", default=str(ROOT / "build" / "pareto"))
    ap.add_argument("--truth-bin", default=str(BIN), help="the hairshade that path-traces the truths")
    ap.add_argument("--truths-only", action="store_true", help="make (or check) the truths and stop")
    ap.add_argument("--import-truths", default=None,
                    help="take the truths of the default hair from ground_truth_report.py's --work folder where it has "
                         "them (their estimates from scripts/reports/ground_truth.md)")
    ap.add_argument("--note", default="", help="a paragraph for the report's header (what a reduced run left out)")
    ap.add_argument("--scene-list", default=None,
                    help="only these scenes (comma-separated tags, e.g. studio_default_brown), in this order")
    ap.add_argument("--out", default=None, help="where the csv, md and png go (default scripts/reports; --quick: --work)")
    args = ap.parse_args()
    started, load0 = time.time(), os.getloadavg()
    work = Path(args.work + ("_quick" if args.quick else ""))
    work.mkdir(parents=True, exist_ok=True)
    out_dir = Path(args.out) if args.out else (work if args.quick else ROOT / "scripts" / "reports")
    out_dir.mkdir(parents=True, exist_ok=True)
    hdri = Path(os.environ.get("HAIRSHADE_HDRI_DIR", Path.home() / ".cache" / "hairshade" / "hdri"))
    size = tuple(int(v) for v in args.size.split("x"))
    if args.quick:
        args.maps, args.hairs, args.colours, args.spp, args.spp_blond = "studio", "default", "1.3", 256, 256
        args.reference_dirs, args.repeat, args.neighbours = "384", 2, 1
    scenes = []
    for m in args.maps.split(","):
        if m != "studio" and not (hdri / f"{m}.exr").exists():
            print(f"pareto_report: {hdri / (m + '.exr')} missing (scripts/extract_blender_hdris.sh); skipped")
            continue
        for hair in args.hairs.split(","):
            for eu in [float(c) for c in args.colours.split(",")]:
                tag, path = scene_file(work, hair, m, eu, size, hdri)
                scenes.append({"tag": tag, "path": path, "map": m, "hair": hair, "colour": COLOUR_NAMES.get(eu, eu),
                               "eumelanin": eu})
    if args.scene_list:
        by_tag = {sc["tag"]: sc for sc in scenes}
        scenes = [by_tag[t] for t in args.scene_list.split(",") if t in by_tag]
    if args.jobs > 1:
        # llvmpipe's own threads would contend with the other processes' (at 96x72 one frame keeps about one core
        # busy): one thread a process unless the caller set LP_NUM_THREADS
        os.environ.setdefault("LP_NUM_THREADS", "1")
        import multiprocessing
        pool = multiprocessing.get_context("spawn").Pool(args.jobs, initializer=worker_start, initargs=(args, work))
        done = pool.imap(worker_scene, list(enumerate(scenes)))
    else:
        worker_start(args, work)
        done = map(worker_scene, enumerate(scenes))
    rows, figures, finished = [], [], []
    for sc, scene_rows, figure in done:
        finished.append(sc)
        if args.truths_only:
            continue
        rows += scene_rows
        figures.append(figure)
        # after every scene, so that a run cut short leaves the scenes it finished
        write_outputs(args, out_dir, finished, rows, figures, time.time() - started, load0, os.getloadavg(),
                      len(scenes))
    if args.jobs > 1:
        pool.close()
        pool.join()


# ---- the outputs

FAMILY_STYLE = {"xu improved": ("tab:blue", "o"), "xu seed": ("tab:cyan", "s"), "table": ("tab:green", "D"),
                "reference": ("tab:red", "^"), "directional": ("tab:orange", "v"), "kajiya-kay": ("tab:purple", "P")}


def write_outputs(args, out_dir, scenes, rows, figures, elapsed, load0, load1, planned):
    import csv
    cols = ["scene", "map", "hair", "colour", "config", "family", "knob", "value", "frame_ms", "frame_ms_all",
            "l1_truth", "rms_truth", "block_l1_truth", "l1_ref", "rms_ref", "block_l1_ref", "front_truth",
            "front_ref", "reference"]
    with open(out_dir / "speed_accuracy.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            w.writerow([(" ".join(f"{x:.1f}" for x in r[c]) if c == "frame_ms_all" else
                         (f"{r[c]:.6g}" if isinstance(r[c], float) else r[c])) for c in cols])

    # the picture: one panel a scene (time against relative L1 to the truth, the front joined and named), and the
    # N axis against ASG 2013's anchor
    n = len(figures)
    cols_p = 4 if n > 1 else 2  # two scenes a row: against the truth, against the reference
    rows_p = (2 * n + cols_p - 1) // cols_p + 1
    fig, axes = plt.subplots(rows_p, cols_p, figsize=(4.6 * cols_p, 3.6 * rows_p), squeeze=False)
    for k, (sc, res) in enumerate(figures):
        for side, (err, front_key, what) in enumerate([("l1", "front", "path-traced truth"),
                                                        ("l1_ref", "front_ref", "reference")]):
            ax = axes[(2 * k + side) // cols_p][(2 * k + side) % cols_p]
            shown = [r for r in res if not (side == 1 and r["name"] == r.get("reference_name"))
                     and np.isfinite(r[err])]
            for fam, (colour, marker) in FAMILY_STYLE.items():
                pts = [r for r in shown if r["family"] == fam]
                if pts:
                    ax.scatter([r["frame_ms"] for r in pts], [100 * r[err] for r in pts], c=colour, marker=marker,
                               s=22, label=fam, alpha=0.8)
            fr = sorted([r for r in shown if r.get(front_key)], key=lambda r: r["frame_ms"])
            ax.plot([r["frame_ms"] for r in fr], [100 * r[err] for r in fr], "k-", lw=0.8)
            for r in fr:
                ax.annotate(r["name"].replace(" (base)", ""), (r["frame_ms"], 100 * r[err]), fontsize=6,
                            xytext=(3, 3), textcoords="offset points")
            ax.set_xscale("log")
            ax.set_title(f"{sc['tag']} vs {what}" + (f" (±{sc['truth_estimate'][1]:.2f}% blocks)" if side == 0 else
                                                      f" ({res[0].get('reference_name', '')})"), fontsize=7)
            ax.set_xlabel("frame ms (llvmpipe, median)", fontsize=7)
            ax.set_ylabel(f"relative L1 vs {what}, %", fontsize=7)
            ax.tick_params(labelsize=6)
            if k == 0 and side == 0:
                ax.legend(fontsize=6)
    # the N axis: xu's error against the reference and the truth by light count, ASG 2013's anchor beside it
    ax = axes[-1][0]
    by_n = {}
    for r in rows:
        if r["knob"] == "N" or r["config"] == "xu improved (base)":
            nn = 16 if r["knob"] == "base" else int(r["value"])
            by_n.setdefault(nn, []).append((r["l1_ref"], r["l1_truth"]))
    ns = sorted(by_n)
    if ns:
        ax.plot(ns, [100 * np.median([a for a, _ in by_n[x]]) for x in ns], "o-", label="xu vs reference (median)")
        ax.plot(ns, [100 * np.median([b for _, b in by_n[x]]) for x in ns], "s-", label="xu vs truth (median)")
    ax.plot([a for a, _ in ASG_ANCHOR], [b for _, b in ASG_ANCHOR], "k*--",
            label="ASG 2013: lighting error, relative L2 (1 SG 9.2% .. 15 SG 0.11%)")
    ax.set_xscale("log", base=2)
    ax.set_yscale("log")
    ax.set_xlabel("N (SRBF lights; ASG: spherical Gaussians)", fontsize=7)
    ax.set_ylabel("error, %", fontsize=7)
    ax.legend(fontsize=6)
    ax.tick_params(labelsize=6)
    for k in range(2 * n, (rows_p - 1) * cols_p):
        axes[k // cols_p][k % cols_p].axis("off")
    for k in range(1, cols_p):
        axes[-1][k].axis("off")
    fig.tight_layout()
    fig.savefig(out_dir / "speed_accuracy.png", dpi=100)

    # the report
    def med(vals):
        return float(np.median(vals)) if vals else float("nan")

    configs = []
    for r in rows:
        if r["config"] not in configs:
            configs.append(r["config"])
    summary = []
    for c in configs:
        rs = [r for r in rows if r["config"] == c]
        summary.append({"config": c, "family": rs[0]["family"], "scenes": len(rs),
                        "ms": med([r["frame_ms"] for r in rs]), "l1": med([r["l1_truth"] for r in rs]),
                        "rms": med([r["rms_truth"] for r in rs]), "block": med([r["block_l1_truth"] for r in rs]),
                        "l1_ref": med([r["l1_ref"] for r in rs if r["config"] != r["reference"]]),
                        "fronts": sum(r["front_truth"] for r in rs), "fronts_ref": sum(r["front_ref"] for r in rs)})
    full = [s for s in summary if s["scenes"] == len(scenes)]
    niceness = os.nice(0)  # the run's own, as it was started
    command = (f"nice -n {niceness} " if niceness else "") + "/usr/bin/python3 scripts/pareto_report.py" + (
        " --quick" if args.quick else "") + (
        " --reuse" if args.reuse else "") + (" --reuse-truths" if args.reuse_truths else "") + (
        f" --size {args.size} --maps {args.maps} --hairs {args.hairs} --colours {args.colours} --spp {args.spp} "
        f"--spp-blond {args.spp_blond} --depth {args.depth} --repeat {args.repeat} --reference-dirs {args.reference_dirs}"
        f" --reference-scenes {args.reference_scenes} --reference-dirs-rest {args.reference_dirs_rest}"
        f" --neighbours {args.neighbours} --timing {args.timing} --jobs {args.jobs}"
        + (f" --import-truths {args.import_truths}" if args.import_truths else "")
        + (f" --scene-list {args.scene_list}" if args.scene_list else ""))
    cached_truths = sum(1 for sc in scenes if sc.get("truth_cached"))
    cached_refs = sum(1 for sc in scenes if sc.get("reference_cached"))
    md = ["# Speed against accuracy (issue 16 §1)", "",
          f"Generated {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC by `{command}` in {elapsed / 60:.0f} minutes "
          f"(load average {load0[0]:.1f} at the start, {load1[0]:.1f} at the end, on a 2-core machine; llvmpipe, no "
          "GPU; times indicative"
          + (f"; {args.jobs} scenes at once, each in its own process" if args.jobs > 1 else "")
          + (f"; llvmpipe with LP_NUM_THREADS={os.environ['LP_NUM_THREADS']}" if "LP_NUM_THREADS" in os.environ
             else "")
          + "). "
          + (f"**Cut short: {len(scenes)} of the {planned} scenes planned.** " if len(scenes) < planned else "")
          + (f"The ground truths were taken from --work, made by an earlier run of this script: {cached_truths} "
             f"path-traced truths and {cached_refs} densest references of the {len(scenes)} scenes (their seconds "
             "in the table below; the rest made in this run). " if cached_truths or cached_refs else "")
          + f"{len(scenes)} scenes, {args.size}, each the default scene (camera, head, self-shadowing, dual scattering) "
          "with a hair, a map and a colour, no background. ![chart](speed_accuracy.png)", ""]
    if args.note:
        md += [args.note, ""]
    timing = (f"median of {args.repeat} frames in a row (the configuration's lights and self-shadowing built once, "
              "before the first), after an untimed frame where the program was not built yet in the process; the "
              "image is the last frame's" if args.timing == "consecutive" else
              f"median of {args.repeat} frames taken in {args.repeat} rounds over the scene's configurations (one "
              "frame each a round, so that the shared machine's load, which changes over minutes, falls on all "
              "alike), after a first frame for the image (and an untimed one before it where the program was not "
              "built yet in the process)")
    md += ["**Measures.** Frame time: the Python module's frame wall time (visibility + shading + display; the hair, "
           "the lights' fit and the self-shadowing are built before it), " + timing + "; "
           "the references' time is their one frame's (their program's compile in an untimed one before; the "
           "densest's, a ground truth cached in --work, the frame of the run that made it). "
           "Error over the pixels the truth covers (hair and head): relative L1, relative RMS and the "
           "relative L1 of 8×8 block means (the shading with sub-pixel coverage averaged out). No packaged "
           "perceptual measure was at hand (no FLIP, LPIPS or scikit-image on this machine; pip and Debian "
           "python3 packages checked), so the block L1 is the third measure. The truth: `render --method "
           f"pathtrace --max-depth {args.depth} --pixel-filter msaa4`, {args.spp} samples a pixel ({args.spp_blond} "
           "for blond), its own error estimate in the table below; the reference column: against the scene's "
           "densest `reference` (the exact S over the map's directions, shadowed through the density volume), "
           "which isolates the closed forms' and the lights' error from the shadowing's and multiple scattering's.",
           "",
           "**Configurations**, one knob at a time around the base (xu improved, 16 lights, 4 shades a pixel, dual "
           "scattering on, no level of detail): xu's seed variant at m 2, 3, 4, 6; N 4, 8, 32, 64, 128; shades 1, "
           "2; level of detail at 0.5 and 1 px (`render.lod_min_width_px`); multiple scattering off; `table` (its "
           "one size: the table's axes, 64×24×32×10, are fixed in the code, no knob); `reference` at the "
           "directions listed; the baselines `directional` (each SRBF light a directional light of its power "
           "through the exact S, dual scattering as xu's) and `kajiya-kay` (docs/rendering.md); then up to "
           f"{args.neighbours} pairs of the front's xu knobs combined (named a + b).", ""]
    md += ["## The truth and the reference a scene", "",
           "| scene | truth spp | estimate a pixel | estimate over 8×8 blocks | seconds | made by | the reference compared "
           "| its seconds |", "|---|---:|---:|---:|---:|---|---|---:|"]
    for sc in scenes:
        e = sc["truth_estimate"]
        made = ("this script" if sc["truth_source"] == "rendered by this script" else
                f"`ground_truth_report.py` (`{Path(sc['truth_source']).name}`; estimates from ground_truth.md)")
        cached = " (cached)" if sc.get("truth_cached") else ""
        ref_cached = " (cached)" if sc.get("reference_cached") else ""
        md.append(f"| {sc['tag']} | {sc['truth_spp']} | {e[0]:.2f}% | {e[1]:.2f}% | {sc['truth_seconds']:.0f}{cached} "
                  f"| {made} | {sc.get('reference', '')} | {sc.get('reference_seconds', float('nan')):.0f}{ref_cached} |")
    md += ["", "## Every configuration, medians over the scenes", "",
           "| configuration | scenes | frame ms | L1 vs truth | RMS vs truth | 8×8 block L1 vs truth | L1 vs reference "
           "| on the front (truth) | on the front (reference) |", "|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for s in summary:
        md.append(f"| {s['config']} | {s['scenes']} | {s['ms']:.0f} | {100 * s['l1']:.1f}% | {100 * s['rms']:.1f}% | "
                  f"{100 * s['block']:.1f}% | {100 * s['l1_ref']:.2f}% | {s['fronts']} | {s['fronts_ref']} |")
    md += ["", "## The front a scene (against the truth)", "",
           "| scene | front, fastest first: configuration (frame ms, L1 vs truth) |", "|---|---|"]
    for sc, res in figures:
        fr = sorted([r for r in res if r["front"]], key=lambda r: r["frame_ms"])
        md.append(f"| {sc['tag']} | " + "; ".join(f"{r['name']} ({r['frame_ms']:.0f}, {100 * r['l1']:.1f}%)" for r in fr)
                  + " |")
    md += ["", "## The front a scene (against the reference)", "",
           "| scene | front, fastest first: configuration (frame ms, L1 vs reference) |", "|---|---|"]
    for sc, res in figures:
        fr = sorted([r for r in res if r.get("front_ref")], key=lambda r: r["frame_ms"])
        md.append(f"| {sc['tag']} | " + "; ".join(f"{r['name']} ({r['frame_ms']:.0f}, {100 * r['l1_ref']:.2f}%)"
                                                  for r in fr) + " |")
    # what to pick, from the medians of the configurations rendered on every scene
    md += ["", "## What to pick", ""]
    if full:
        fast = [s for s in full if s["family"] != "reference"]
        final = min(fast, key=lambda s: s["l1_ref"])
        def fastest_within(limit):
            return min([s for s in fast if s["l1_ref"] <= limit], key=lambda s: s["ms"])
        editing, preview = fastest_within(1.25 * final["l1_ref"]), fastest_within(2.0 * final["l1_ref"])
        best_truth = min(fast, key=lambda s: s["l1"])
        refs = [s for s in full if s["family"] == "reference"]
        floor = min(refs, key=lambda s: s["l1"]) if refs else None
        md += [
            f"From the medians over the {len(scenes)} scenes, by the error against the reference (the rule in "
            "brackets; the references themselves excluded, as no interactive frame affords them). The error "
            "against the truth does not rank the fast configurations: "
            + (f"the reference itself is {100 * floor['l1']:.1f}% from it (`{floor['config']}`), " if floor else "")
            + f"and the fast configurations are {100 * min(s['l1'] for s in fast):.1f}–"
            f"{100 * max(s['l1'] for s in fast):.1f}% from it: that floor is the density volume's shadowing and the "
            "multiple scattering (scripts/reports/ground_truth.md), which every SRBF method shares.",
            f"- **Final images** (the most accurate): `{final['config']}`, {100 * final['l1_ref']:.2f}% against the "
            f"reference, {100 * final['l1']:.1f}% against the truth, {final['ms']:.0f} ms.",
            f"- **Editing** (the fastest within 1.25× of that): `{editing['config']}`, {100 * editing['l1_ref']:.2f}%, "
            f"{editing['ms']:.0f} ms.",
            f"- **Previews** (the fastest within 2×): `{preview['config']}`, {100 * preview['l1_ref']:.2f}%, "
            f"{preview['ms']:.0f} ms.",
            f"- Against the truth the lowest median is `{best_truth['config']}` ({100 * best_truth['l1']:.1f}%, "
            f"{best_truth['ms']:.0f} ms).",
        ]
        base = next((s for s in full if s["config"] == "xu improved (base)"), None)
        for b in ("directional", "kajiya-kay"):
            s = next((x for x in full if x["config"] == b), None)
            if s and base:
                md.append(f"- **{b}** (baseline): {100 * s['l1']:.1f}% against the truth and {100 * s['l1_ref']:.2f}% "
                          f"against the reference in {s['ms']:.0f} ms, where the base xu is {100 * base['l1']:.1f}% "
                          f"and {100 * base['l1_ref']:.2f}% in {base['ms']:.0f} ms: what the closed forms buy.")
    md += ["", "## The N axis and ASG 2013's anchor", "",
           "Xu et al. 2013 (anisotropic spherical Gaussians) report the lighting error of an environment fitted with "
           "spherical Gaussians falling from 9.2% relative L2 with 1 lobe to 0.11% with 15 (as issue 16 quotes it). "
           "Here the error by N (medians over the scenes; against the reference it holds the fit's error with the "
           "convolution's, against the truth the shadowing's and multiple scattering's too):", "",
           "| N | xu vs reference | xu vs truth |", "|---:|---:|---:|"]
    by_n = {}
    for r in rows:
        if r["knob"] == "N" or r["config"] == "xu improved (base)":
            nn = 16 if r["knob"] == "base" else int(r["value"])
            by_n.setdefault(nn, []).append((r["l1_ref"], r["l1_truth"]))
    for nn in sorted(by_n):
        md.append(f"| {nn} | {100 * med([a for a, _ in by_n[nn]]):.2f}% | {100 * med([b for _, b in by_n[nn]]):.1f}% |")
    md += ["", "Every point: `speed_accuracy.csv` (frame_ms_all: the timed frames)."]
    (out_dir / "speed_accuracy.md").write_text("\n".join(md) + "\n")
    if len(scenes) == planned:
        print("\n".join(md))


if __name__ == "__main__":
    main()
