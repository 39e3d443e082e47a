#!/usr/bin/env python3
"""The error budget's cost table: the default scene's frame on llvmpipe with one knob changed at a time.

Renders the default scene (background off) at --size with `hairshade render --budget 0` and each single
reduction the budget tries, --runs times each, alternating the configurations within a round so that the
machine's load drifts over all of them alike, and writes the median frame wall time of each and its fraction of
the full configuration's to scripts/reports/error_budget_costs.md. Those fractions are the table in
engine/scene/error_budget.cpp (kCostTable), which orders the budget's steps.

The fraction is taken from the fastest run of each (the least disturbed by the machine's other work: on this
shared machine a run can be many times slower than the others), and a fraction measured above 1 is entered as 1.
The rounds are printed as they run (and kept in scripts/reports/error_budget_costs.log); --from-log LOG rebuilds
the table from such a log without rendering.

Usage: nice -n 19 /usr/bin/python3 scripts/error_budget_costs.py [--size 320x240] [--runs 3] [--from-log LOG]
"""
import argparse
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
BIN = ROOT / "build" / "bin" / "hairshade"

# label (as kCostTable names it) -> the --set keys of that one change; the m rows compare with the seed variant's
# full configuration (the improved variant has no m)
CONFIGS = [
    ("full", []),
    ("method table", ["render.method=table"]),
    ("lights N/4", ["lights.count=4"]),
    ("lights N/2", ["lights.count=8"]),
    ("shades 1", ["render.max_shades=1"]),
    ("shades 2", ["render.max_shades=2"]),
    ("lobe TRT off", ["render.lobe_gains=[1,1,0]"]),
    ("lobe TT off", ["render.lobe_gains=[1,0,1]"]),
    ("lobe R off", ["render.lobe_gains=[0,1,1]"]),
    ("multiple scattering off", ["shading.multiple_scattering=false"]),
    # the default hair's fibres are about 0.2 px wide at 320x240: thresholds of 4 and 2 fibre widths
    ("level of detail 1/4", ["render.lod_min_width_px=0.8"]),
    ("level of detail 1/2", ["render.lod_min_width_px=0.4"]),
    ("seed variant, m 4", ["xu.variant=seed"]),
    ("m 2", ["xu.variant=seed", "render.quadrature_intervals=2"]),
    ("m 3", ["xu.variant=seed", "render.quadrature_intervals=3"]),
    ("shadow grid 32", ["shadows.resolution=32"]),
    ("shadow grid 48", ["shadows.resolution=48"]),
]


def render(size, sets, out):
    w, h = size.split("x")
    cmd = [str(BIN), "render", "--width", w, "--height", h, "--quiet", "--budget", "0",
           "--set", "render.background=false", "--out", out]
    for s in sets:
        cmd += ["--set", s]
    t = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True)
    total = time.monotonic() - t
    if p.returncode != 0:
        sys.exit(f"{' '.join(cmd)} failed:\n{p.stderr}")
    frame = float(re.search(r"frame: (?:GPU [\d.]+ ms .*?, )?wall ([\d.]+) ms", p.stdout).group(1))
    m = re.search(r"density .*? in ([\d.]+) s, transmittance .*? in ([\d.]+) s", p.stdout)
    shadow = float(m.group(1)) + float(m.group(2)) if m else 0.0
    strands = re.search(r"([\d]+) strands", p.stdout).group(1)
    return frame, shadow, total, p.stdout.splitlines()[0] + " / " + strands


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--size", default="320x240")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--out", default=str(ROOT / "scripts" / "reports" / "error_budget_costs.md"))
    ap.add_argument("--from-log", help="a log of an earlier run (its round lines): the table without rendering")
    args = ap.parse_args()
    frames = {c[0]: [] for c in CONFIGS}
    shadows = {c[0]: [] for c in CONFIGS}
    start = time.monotonic()
    if args.from_log:
        for line in Path(args.from_log).read_text().splitlines():
            m = re.match(r"round \d+: (.+?)\s+frame\s+([\d.]+) ms, self-shadowing\s+([\d.]+) s", line)
            if m:
                frames[m.group(1)].append(float(m.group(2)))
                shadows[m.group(1)].append(float(m.group(3)))
        m = re.search(r"took ([\d.]+) minutes", Path(args.from_log).read_text())
        took_text = f"{m.group(1)} minutes" if m else "its time not logged"
        write_table(args, frames, shadows, took_text)
        return
    with tempfile.TemporaryDirectory() as tmp:
        render(args.size, [], f"{tmp}/warm.exr")  # the fit cache and the page cache warm
        for r in range(args.runs):
            for label, sets in CONFIGS:
                f, s, _, _ = render(args.size, sets, f"{tmp}/x.exr")
                frames[label].append(f)
                shadows[label].append(s)
                print(f"round {r + 1}: {label:26s} frame {f:8.1f} ms, self-shadowing {s:5.2f} s", flush=True)
    took = time.monotonic() - start
    print(f"took {took / 60:.1f} minutes")
    write_table(args, frames, shadows, f"{took / 60:.1f} minutes")


def write_table(args, frames, shadows, took_text):
    fast = {k: min(v) for k, v in frames.items()}
    med = {k: statistics.median(v) for k, v in frames.items()}
    smed = {k: statistics.median(v) for k, v in shadows.items()}
    lines = [
        "# The error budget's cost table",
        "",
        f"`nice -n 19 /usr/bin/python3 scripts/error_budget_costs.py --size {args.size} --runs {args.runs}` "
        f"({took_text}): the default scene (10,000 strands, 16 SRBF lights of the studio map, self-shadowed, "
        f"dual scattering, the head) at {args.size}, background off, rendered by `hairshade render --budget 0` with one "
        "knob changed at a time, the configurations alternated within each round; the frame's wall time on llvmpipe "
        "(the `frame: wall` line, which includes compiling a program variant the frame is the first to use) and the "
        "self-shadowing's (density + transmittance). This shared 2-core machine was heavily loaded during the run "
        "(other sessions' builds, sanitizer suites and sweeps: single runs up to 40x slower than the fastest of "
        "the same configuration), so the fraction is the fastest run's over the full configuration's fastest, "
        "entered as 1 where it measured above 1 (within the noise: the lobes' gains are uniforms, their frames the "
        "full one's); indicative only. The fraction column is `kCostTable` in `engine/scene/error_budget.cpp` (the "
        "m rows against the seed variant's m 4; the shadow grid's is 1 by design: it saves self-shadowing time, "
        "not frame time).",
        "",
        "| change | frame ms, fastest | median | runs | fraction of the full frame | self-shadowing s (median) |",
        "|---|---:|---:|---|---:|---:|",
    ]
    for label, _ in CONFIGS:
        base = fast["seed variant, m 4"] if label in ("m 2", "m 3") else fast["full"]
        runs = ", ".join(f"{v:.0f}" for v in frames[label])
        frac = 1.0 if label.startswith("shadow grid") else min(1.0, fast[label] / base)
        lines.append(f"| {label} | {fast[label]:.0f} | {med[label]:.0f} | {runs} | {frac:.2f} | {smed[label]:.2f} |")
    Path(args.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
