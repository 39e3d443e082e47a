#!/usr/bin/env python3
"""Per-light cost of xu's two variants in the renderer (issue 14 §2: at most 1.5x the seed's per (pixel, light)).

Renders the default scene (its camera, hair, head and map; no background, render.error_budget 0, no level of
detail, 4 shades a pixel) with xu's seed variant (m = 4) and the improved variant at several light counts N, and
fits each variant's frame time T(N) = a + c N by least squares over N: c is what one more light costs a frame (its
lobes, its transmittance lookup, its share of the shading passes: llvmpipe's loop limit cuts the lights into
passes of equal size for both variants), c / (hair pixels) the cost per (pixel, light). Each configuration: one
untimed frame (lights, shadows; the program's compile the first time), then --frames timed frames in a row;
--rounds rounds over all configurations, variants alternated, so that a change in the machine's load falls on
both; the median over rounds and frames. Three times: the default scene's shading (self-shadowing, dual
scattering), the lobes alone (both off), and elliptical fibres (eccentricity 0.9, whose TRT takes eta* layers).
The CPU mirror's figure (hairshade_bench, one thread) beside it.

Writes --out (default scripts/reports/xu_variant_cost.md). Needs a build with the Python module (scripts/build.sh).
Usage: nice -n 5 /usr/bin/python3 scripts/xu_variant_cost.py [--size 160x120] [--lights 4,8,16,32,64]
"""
import argparse
import datetime
import os
import statistics
import sys
import time
from pathlib import Path

import numpy as np
from xu_accuracy_report import m_sweep_times

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "build" / "python"))

VARIANTS = {"seed (m = 4)": {"render.method": "xu", "xu.variant": "seed", "render.quadrature_intervals": 4},
            "improved": {"render.method": "xu", "xu.variant": "improved"}}
SHADINGS = {"the default scene's (self-shadowing, dual scattering)": {},
            "the lobes alone (no self-shadowing, no dual scattering)": {"shadows.enabled": False,
                                                                        "shading.multiple_scattering": False},
            "elliptical fibres (eccentricity 0.9; the default scene's shading)": {"params.eccentricity": 0.9}}


def slope(ns, ts):
    """Least-squares c of t = a + c n, and its standard error."""
    x, y = np.asarray(ns, float), np.asarray(ts, float)
    A = np.vstack([np.ones_like(x), x]).T
    coef, res, _, _ = np.linalg.lstsq(A, y, rcond=None)
    # two light counts leave no residual to estimate the error from: nan
    sigma2 = float(res[0]) / (len(x) - 2) if len(x) > 2 and len(res) else float("nan")
    cov = sigma2 * np.linalg.inv(A.T @ A)
    return float(coef[1]), float(np.sqrt(cov[1, 1])), float(coef[0])


def mirror_times(bench):
    """hairshade_bench's per (pixel, light) times, seconds: the seed at m = 4 and the improved variant (medians of 5
    runs' CPU time; xu_accuracy_report's sweep)."""
    if not bench.exists():
        return None
    times = m_sweep_times(bench, repetitions=5)
    return {"seed": times[4], "improved": times["improved"]}


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--size", default="160x120")
    ap.add_argument("--lights", default="4,8,16,32,64")
    ap.add_argument("--frames", type=int, default=3)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--bench", type=Path, default=ROOT / "build" / "bin" / "hairshade_bench")
    ap.add_argument("--out", type=Path, default=ROOT / "scripts" / "reports" / "xu_variant_cost.md")
    args = ap.parse_args()
    import hairshade
    w, h = (int(v) for v in args.size.split("x"))
    ns = [int(n) for n in args.lights.split(",")]
    if len(ns) < 2:
        sys.exit("xu_variant_cost: --lights needs at least two light counts")
    scene = str(ROOT / "data" / "scenes" / "default.json")
    common = {"render.width": w, "render.height": h, "render.background": False, "render.error_budget": 0,
              "render.max_shades": 4, "render.lod_min_width_px": 0}
    started, load0 = time.time(), os.getloadavg()
    r = hairshade.Renderer()
    times, images = {}, {}
    hair_pixels = 0
    for k in range(args.rounds):
        for sk, sv in SHADINGS.items():
            for n in ns:
                for vk, vv in VARIANTS.items():
                    sets = dict(common, **vv, **sv)
                    sets["lights.count"] = n
                    frame = r.render(scene, set=sets)  # untimed: builds the lights and shadows (compiles at first)
                    image = np.asarray(frame.linear, dtype=np.float64)[:, :, :3]
                    images[(sk, vk, n)] = image
                    if not hair_pixels:
                        hair_pixels = int((image.sum(axis=2) > 0).sum())
                    for _ in range(args.frames):
                        times.setdefault((sk, vk, n), []).append(r.render(scene, set=sets).stats["wall_ms"])
                    print(f"xu_variant_cost: round {k + 1}, {sk[:20]}, N {n}, {vk}: "
                          f"{statistics.median(times[(sk, vk, n)]):.0f} ms", flush=True)
    mirror = mirror_times(args.bench)
    elapsed, load1 = time.time() - started, os.getloadavg()
    md = ["# xu's variants: what a light costs in the renderer (issue 14 §2)", "",
          f"Generated {datetime.datetime.utcnow():%Y-%m-%d %H:%M} UTC by `nice -n 5 /usr/bin/python3 "
          f"scripts/xu_variant_cost.py --size {args.size} --lights {args.lights} --frames {args.frames} --rounds "
          f"{args.rounds}` in {elapsed / 60:.1f} minutes (load average {load0[0]:.1f} at the start, {load1[0]:.1f} at "
          f"the end; llvmpipe on 2 cores, no GPU). The default scene at {w}×{h}, no background, 4 shades a pixel, "
          f"{hair_pixels} pixels of hair and head; frame wall time of the Python module (visibility + shading + "
          f"display), the median of {args.frames} frames in a row × {args.rounds} rounds, variants alternated. The "
          "slope c of T(N) = a + c N (least squares over N, ± its standard error) is what one more light costs a "
          "frame; per (pixel, light) it is c over the hair's pixels (each up to 4 shades).", ""]
    for sk in SHADINGS:
        md += [f"## Shading: {sk}", "", "| N | " + " | ".join(f"{v} ms" for v in VARIANTS) + " |",
               "|---:|" + "---:|" * len(VARIANTS)]
        for n in ns:
            md.append(f"| {n} | " + " | ".join(f"{statistics.median(times[(sk, v, n)]):.0f}" for v in VARIANTS) + " |")
        fits = {v: slope(ns, [statistics.median(times[(sk, v, n)]) for n in ns]) for v in VARIANTS}
        md += ["", "| variant | ms a light | µs a (pixel, light) | frame at N = 0 (fit), ms |", "|---|---:|---:|---:|"]
        for v, (c, e, a) in fits.items():
            md.append(f"| {v} | {c:.2f} ± {e:.2f} | {1000 * c / max(hair_pixels, 1):.3f} | {a:.0f} |")
        (cs, es, _), (ci, ei, _) = fits["seed (m = 4)"], fits["improved"]
        ratio = ci / cs
        err = ratio * np.hypot(es / cs, ei / ci)
        # each frame shaded its own variant: their images differ
        seed_img, imp_img = images[(sk, "seed (m = 4)", ns[-1])], images[(sk, "improved", ns[-1])]
        diff = float(np.abs(seed_img - imp_img).sum() / max(imp_img.sum(), 1e-30))
        if diff < 1e-4:
            sys.exit(f"xu_variant_cost: the two variants rendered the same image ({sk}): the setting did not apply")
        md += ["", f"**Improved / seed, a light: {ratio:.2f} ± {err:.2f}.** (The variants' images at N = {ns[-1]} "
               f"differ by {100 * diff:.1f}% relative L1: each frame shaded its own.)", ""]
        print(f"xu_variant_cost: {sk}: improved / seed a light {ratio:.3f} ± {err:.3f}", flush=True)
    if mirror:
        md += ["## The CPU mirror", "",
               f"`hairshade_bench` (one thread, the convolution alone, 5 repetitions, medians of CPU time): "
               f"{mirror['improved'] * 1e6:.2f} µs against {mirror['seed'] * 1e6:.2f} µs per (pixel, light) for the "
               f"seed at m = 4, **{mirror['improved'] / mirror['seed']:.2f}×**. The mirror times the convolution alone; in "
               "the renderer it is a part of a light's cost, beside the light's fetch, its transmittance lookup and "
               "its share of the passes, which the variants share.", ""]
    args.out.write_text("\n".join(md) + "\n")
    print("\n".join(md))


if __name__ == "__main__":
    main()
