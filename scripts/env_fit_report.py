#!/usr/bin/env python3
"""Environment fit report: SRBF fit error against N for the eight Blender maps and the bundled one, with fit
time, and the hair image error against the reference for two maps. Writes scripts/reports/environment_fit.{csv,png}.

Run with Debian's python after a build and `bash scripts/extract_blender_hdris.sh`:
    /usr/bin/python3 scripts/env_fit_report.py
(needs HAIRSHADE_REPORT_DEPS=1 scripts/install_deps.sh for numpy and matplotlib). Fits are cached
($HAIRSHADE_CACHE_DIR or ~/.cache/hairshade/fits); the first run fits every (map, N).
"""
import argparse
import csv
import io
import os
import subprocess
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
BLENDER = ["city", "courtyard", "forest", "interior", "night", "studio", "sunrise", "sunset"]


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hdri-dir", default=os.environ.get("HAIRSHADE_HDRI_DIR", str(Path.home() / ".cache/hairshade/hdri")))
    ap.add_argument("--hair-map", default="sunset", help="the Blender map whose hair image error is measured (with the bundled one)")
    ap.add_argument("--counts", default="1,2,4,8,16,32,64,128")
    args = ap.parse_args()

    bundled = ROOT / "data/envmaps/studio.exr"
    maps = [Path(args.hdri_dir) / f"{m}.exr" for m in BLENDER]
    missing = [str(m) for m in maps if not m.exists()]
    if missing:
        print(f"env_fit_report: missing {', '.join(missing)}; run bash scripts/extract_blender_hdris.sh", file=sys.stderr)
        return 2
    maps.append(bundled)
    hair_maps = [str(bundled), str(Path(args.hdri_dir) / f"{args.hair_map}.exr")]
    cmd = [str(ROOT / "build/bin/hairshade_env_study"), "--maps", *map(str, maps), "--hair-maps", *hair_maps,
           "--counts", *args.counts.split(",")]
    print("running", " ".join(cmd[:1]), f"on {len(maps)} maps", file=sys.stderr)
    out = subprocess.run(cmd, check=True, stdout=subprocess.PIPE, text=True).stdout
    reports = ROOT / "scripts/reports"
    (reports / "environment_fit.csv").write_text(out)
    rows = list(csv.DictReader(io.StringIO(out)))

    fig, axes = plt.subplots(2, 3, figsize=(16, 9))
    ax = axes.flatten()
    panels = [("radiance_rel_l2", "relative L2 of the radiance, full resolution"),
              ("fit_radiance_rel_l2", "relative L2 of the radiance, fitting resolution (128x64)"),
              ("diffuse_rel_error", "relative error of the diffuse (cosine) convolution"),
              ("glossy_rel_error", "relative error of the glossy (SRBF, lambda = 0.3) convolution"),
              ("fit_seconds", "fit time, seconds (2 cores)")]
    # the study labels the bundled map bundled-studio.exr, apart from Blender's studio.exr
    for name in dict.fromkeys(r["map"] for r in rows):
        rs = [r for r in rows if r["map"] == name]
        n = [int(r["lights"]) for r in rs]
        label = name.replace(".exr", "")
        style = dict(marker="o", label=label, lw=2.5 if name.startswith("bundled") else 1.2)
        for i, (key, _) in enumerate(panels):
            ax[i].plot(n, [float(r[key]) for r in rs], **style)
    for i, (key, title) in enumerate(panels):
        ax[i].set_title(title, fontsize=10)
        ax[i].set_yscale("log")
    for r_map in hair_maps:
        name = ("bundled-" if r_map == str(bundled) else "") + Path(r_map).name
        rs = [r for r in rows if r["map"] == name and r["hair_image_error"] not in ("nan", "")]
        tag = "bundled studio" if r_map == str(bundled) else name.replace(".exr", "")
        ax[5].plot([int(r["lights"]) for r in rs], [float(r["hair_image_error"]) for r in rs], marker="o", label=f"{tag}: hair vs reference")
        ax[5].plot([int(r["lights"]) for r in rs], [float(r["diffuse_rel_error"]) for r in rs], ls="--", label=f"{tag}: diffuse fit error")
    ax[5].axhline(0.05, color="gray", ls=":", label="default budget (5%)")
    ax[5].set_yscale("log")
    for a in ax:
        a.set_xscale("log", base=2)
        a.set_xlabel("N (SRBF lights)")
        a.grid(True, alpha=0.3, which="both")
    ax[5].set_title("hair image (xu) against the reference: relative L1 over the hair", fontsize=10)
    ax[0].legend(fontsize=7, ncol=2)
    ax[5].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(reports / "environment_fit.png", dpi=110)
    print(f"wrote {reports / 'environment_fit.csv'} and {reports / 'environment_fit.png'}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
