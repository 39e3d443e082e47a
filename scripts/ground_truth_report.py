#!/usr/bin/env python3
"""Ground truth (issue 13): the path tracer against the reference and xu, on the default scene and Blender maps.

For each scene and hair colour (blond, brown, black: eumelanin 0.3, 1.3, 8) it renders, without the
background so that the relative L1 is over the hair (and the head):
  pathtrace at depth 1 (single scattering, ray-traced shadows) and at depth D (multiple scattering),
  the reference (the exact S against the map, shadows through the density volume), and xu with and
  without dual scattering (shading.multiple_scattering, when the build has it),
then writes scripts/reports/ground_truth.md (the errors, the path tracer's own error estimate, the times)
and ground_truth.png (the images and false-colour differences from the deepest path-traced image).

Needs a build (scripts/build.sh), python3-numpy, python3-matplotlib and python3-openimageio (Debian; the
script runs under /usr/bin/python3), and for the Blender maps scripts/extract_blender_hdris.sh.
Usage: /usr/bin/python3 scripts/ground_truth_report.py [--size 96x72] [--spp1 2048] [--sppd 512] [--depth 4]
"""
import argparse
import datetime
import os
import re
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import OpenImageIO as oiio
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "build" / "bin" / "hairshade"
# eumelanin -> sigma_a: app/editor/melanin.cpp's spectra scale linearly; 1.3 gives the default scene's brown
BROWN = np.array([0.54, 0.91, 1.78])
COLOURS = {"blond": 0.3, "brown": 1.3, "black": 8.0}


def sigma_a(eumelanin):
    s = BROWN * eumelanin / 1.3
    return ",".join(f"{v:.4f}" for v in s)


def read(path):
    inp = oiio.ImageInput.open(str(path))
    if inp is None:
        sys.exit(f"ground_truth_report: cannot read {path}")
    px = inp.read_image(format="float")
    inp.close()
    return np.asarray(px)[:, :, :3]


def render(out, scene, sets, extra=()):
    cmd = [str(BIN), "render", "--scene", str(scene), "--out", str(out)] + list(extra)
    for s in sets:
        cmd += ["--set", s]
    t0 = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True)
    ms = (time.time() - t0) * 1000.0
    if r.returncode != 0:
        return None, ms, r.stderr.strip()
    return out, ms, r.stdout + r.stderr


def hair_l1(a, b):
    """Relative L1 of a against b over the pixels b covers (the background is off: zero elsewhere)."""
    mask = b.sum(axis=2) > 0
    return float(np.abs(a - b)[mask].sum() / max(b[mask].sum(), 1e-30))


def block_l1(a, b, n=8):
    """Relative L1 of n x n block means: the shading's difference with the pixels' coverage averaged out
    (sub-pixel fibres flip the raster's four samples and the path tracer's alike, but not in the same pixels)."""
    h, w = (b.shape[0] // n) * n, (b.shape[1] // n) * n
    A = a[:h, :w].reshape(h // n, n, w // n, n, 3).mean(axis=(1, 3))
    B = b[:h, :w].reshape(h // n, n, w // n, n, 3).mean(axis=(1, 3))
    return float(np.abs(A - B).sum() / max(B.sum(), 1e-30))


def tonemap(img, exposure):
    x = np.clip(img * exposure, 0, None)
    return np.clip(x / (1.0 + x), 0, 1) ** (1 / 2.2)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="96x72")
    ap.add_argument("--spp1", type=int, default=2048, help="path tracer samples at depth 1")
    ap.add_argument("--sppd", type=int, default=512, help="path tracer samples at the full depth")
    ap.add_argument("--depth", type=int, default=4)
    ap.add_argument("--pixel-filter", default="msaa4",
                    help="the path tracer's: msaa4 (the raster's four sample points, so that sub-pixel fibres are "
                         "covered as the raster covers them and the differences are the integrators') or box")
    ap.add_argument("--maps", default="forest", help="Blender maps besides the default scene's studio map")
    ap.add_argument("--work", default=str(ROOT / "build" / "ground_truth"))
    args = ap.parse_args()
    w, h = args.size.split("x")
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    hdri = Path(os.environ.get("HAIRSHADE_HDRI_DIR", Path.home() / ".cache" / "hairshade" / "hdri"))
    scenes = [("studio (default scene)", [])]
    for m in [x for x in args.maps.split(",") if x]:
        if (hdri / f"{m}.exr").exists():
            scenes.append((f"{m} (Blender)", [f"lights.env={hdri / (m + '.exr')}"]))
        else:
            print(f"ground_truth_report: {hdri / (m + '.exr')} missing (scripts/extract_blender_hdris.sh); skipped")
    default = ROOT / "data" / "scenes" / "default.json"
    base = [f"render.width={w}", f"render.height={h}", "render.background=false"]
    # the build has dual scattering when it takes its key
    has_dual = render(work / "probe.exr", default, base + ["shading.multiple_scattering=false"])[0] is not None

    rows, figures = [], []
    for scene_name, scene_sets in scenes:
        for colour, eu in COLOURS.items():
            tag = f"{scene_name.split()[0]}_{colour}"
            sets = base + scene_sets + [f"sigma_a={sigma_a(eu)}"]
            runs = {
                "pathtrace depth 1": (sets, ["--method", "pathtrace", "--spp", str(args.spp1), "--max-depth", "1",
                                              "--pixel-filter", args.pixel_filter]),
                f"pathtrace depth {args.depth}": (
                    sets, ["--method", "pathtrace", "--spp", str(args.sppd), "--max-depth", str(args.depth),
                           "--pixel-filter", args.pixel_filter]),
                "reference": (sets + ["render.method=reference"], []),
                "xu": (sets + (["shading.multiple_scattering=false"] if has_dual else []), []),
            }
            if has_dual:
                runs["xu + dual"] = (sets + ["shading.multiple_scattering=true"], [])
            imgs, times, notes = {}, {}, {}
            for name, (s, extra) in runs.items():
                out = work / f"{tag}_{name.replace(' ', '_').replace('+', 'and')}.exr"
                print(f"ground_truth_report: {tag}: {name} ...", flush=True)
                path, ms, log = render(out, default, s, extra)
                if path is None:
                    sys.exit(f"ground_truth_report: {tag} {name} failed: {log}")
                imgs[name], times[name] = read(path), ms
                m = re.search(r"error estimate: ([0-9.]+)%", log)
                if m:
                    notes[name] = float(m.group(1))
            truth = f"pathtrace depth {args.depth}"
            row = {"scene": scene_name, "colour": colour, "times": times, "estimates": notes, "l1": {}}
            for name in imgs:
                if name != truth:
                    row["l1"][name] = hair_l1(imgs[name], imgs[truth])
            row["shadowing"] = hair_l1(imgs["reference"], imgs["pathtrace depth 1"])
            row["shadowing_blocks"] = block_l1(imgs["reference"], imgs["pathtrace depth 1"])
            row["sum_ratio"] = float(imgs["reference"].sum() / max(imgs["pathtrace depth 1"].sum(), 1e-30))
            row["blocks"] = {name: block_l1(imgs[name], imgs[truth]) for name in imgs if name != truth}
            row["xu_vs_pt1"] = hair_l1(imgs["xu"], imgs["pathtrace depth 1"])
            row["ms_gain"] = float(imgs[truth].sum() / max(imgs["pathtrace depth 1"].sum(), 1e-30))
            rows.append(row)
            figures.append((tag, imgs, truth))

    # the picture: one row a scene and colour, the images then |x - truth| / truth in false colour
    names = list(figures[0][1].keys())
    fig, axes = plt.subplots(len(figures), 2 * len(names) - 1, figsize=(2.0 * (2 * len(names) - 1), 1.6 * len(figures)))
    axes = np.atleast_2d(axes)
    for r, (tag, imgs, truth) in enumerate(figures):
        t = imgs[truth]
        exposure = 1.0 / max(np.percentile(t[t.sum(axis=2) > 0], 90), 1e-6) if (t.sum(axis=2) > 0).any() else 1.0
        c = 0
        for name in names:
            axes[r, c].imshow(tonemap(imgs[name], exposure))
            axes[r, c].set_title(name if r == 0 else "", fontsize=6)
            axes[r, c].set_ylabel(tag if c == 0 else "", fontsize=6)
            c += 1
        for name in names:
            if name == truth:
                continue
            mask = t.sum(axis=2) > 0
            d = np.zeros(t.shape[:2])
            d[mask] = np.abs(imgs[name] - t).sum(axis=2)[mask] / np.maximum(t.sum(axis=2)[mask], 1e-6)
            axes[r, c].imshow(d, cmap="inferno", vmin=0, vmax=1)
            axes[r, c].set_title(f"|{name} - truth|" if r == 0 else "", fontsize=6)
            c += 1
    for a in axes.flat:
        a.set_xticks([]), a.set_yticks([])
    fig.tight_layout()
    out_png = ROOT / "scripts" / "reports" / "ground_truth.png"
    fig.savefig(out_png, dpi=110)

    truth = f"pathtrace depth {args.depth}"
    md = [
        "# Ground truth: the path tracer against the reference and xu (issue 13)",
        "",
        f"Generated {datetime.date.today()} by `/usr/bin/python3 scripts/ground_truth_report.py --size {args.size} "
        f"--spp1 {args.spp1} --sppd {args.sppd} --depth {args.depth} --maps {args.maps} --pixel-filter {args.pixel_filter}` "
        "on a 2-core machine "
        "(llvmpipe, no GPU). Images without the background, so that the relative L1 is over the hair and the head. "
        f"The truth is `pathtrace --max-depth {args.depth}`; its own error estimate (half the relative L1 between "
        "its even- and odd-sample images) is given beside it. ![images and differences](ground_truth.png)",
        "",
        f"| scene | hair | pathtrace d1 estimate | pathtrace d{args.depth} estimate | reference vs truth | xu vs truth "
        + ("| xu + dual vs truth " if any("xu + dual" in r["l1"] for r in rows) else "")
        + f"| shadowing: reference vs pathtrace d1 | xu vs pathtrace d1 | d{args.depth} / d1 brightness |",
        "|---|---|---:|---:|---:|---:|" + ("---:|" if any("xu + dual" in r["l1"] for r in rows) else "")
        + "---:|---:|---:|",
    ]
    for r in rows:
        e = r["estimates"]
        cells = [r["scene"], r["colour"], f"{e.get('pathtrace depth 1', float('nan')):.1f}%",
                 f"{e.get(truth, float('nan')):.1f}%", f"{r['l1']['reference']:.3f}", f"{r['l1']['xu']:.3f}"]
        if "xu + dual" in r["l1"]:
            cells.append(f"{r['l1']['xu + dual']:.3f}")
        cells += [f"{r['shadowing']:.3f}", f"{r['xu_vs_pt1']:.3f}", f"{r['ms_gain']:.2f}"]
        md.append("| " + " | ".join(cells) + " |")
    md += ["", "The same differences over 8 x 8 pixel blocks (block means compared: the shading's difference with the "
           "coverage of sub-pixel fibres averaged out), and the reference's total over depth 1's:", ""]
    bn = [n for n in rows[0]["blocks"]]
    md.append("| scene | hair | " + " | ".join(f"{n} vs truth" for n in bn) + " | reference vs pathtrace d1 | "
              "reference / pathtrace d1 total |")
    md.append("|---|---|" + "---:|" * (len(bn) + 2))
    for r in rows:
        md.append(f"| {r['scene']} | {r['colour']} | " + " | ".join(f"{r['blocks'][n]:.3f}" for n in bn)
                  + f" | {r['shadowing_blocks']:.3f} | {r['sum_ratio']:.3f} |")
    md += ["", "Times (ms, wall, each a whole `hairshade render` run: scene, lights from the fit cache, shadows, frame):", ""]
    names = list(rows[0]["times"].keys())
    md.append("| scene | hair | " + " | ".join(names) + " |")
    md.append("|---|---|" + "---:|" * len(names))
    for r in rows:
        md.append(f"| {r['scene']} | {r['colour']} | " + " | ".join(f"{r['times'][n]:.0f}" for n in names) + " |")
    md.append("")
    (ROOT / "scripts" / "reports" / "ground_truth.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
