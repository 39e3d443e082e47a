#!/usr/bin/env python3
"""Ground truth (issue 13): the path tracer against the reference and xu, on the default scene and Blender maps.

For each scene and hair colour (blond, brown, black: eumelanin 0.3, 1.3, 8) it renders, without the
background so that the relative L1 is over the hair (and the head):
  pathtrace at depth 1 (single scattering, ray-traced shadows) and at depth D (multiple scattering),
  the reference (the exact S against the map, shadows through the density volume), and xu with and
  without dual scattering (shading.multiple_scattering, when the build has it),
then writes scripts/reports/ground_truth.md (the errors, the path tracer's own error estimates per pixel and
over 8x8 blocks, the times) and ground_truth.png (the images and false-colour differences from the deepest
path-traced image). Each render's image, time and printed log are kept in --work; --reuse takes them from
there instead of rendering again (same options only: the log records the command).

Needs a build (scripts/build.sh), python3-numpy, python3-matplotlib and python3-openimageio (Debian; the
script runs under /usr/bin/python3), and for the Blender maps scripts/extract_blender_hdris.sh.
With --energy-conserving every render takes shading.energy_conserving=true (M_p with unit area over
theta_i: the fibre's albedo at most 1, so multiple scattering converges with the depth), the blond scenes
are also rendered at twice the depth to show how far the truth is from its limit, and the report is
ground_truth_conserving.{md,png}.
Usage: /usr/bin/python3 scripts/ground_truth_report.py [--size 96x72] [--spp1 2048] [--sppd 512] [--depth 4]
       [--maps forest,courtyard] [--pixel-filter msaa4] [--more-lights 64] [--energy-conserving] [--reuse]
"""
import argparse
import datetime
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
# eumelanin -> sigma_a: app/editor/melanin.cpp's spectra scale linearly; 1.3 gives the default scene's brown
BROWN = np.array([0.54, 0.91, 1.78])
COLOURS = {"blond": 0.3, "brown": 1.3, "black": 8.0}
SCAN = (0.8, 1.0, 1.2, 1.4, 1.6, 2.0)  # the dual term's scales the report tries


def sigma_a(eumelanin):
    s = BROWN * eumelanin / 1.3
    return ",".join(f"{v:.4f}" for v in s)


def read(path):
    return read_rgb(path, "ground_truth_report")


def render(out, scene, sets, extra=(), reuse=False):
    cmd = [str(BIN), "render", "--scene", str(scene), "--out", str(out)] + list(extra)
    for s in sets:
        cmd += ["--set", s]
    side = Path(str(out) + ".json")  # the run's command, time and log, for --reuse
    if reuse and side.exists() and Path(out).exists():
        kept = json.loads(side.read_text())
        if kept.get("cmd") == cmd:
            return out, kept["ms"], kept["log"]
    t0 = time.time()
    r = subprocess.run(cmd, capture_output=True, text=True)
    ms = (time.time() - t0) * 1000.0
    if r.returncode != 0:
        return None, ms, r.stderr.strip()
    side.write_text(json.dumps({"cmd": cmd, "ms": ms, "log": r.stdout + r.stderr}))
    return out, ms, r.stdout + r.stderr


def estimates(log):
    """The path tracer's printed error estimates (per pixel, over its 8x8 blocks), in %, or None."""
    m = re.search(r"error estimate: ([0-9.e+-]+)% relative L1 over the hair per pixel, ([0-9.e+-]+)% over", log)
    return (float(m.group(1)), float(m.group(2))) if m else None


def concentration(path):
    """How narrow a map's light is: the share of its power (luminance x solid angle) in its brightest 1% of
    the sphere (a sun or a studio's key lights near 1, an overcast sky near 0.01)."""
    p = read(path)
    h, w = p.shape[:2]
    sa = np.repeat(np.sin((np.arange(h) + 0.5) / h * np.pi)[:, None], w, axis=1).ravel()
    lum = (p * np.array([0.2126, 0.7152, 0.0722])).sum(axis=2).ravel()
    order = np.argsort(-lum)
    power = np.cumsum((lum * sa)[order]) / max((lum * sa).sum(), 1e-30)
    area = np.cumsum(sa[order]) / sa.sum()
    return float(power[np.searchsorted(area, 0.01)])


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


def span_of(vals, f=".3f"):
    return f"{min(vals):{f}}-{max(vals):{f}}" if len(vals) > 1 else (f"{vals[0]:{f}}" if vals else "n/a")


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
    ap.add_argument("--maps", default="forest,courtyard", help="Blender maps besides the default scene's studio map")
    ap.add_argument("--work", default=str(ROOT / "build" / "ground_truth"))
    ap.add_argument("--reuse", action="store_true", help="take renders already in --work made by the same command")
    ap.add_argument("--more-lights", type=int, default=0,
                    help="also xu and xu + dual with lights.count at this (the default scene fits 16 SRBFs)")
    ap.add_argument("--energy-conserving", action="store_true",
                    help="shading.energy_conserving=true everywhere; writes ground_truth_conserving.{md,png}")
    args = ap.parse_args()
    conserving = args.energy_conserving
    stem = "ground_truth_conserving" if conserving else "ground_truth"
    if conserving and args.work == str(ROOT / "build" / "ground_truth"):
        args.work = str(ROOT / "build" / stem)
    w, h = args.size.split("x")
    work = Path(args.work)
    work.mkdir(parents=True, exist_ok=True)
    hdri = Path(os.environ.get("HAIRSHADE_HDRI_DIR", Path.home() / ".cache" / "hairshade" / "hdri"))
    scenes = [("studio (default scene)", [])]
    maps = {"studio (default scene)": ROOT / "data" / "envmaps" / "studio.exr"}
    for m in [x for x in args.maps.split(",") if x]:
        if (hdri / f"{m}.exr").exists():
            scenes.append((f"{m} (Blender)", [f"lights.env={hdri / (m + '.exr')}"]))
            maps[f"{m} (Blender)"] = hdri / f"{m}.exr"
        else:
            print(f"ground_truth_report: {hdri / (m + '.exr')} missing (scripts/extract_blender_hdris.sh); skipped")
    default = ROOT / "data" / "scenes" / "default.json"
    base = [f"render.width={w}", f"render.height={h}", "render.background=false"]
    if conserving:
        base.append("shading.energy_conserving=true")
    full = ["render.error_budget=0"]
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
                # the raster's methods at the full configuration: the default scene's error budget would
                # choose fewer lights or the table (render.error_budget)
                "reference": (sets + full + ["render.method=reference"], []),
                "xu": (sets + full + (["shading.multiple_scattering=false"] if has_dual else []), []),
            }
            if has_dual:
                runs["xu + dual"] = (sets + full + ["shading.multiple_scattering=true"], [])
            if args.more_lights:  # the same with the map fitted by more SRBFs (the 16-light fit darkens the TT)
                more = [f"lights.count={args.more_lights}"]
                runs[f"xu {args.more_lights} lights"] = (
                    sets + full + more + (["shading.multiple_scattering=false"] if has_dual else []), [])
                if has_dual:
                    runs[f"xu + dual {args.more_lights} lights"] = (
                        sets + full + more + ["shading.multiple_scattering=true"], [])
            deeper = f"pathtrace depth {2 * args.depth}"
            if conserving and colour == "blond":  # how far the truth's depth is from the limit
                runs[deeper] = (sets, ["--method", "pathtrace", "--spp", str(args.sppd), "--max-depth",
                                       str(2 * args.depth), "--pixel-filter", args.pixel_filter])
            imgs, times, notes = {}, {}, {}
            for name, (s, extra) in runs.items():
                out = work / f"{tag}_{name.replace(' ', '_').replace('+', 'and')}.exr"
                print(f"ground_truth_report: {tag}: {name} ...", flush=True)
                path, ms, log = render(out, default, s, extra, args.reuse)
                if path is None:
                    sys.exit(f"ground_truth_report: {tag} {name} failed: {log}")
                imgs[name], times[name] = read(path), ms
                if estimates(log):
                    notes[name] = estimates(log)
                    print(f"ground_truth_report:   {ms / 1000:.0f} s, error estimate {notes[name][0]:.2f}% per pixel, "
                          f"{notes[name][1]:.2f}% over 8x8 blocks", flush=True)
            truth = f"pathtrace depth {args.depth}"
            deeper_img = imgs.pop(deeper, None)  # the truth's check, not charted
            times.pop(deeper, None), notes.pop(deeper, None)
            row = {"scene": scene_name, "colour": colour, "times": times, "estimates": notes, "l1": {},
                   "concentration": concentration(maps[scene_name])}
            for name in imgs:
                if name != truth:
                    row["l1"][name] = hair_l1(imgs[name], imgs[truth])
            row["shadowing"] = hair_l1(imgs["reference"], imgs["pathtrace depth 1"])
            row["shadowing_blocks"] = block_l1(imgs["reference"], imgs["pathtrace depth 1"])
            row["sum_ratio"] = float(imgs["reference"].sum() / max(imgs["pathtrace depth 1"].sum(), 1e-30))
            row["blocks"] = {name: block_l1(imgs[name], imgs[truth]) for name in imgs if name != truth}
            row["xu_vs_pt1"] = hair_l1(imgs["xu"], imgs["pathtrace depth 1"])
            row["ms_gain"] = float(imgs[truth].sum() / max(imgs["pathtrace depth 1"].sum(), 1e-30))
            # the dual term scaled as a whole (as Zinke's density factors d_f = d_b would, to first order): how
            # far the goal is from a retuned term, the single scattering's shadows as they are
            lit = f" {args.more_lights} lights" if args.more_lights else ""
            if f"xu + dual{lit}" in imgs:
                single, both = imgs[f"xu{lit}"], imgs[f"xu + dual{lit}"]
                row["dual_scan"] = {k: block_l1(single + k * (both - single), imgs[truth]) for k in SCAN}
            if deeper_img is not None:
                row["deeper_gain"] = float(deeper_img.sum() / max(imgs[truth].sum(), 1e-30))
            row["xu_over_d1"] = float(imgs["xu"].sum() / max(imgs["pathtrace depth 1"].sum(), 1e-30))
            if "xu + dual" in imgs:
                row["dual_gain"] = float(imgs["xu + dual"].sum() / max(imgs["xu"].sum(), 1e-30))
                row["dual_over_ms"] = float((imgs["xu + dual"].sum() - imgs["xu"].sum())
                                            / max(imgs[truth].sum() - imgs["pathtrace depth 1"].sum(), 1e-30))
                rgb = {n: imgs[n].reshape(-1, 3).sum(axis=0) for n in ("xu + dual", "xu", truth, "pathtrace depth 1")}
                row["dual_over_ms_rgb"] = [float(v) for v in (rgb["xu + dual"] - rgb["xu"]) / np.maximum(
                    rgb[truth] - rgb["pathtrace depth 1"], 1e-30)]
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
    out_png = ROOT / "scripts" / "reports" / f"{stem}.png"
    fig.savefig(out_png, dpi=110)

    truth = f"pathtrace depth {args.depth}"
    d = args.depth
    dual = any("xu + dual" in r["l1"] for r in rows)
    pt1 = "pathtrace depth 1"
    command = (f"nice -n 19 /usr/bin/python3 scripts/ground_truth_report.py --size {args.size} --spp1 {args.spp1} "
               f"--sppd {args.sppd} --depth {d} --maps {args.maps} --pixel-filter {args.pixel_filter}"
               + (f" --more-lights {args.more_lights}" if args.more_lights else "")
               + (" --energy-conserving" if conserving else ""))
    md = [
        "# Ground truth: the path tracer against the reference and xu (issue 13)"
        + (", M_p energy conserving" if conserving else ""),
        "",
        f"Generated {datetime.date.today()} by `{command}` on a 2-core machine shared with other work "
        "(llvmpipe, no GPU; times indicative). Each scene is the default scene (its hair, head, camera and "
        "shadows) under a map, blond, brown and black (eumelanin 0.3, 1.3, 8). Images without the background, "
        "so that the relative L1 is over the hair and the head (the pixels the truth covers). "
        "The picture: one row a scene and hair, the images tone-mapped alike (the truth's 90th percentile), then "
        "each one's |x - truth| / truth per pixel (channels summed) in false colour, black 0 to yellow 1 or more. "
        f"![images and differences]({stem}.png)",
        "",
    ]
    if conserving:
        deep = [r["deeper_gain"] for r in rows if "deeper_gain" in r]
        md += [
            "**Every image with `shading.energy_conserving=true`**: M_p with unit area over theta_i, every lobe of S "
            "halved in the fast methods, the reference and each of the path tracer's scatterings, and the dual "
            "scattering term halved with them (its response lobes have unit area in theta_h like the seed's M_p; "
            "its attenuations, N_p's energies over phi, do not depend on M_p). The fibre's albedo without "
            "absorption is then 0.67-1.08, 0.93 on average (docs/rendering.md), and multiple scattering converges "
            f"with the depth: **the truth is `pathtrace --max-depth {d}`**, and the blond scenes rendered at depth "
            f"{2 * d} are {span_of(deep, '.3f')}x as bright as at depth {d} (the part of the limit the truth "
            "misses; brown and black hair lose less at each scattering). The seed's model, where blond "
            "hair grows with the depth without a limit, is in ground_truth.md.",
            ""]
    else:
        md += [
        f"**The truth is `pathtrace --max-depth {d}`, not the limit of deep paths.** The seed's Marschner model is "
        "not energy conserving: M_p has unit area in theta_h, so over theta_i its area is 2, and the fibre's "
        "albedo without absorption is 1.6-2.0 (docs/rendering.md). In lightly absorbing (blond) hair a path "
        "gains energy at each scattering and the image grows with the depth instead of converging "
        "(the d/d1 brightness column below); the report takes depth "
        f"{d} as the truth, so its multiple scattering is a choice of depth, not a limit. "
        "`--energy-conserving` makes the same report with M_p of unit area over theta_i, where it converges "
        "(ground_truth_conserving.md).",
        "", ]
    md += [
        "**Error estimates** are the path tracer's own, printed by `render --method pathtrace`: half the relative L1 "
        "between the images of its even and of its odd samples over the hair (pixels a camera sample of which hit "
        "a fibre; the head is not in them), per pixel and over 8 x 8 pixel blocks' means (each block's sums over its "
        "hair pixels). The comparisons below that matter are the block ones (block means: the shading with the "
        "coverage of sub-pixel fibres averaged out), so the samples are chosen for the block estimate; per-pixel "
        "1% would need (e/1%)^2 times the samples (1/sqrt(spp)).",
        "",
        "Light width: the share of the map's power in its brightest 1% of the sphere (near 1 for a few small "
        "bright lights, near 0.01 for a uniform sky).",
        "",
        f"| scene | light in brightest 1% | hair | d1 spp | d1 estimate, pixel | d1 estimate, 8x8 blocks | d{d} spp "
        f"| d{d} estimate, pixel | d{d} estimate, 8x8 blocks |",
        "|---|---:|---|---:|---:|---:|---:|---:|---:|",
    ]
    nan = (float("nan"), float("nan"))
    for r in rows:
        e1, ed = r["estimates"].get(pt1, nan), r["estimates"].get(truth, nan)
        md.append(f"| {r['scene']} | {r['concentration']:.2f} | {r['colour']} | {args.spp1} | {e1[0]:.2f}% | "
                  f"{e1[1]:.2f}% | {args.sppd} | {ed[0]:.2f}% | {ed[1]:.2f}% |")
    md += ["", "Relative L1 per pixel against the truth, the shadowing part (the reference, which shadows through "
           "the density volume, against depth 1, which traces its shadow rays through the real fibres) and the "
           f"multiple-scattering part (the truth's brightness over depth 1's"
           + (", and xu + dual's over xu's" if dual else "") + "):", ""]
    md.append(f"| scene | hair | {pt1} vs truth | reference vs truth | xu vs truth "
              + ("| xu + dual vs truth " if dual else "")
              + f"| shadowing: reference vs d1 | xu vs d1 | d{d} / d1 brightness "
              + ("| xu + dual / xu brightness " if dual else "") + "|")
    md.append("|---|---|" + "---:|" * (8 + 2 * dual - 2))
    for r in rows:
        cells = [r["scene"], r["colour"], f"{r['l1'][pt1]:.3f}", f"{r['l1']['reference']:.3f}", f"{r['l1']['xu']:.3f}"]
        if dual:
            cells.append(f"{r['l1']['xu + dual']:.3f}")
        cells += [f"{r['shadowing']:.3f}", f"{r['xu_vs_pt1']:.3f}", f"{r['ms_gain']:.2f}"]
        if dual:
            cells.append(f"{r['dual_gain']:.2f}")
        md.append("| " + " | ".join(cells) + " |")
    md += ["", "The same differences over 8 x 8 pixel blocks (block means compared), and the reference's total over "
           "depth 1's:", ""]
    bn = [n for n in rows[0]["blocks"]]
    md.append("| scene | hair | " + " | ".join(f"{n} vs truth" for n in bn) + " | shadowing: reference vs d1 | "
              "reference / d1 total |")
    md.append("|---|---|" + "---:|" * (len(bn) + 2))
    for r in rows:
        md.append(f"| {r['scene']} | {r['colour']} | " + " | ".join(f"{r['blocks'][n]:.3f}" for n in bn)
                  + f" | {r['shadowing_blocks']:.3f} | {r['sum_ratio']:.3f} |")

    # what the numbers say, computed from them
    md += ["", "## Reading", ""]
    shadow = [(r["concentration"], r["scene"], r["shadowing_blocks"], r["sum_ratio"]) for r in rows]
    by_scene = {}
    for c, sc, v, q in shadow:
        by_scene.setdefault((c, sc), []).append((v, q))
    md.append("- **Shadowing** (reference against depth 1, 8 x 8 blocks, by light width): " + "; ".join(
        f"{sc} ({c:.2f} of the light in 1%): {span_of([v for v, _ in vs])}, the reference "
        f"{100 * (np.mean([q for _, q in vs]) - 1):+.0f}% in total" for (c, sc), vs in sorted(by_scene.items(), reverse=True))
        + ". " + ("The density volume's shadows let more light through than the real fibres on every map"
                  if all(q > 1 for _, _, _, q in shadow) else
                  "The density volume's shadows let less light through than the real fibres on every map"
                  if all(q < 1 for _, _, _, q in shadow) else "The density volume's shadows are neither always "
                  "brighter nor always darker than the real fibres'")
        + ": this part of xu's error is its effective transmittance's, and no scattering model removes it.")
    for colour in COLOURS:
        rs = [r for r in rows if r["colour"] == colour]
        line = (f"- **{colour}**: depth {d} is {span_of([r['ms_gain'] for r in rs], '.2f')}x depth 1's brightness; against the "
                f"truth over blocks single scattering (depth 1) is {span_of([r['blocks'][pt1] for r in rs])}, xu "
                f"{span_of([r['blocks']['xu'] for r in rs])}")
        if dual:
            line += (f", xu + dual {span_of([r['blocks']['xu + dual'] for r in rs])} (dual scattering adds "
                     f"{span_of([r['dual_gain'] for r in rs], '.2f')}x to xu)")
        md.append(line + ".")
    if dual:
        blond = [r for r in rows if r["colour"] == "blond"]
        met = all(r["blocks"]["xu + dual"] <= 0.10 for r in blond)
        more = f"xu + dual {args.more_lights} lights"
        if args.more_lights:
            met_more = all(r["blocks"][more] <= 0.10 for r in blond)
            met_text = (f"{'met' if met else 'not met'} at the scene's 16 lights, {'met' if met_more else 'not met'} "
                        f"at {args.more_lights} (xu + dual {span_of([r['blocks'][more] for r in blond])} over blocks, "
                        f"{span_of([r['l1'][more] for r in blond])} per pixel)")
        else:
            met_text = "met" if met else "not met"
        md.append(f"- **The goal** (blond with dual scattering within 10% relative L1 of the full path-traced image, "
                  f"where single scattering alone is further off): {met_text}; blond xu + dual "
                  f"is {span_of([r['l1']['xu + dual'] for r in blond])} per pixel and "
                  f"{span_of([r['blocks']['xu + dual'] for r in blond])} over blocks, single-scattering xu "
                  f"{span_of([r['blocks']['xu'] for r in blond])} over blocks. What remains: dual scattering adds "
                  f"{span_of([r['dual_gain'] for r in blond], '.2f')}x to xu's brightness where the truth's depth {d} "
                  f"adds {span_of([r['ms_gain'] for r in blond], '.2f')}x to depth 1's" + (
                      f"; in totals, xu's single scattering is {span_of([r['xu_over_d1'] for r in blond], '.2f')}x depth "
                      "1's (the density volume's shadows, above) and dual scattering's term "
                      f"{span_of([r['dual_over_ms'] for r in blond], '.2f')}x the truth's multiple scattering (depth {d} "
                      "less depth 1), by channel (R, G, B) "
                      + "; ".join(f"{r['scene'].split()[0]} " + ", ".join(f"{v:.2f}" for v in r["dual_over_ms_rgb"])
                                  for r in blond)
                      + ". Dual scattering's term is Zinke et al.'s with his density factors d_f = d_b = 0.7 "
                      "(measured against 1 on these maps, docs/rendering.md); the single scattering's part is the "
                      "density volume's shadows (shadows.extinction calibrated against depth 1's total, above) and "
                      "xu's effective transmittance (shadows.lobe_samples)."
                      if conserving else
                      ". Dual scattering's attenuations are N_p's energies over phi (docs/rendering.md), without "
                      "M_p's area of 2 over theta_i that each of the path tracer's scatterings gains, and which "
                      "grows with the depth; and the shadowing above (--energy-conserving: "
                      "ground_truth_conserving.md)."))
    scans = [r for r in rows if r["colour"] == "blond" and "dual_scan" in r]
    if scans:
        lit = f"{args.more_lights} lights" if args.more_lights else "16 lights"
        md.append(f"- **Blond with the dual term scaled** (xu + k x dual at {lit}, relative L1 over blocks; k = 1 is "
                  "the term as built; a scale stands for its density factors d_f, d_b retuned): "
                  + "; ".join(f"{r['scene'].split()[0]} " + ", ".join(f"k {k:g}: {v:.3f}" for k, v in
                                                                      r["dual_scan"].items()) for r in scans)
                  + ". Each map's best k and error: " + "; ".join(
                      f"{r['scene'].split()[0]} {min(r['dual_scan'], key=r['dual_scan'].get):g}, "
                      f"{min(r['dual_scan'].values()):.3f}" for r in scans)
                  + ". One scale for all three maps within 10% would need every map's error at that k below 0.10"
                  + (" (it exists)." if any(all(r["dual_scan"][k] <= 0.10 for r in scans) for k in SCAN) else
                     ": there is none, so no retuning of the term's scale meets the goal; what stays is where the "
                     "light lands: the single scattering's shadows (the density volume's against the fibres', above) "
                     "and the dual term's own spread over the hair and between maps."))
    md += ["", "Times (ms, wall, each a whole `hairshade render` run: scene, lights from the fit cache, shadows, frame; "
           "on a machine other builds and test suites shared, so a time several times its row's or column's was "
           "slowed by them; with --reuse, the times of the runs that made the images):", ""]
    names = list(rows[0]["times"].keys())
    md.append("| scene | hair | " + " | ".join(names) + " |")
    md.append("|---|---|" + "---:|" * len(names))
    for r in rows:
        md.append(f"| {r['scene']} | {r['colour']} | " + " | ".join(f"{r['times'][n]:.0f}" for n in names) + " |")
    md.append("")
    (ROOT / "scripts" / "reports" / f"{stem}.md").write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
