#!/usr/bin/env python3
"""The error budget against the path-traced truth: scripts/reports/error_budget.md.

For each map (two Blender maps the speed/accuracy chart does not use) and colour, on the default scene with the
map fitted with its 16 lights, background off:
  - `render --budget B` at --size: the configuration it chose, its probe error and the probe's time;
  - the full configuration (`--budget 0`) and the chosen one (`--budget 0` plus the chosen keys) rendered
    alternately --runs times: their frame times (median);
  - the truth: `render --method pathtrace --max-depth 4` at a quarter of --size in each direction (box pixel
    filter, cached in ~/.cache/hairshade/budget_truth), with its printed error estimate;
  - the full and chosen images box-averaged 4x4 to the truth's size and compared with it (relative L1 over the
    image: sum |a - b| / sum |b|, per pixel and over 4x4 blocks of the truth's pixels), and with each other at
    full size (the probe's estimate of that difference is its probe error).
The bound checked: the chosen image's error against the truth is at most the full configuration's plus the budget
(the triangle inequality, if the probe's error holds at full size), plus the probe's noise floor where the level of
detail was kept (it is allowed the budget plus that floor), plus the path tracer's own error estimate.

Usage: nice -n 19 /usr/bin/python3 scripts/error_budget_report.py [--maps city,sunset] [--colours brown]
       [--budget 0.03] [--size 320x240] [--spp 512] [--runs 3]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import OpenImageIO as oiio

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "build" / "bin" / "hairshade"
HDRI = Path(os.environ.get("HAIRSHADE_HDRI_DIR", Path.home() / ".cache" / "hairshade" / "hdri"))
TRUTH = Path.home() / ".cache" / "hairshade" / "budget_truth"
COLOURS = {"brown": [], "black": ["--set", "hair.melanin.eumelanin=8"], "blond": ["--set", "hair.melanin.eumelanin=0.3"]}


def run(cmd):
    t = time.monotonic()
    p = subprocess.run([str(c) for c in cmd], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"{' '.join(map(str, cmd))} failed ({p.returncode}):\n{p.stderr[-3000:]}")
    return p.stdout, p.stderr, time.monotonic() - t


def read(path):
    buf = oiio.ImageBuf(str(path))
    return np.asarray(buf.get_pixels(oiio.FLOAT))[:, :, :3].astype(np.float64)


def box(img, b):
    h, w = img.shape[0] // b * b, img.shape[1] // b * b
    return img[:h, :w].reshape(h // b, b, w // b, b, 3).mean(axis=(1, 3))


def rel_l1(a, b):
    return float(np.abs(a - b).sum() / np.abs(b).sum())


def frame_ms(out):
    return float(re.search(r"frame: (?:GPU [\d.]+ ms .*?, )?wall ([\d.]+) ms", out).group(1))


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--maps", default="city,sunset")
    ap.add_argument("--colours", default="brown")
    ap.add_argument("--budget", type=float, default=0.03)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--spp", type=int, default=512)
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "scripts" / "reports" / "error_budget.md"))
    args = ap.parse_args()
    w, h = (int(v) for v in args.size.split("x"))
    tw, th = w // 4, h // 4
    TRUTH.mkdir(parents=True, exist_ok=True)
    start = time.monotonic()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for m in args.maps.split(","):
            env = HDRI / f"{m}.exr"
            if not env.exists():
                sys.exit(f"{env} is missing: bash scripts/extract_blender_hdris.sh")
            for colour in args.colours.split(","):
                base = [BIN, "render", "--env", env, "--set", "render.background=false", *COLOURS[colour]]
                sized = base + ["--width", w, "--height", h]
                out, err, probe_total = run(sized + ["--budget", args.budget, "--out", f"{tmp}/budget.exr"])
                line = next(l for l in out.splitlines() if l.startswith("budget "))
                chose = re.sub(r" \(cached: .*\)$", "", line.split("; chose ", 1)[1])  # a cached choice says so
                keys = [] if chose == "the full configuration" else chose.split(" ")
                probe_error = float(re.search(r"probe error ([\d.]+)%", line).group(1)) / 100
                probe_s = float(re.search(r"renders in ([\d.]+) s", line).group(1))
                ref_error = re.search(r"is ([\d.]+)% from the reference", line)
                # the level of detail is allowed the budget plus the probe's noise floor (scene-files.md)
                floor = re.search(r"noise floor ([\d.]+)%, over 4x4 blocks ([\d.]+)%", line)
                lod = any(k.startswith("render.lod_min_width_px=") for k in keys)
                noise = float(floor.group(1)) / 100 if floor and lod else 0.0
                chosen_sets = [a for k in keys for a in ("--set", k)]
                full_ms, chosen_ms = [], []
                for _ in range(args.runs):
                    o, _, _ = run(sized + ["--budget", 0, "--out", f"{tmp}/full.exr"])
                    full_ms.append(frame_ms(o))
                    o, _, _ = run(sized + ["--budget", 0, *chosen_sets, "--out", f"{tmp}/chosen.exr"])
                    chosen_ms.append(frame_ms(o))
                truth = TRUTH / f"{m}_{colour}_{tw}x{th}_{args.spp}spp_d4.exr"
                est_file = truth.with_suffix(".txt")
                if not truth.exists():
                    o, _, pt_s = run(base + ["--method", "pathtrace", "--spp", args.spp, "--max-depth", 4,
                                             "--width", tw, "--height", th, "--budget", 0, "--out", truth])
                    est_file.write_text(o + f"\nseconds {pt_s:.0f}\n")
                est_text = est_file.read_text()
                est = re.search(r"error estimate[^\d]*([\d.]+)%", est_text)
                pt_est = float(est.group(1)) / 100 if est else float("nan")
                pt_s = float(re.search(r"seconds (\d+)", est_text).group(1))
                t = read(truth)
                full, chosen = read(f"{tmp}/full.exr"), read(f"{tmp}/chosen.exr")
                fq, cq = box(full, 4), box(chosen, 4)
                e_full, e_chosen = rel_l1(fq, t), rel_l1(cq, t)
                b_full, b_chosen = rel_l1(box(fq, 4), box(t, 4)), rel_l1(box(cq, 4), box(t, 4))
                diff = rel_l1(chosen, full)
                rows.append(dict(map=m, colour=colour, chose=chose, probe_error=probe_error, probe_s=probe_s,
                                 ref_error=float(ref_error.group(1)) / 100 if ref_error else None,
                                 full_ms=statistics.median(full_ms), chosen_ms=statistics.median(chosen_ms),
                                 full_runs=full_ms, chosen_runs=chosen_ms, pt_est=pt_est, pt_s=pt_s,
                                 e_full=e_full, e_chosen=e_chosen, b_full=b_full, b_chosen=b_chosen, diff=diff,
                                 total=probe_total, noise=noise,
                                 floors=(float(floor.group(1)) / 100, float(floor.group(2)) / 100) if floor else None))
                r = rows[-1]
                print(f"{m} {colour}: chose {chose}; probe {probe_error:.4f} in {probe_s:.1f} s; full-size diff "
                      f"{diff:.4f}; vs truth full {e_full:.4f} chosen {e_chosen:.4f} (blocks {b_full:.4f} "
                      f"{b_chosen:.4f}), truth estimate {pt_est:.4f}; frame {r['full_ms']:.0f} -> "
                      f"{r['chosen_ms']:.0f} ms", flush=True)
    took = time.monotonic() - start
    B = args.budget
    L = [
        "# The error budget against the path-traced truth",
        "",
        f"`nice -n 19 /usr/bin/python3 scripts/error_budget_report.py --maps {args.maps} --colours {args.colours} "
        f"--budget {B} --size {args.size} --spp {args.spp} --runs {args.runs}` ({took / 60:.1f} minutes on this "
        "shared 2-core machine, llvmpipe; the path-traced images cached). The default scene (10,000 strands, "
        "self-shadowed, dual scattering, the head) under each map fitted with 16 SRBF lights, background off, at "
        f"{args.size}; the truth is `render --method pathtrace --max-depth 4 --spp {args.spp}` at {tw}x{th} (box "
        f"pixel filter), and the {args.size} images are box-averaged 4x4 to its size. Errors are relative L1 "
        "(sum |a - b| / sum |b|) over the image (the hair and head; no background), per pixel of the truth's size "
        "and over its 4x4 blocks. The maps are two Blender maps that the speed/accuracy chart (studio, forest, "
        "courtyard) does not use.",
        "",
        f"Budget {B:g}: `render --budget {B:g}` chose the keys below by its probe (the scene at 96x72).",
        "",
        "| map | colour | chosen | probe error (vs full) | noise floor (probe: pixels, 4x4 blocks) | "
        "full-size chosen vs full | full vs reference (probe) | probe time | frame full → chosen (median) |",
        "|---|---|---|---:|---:|---:|---:|---:|---:|",
    ]
    for r in rows:
        ref = f"{100 * r['ref_error']:.1f}%" if r["ref_error"] is not None else "—"
        fl = f"{100 * r['floors'][0]:.1f}%, {100 * r['floors'][1]:.1f}%" if r["floors"] else "— (not tried)"
        L.append(f"| {r['map']} | {r['colour']} | `{r['chose']}` | {100 * r['probe_error']:.2f}% | {fl} | "
                 f"{100 * r['diff']:.2f}% | {ref} | {r['probe_s']:.1f} s | {r['full_ms']:.0f} → {r['chosen_ms']:.0f} ms "
                 f"({100 * (1 - r['chosen_ms'] / r['full_ms']):.0f}% saved; runs "
                 f"{', '.join(f'{v:.0f}' for v in r['full_runs'])} / {', '.join(f'{v:.0f}' for v in r['chosen_runs'])}) |")
    L += [
        "",
        "Against the path-traced truth (depth 4):",
        "",
        "| map | colour | truth's error estimate | full vs truth | chosen vs truth | "
        "bound: full + budget (+ floor) + estimate | "
        "within | over 4x4 blocks: full, chosen | truth's time |",
        "|---|---|---:|---:|---:|---:|---|---:|---:|",
    ]
    for r in rows:
        bound = r["e_full"] + B + r["noise"] + r["pt_est"]
        L.append(f"| {r['map']} | {r['colour']} | {100 * r['pt_est']:.2f}% | {100 * r['e_full']:.1f}% | "
                 f"{100 * r['e_chosen']:.1f}% | {100 * bound:.1f}% | {'yes' if r['e_chosen'] <= bound else 'NO'} | "
                 f"{100 * r['b_full']:.1f}%, {100 * r['b_chosen']:.1f}% | {r['pt_s']:.0f} s |")
    for r in rows:
        if r["noise"] > 0:
            tight = r["e_full"] + B + r["pt_est"]
            L += ["", f"{r['map']} {r['colour']}: the level of detail was kept, so the bound includes the probe's noise "
                  f"floor ({100 * r['noise']:.1f}%); against the truth the chosen image is {100 * (r['e_chosen'] - r['e_full']):+.1f} "
                  f"points from the full one's error per truth pixel and {100 * (r['b_chosen'] - r['b_full']):+.1f} over "
                  f"blocks, " + (f"within the bound without the floor too (full + budget + estimate: {100 * tight:.1f}%): "
                  "at the truth's pixel size (4x4 of the image's) the strands' sampling noise has averaged out."
                  if r["e_chosen"] <= tight else f"over the bound without the floor ({100 * tight:.1f}%).")]
    L += [
        "",
        "The full configuration's own distance from the truth (the density volume's shadows, dual scattering's "
        "approximation, the 16-light fit; scripts/reports/ground_truth.md) is much larger than the budget: the "
        "budget bounds what the cheaper configuration adds to it, not the model's error.",
    ]
    Path(args.out).write_text("\n".join(L) + "\n")
    print("\n".join(L))


if __name__ == "__main__":
    main()
