# Image error of xu's two variants against the reference on the default scene, by thirds of the hair (issue 14).
"""Renders the default scene without self-shadowing or multiple scattering (what the convolutions approximate)
under the bundled studio map and Blender maps, by the reference (6,144 directions of the map), by the reference
under the scene's fitted SRBF lights (the same exact model, the lighting approximated as xu's is), and by xu's
seed and improved variants, and measures the relative L1 of each against both references over the hair, and over
each third of the hair from top to bottom: the error against the map's reference is the lighting's and the
convolution's together, against the SRBF lights' the convolution's alone. Writes scripts/reports/xu_images.{md,png}.

Usage: /usr/bin/python3 scripts/xu_image_report.py [--size 160x120] [--maps forest,courtyard]
(numpy, matplotlib and OpenImageIO's Python module; the Blender maps from scripts/extract_blender_hdris.sh)."""
import argparse
import datetime
import os
import shlex
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
from report_images import read_rgb
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
# render.error_budget 0: the default scene's budget would replace each method by its cheaper choice (level of
# detail, fewer shades a pixel, lobes switched off), which is not the convolution this report measures
COMMON = ["--set", "shadows.enabled=false", "--set", "shading.multiple_scattering=false",
          "--set", "render.background=false", "--set", "render.error_budget=0", "--quiet"]
METHODS = (("reference", ["--method", "reference"]),
           ("xu seed", ["--method", "xu", "--set", "xu.variant=seed"]),
           ("xu improved", ["--method", "xu", "--set", "xu.variant=improved"]))


def parse_args():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--size", default="160x120", help="image size WxH (default 160x120, as issue 14 measured)")
    p.add_argument("--maps", default="forest,courtyard", help="Blender maps besides the bundled studio map")
    p.add_argument("--lights", default="16,64", help="SRBF light counts (lights.count; the default scene's is 16)")
    p.add_argument("--bin", type=Path, default=REPO / "build/bin/hairshade")
    p.add_argument("--out", type=Path, default=REPO / "scripts/reports")
    return p.parse_args()


def read_exr(path):
    return read_rgb(path, "xu_image_report")


def render(binary, size, extra, out):
    w, h = size.split("x")
    cmd = [str(binary), "render", "--width", w, "--height", h, *COMMON, *extra, "--out", str(out)]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"render failed ({shlex.join(cmd)}):\n{r.stderr}")
    return read_exr(out)


def hair_mask(reference, head_only):
    """Pixels with hair and no head: the reference is lit there and the head-only render (lobe gains 0, the
    hair drawn black) is empty."""
    return (reference.sum(axis=2) > 0) & (head_only.sum(axis=2) == 0)


def thirds(mask):
    rows = np.flatnonzero(mask.any(axis=1))
    top, bottom = rows[0], rows[-1] + 1
    edges = np.linspace(top, bottom, 4).round().astype(int)
    bands = []
    for k in range(3):
        band = np.zeros_like(mask)
        band[edges[k]:edges[k + 1]] = True
        bands.append(band & mask)
    return bands


def relative_l1(img, ref, mask):
    return float(np.abs(img - ref)[mask].sum() / max(ref[mask].sum(), 1e-30))


def signed(img, ref, mask):
    return float((img - ref)[mask].sum() / max(ref[mask].sum(), 1e-30))


def main():
    args = parse_args()
    start = time.time()
    hdri = Path(os.environ.get("HAIRSHADE_HDRI_DIR", Path.home() / ".cache" / "hairshade" / "hdri"))
    maps = [("studio (bundled)", [])]
    for m in [m for m in args.maps.split(",") if m]:
        path = hdri / f"{m}.exr"
        if not path.exists():
            sys.exit(f"{path} missing: run scripts/extract_blender_hdris.sh")
        maps.append((f"{m} (Blender)", ["--set", f"lights.env={path}"]))
    counts = [int(n) for n in args.lights.split(",") if n]
    runs = [(f"{name}, {n} lights", env, n) for name, env in maps for n in counts]
    results, images = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for name, env, count in runs:
            env = env + ["--set", f"lights.count={count}"]
            print(f"{name}: rendering ...", flush=True)
            imgs = {label: render(args.bin, args.size, env + extra, Path(tmp) / f"{label}.exr")
                    for label, extra in METHODS}
            lights = Path(tmp) / "lights.json"  # the scene's SRBF lights, as its fit cache holds them
            env_map = env[1].split("=", 1)[1] if env[1].startswith("lights.env=") else str(REPO / "data/envmaps/studio.exr")
            fit = subprocess.run([str(args.bin), "fit-env", "--in", env_map, "--lights", str(count), "--out", str(lights),
                                  "--quiet"], capture_output=True, text=True)
            if fit.returncode != 0:
                sys.exit(f"fit-env failed:\n{fit.stderr}")
            imgs["reference, SRBF lights"] = render(args.bin, args.size, ["--method", "reference", "--env", str(lights)],
                                                    Path(tmp) / "ref_srbf.exr")
            head = render(args.bin, args.size, env + ["--method", "reference", "--set", "render.lobe_gains=0,0,0"],
                          Path(tmp) / "head.exr")
            mask = hair_mask(imgs["reference"], head)
            bands = thirds(mask)
            row = {"map": name, "pixels": int(mask.sum())}
            for label in ("xu seed", "xu improved", "reference, SRBF lights"):
                for against in ("reference", "reference, SRBF lights"):
                    if label == against:
                        continue
                    ref = imgs[against]
                    row[(label, against)] = ([relative_l1(imgs[label], ref, mask)]
                                             + [relative_l1(imgs[label], ref, b) for b in bands]
                                             + [signed(imgs[label], ref, b) for b in bands])
            results.append(row)
            images.append((name, imgs, mask))
    write_markdown(args, results, time.time() - start)
    write_figure(args, images)
    print(f"wrote {args.out}/xu_images.md and .png in {time.time() - start:.0f} s")


def write_markdown(args, results, runtime):
    goal = 0.03
    lines = ["# Image error of xu's variants against the reference, by thirds of the hair", "",
             f"- Command: `{shlex.join(['/usr/bin/python3', *sys.argv])}`",
             f"- Date: {datetime.datetime.now(datetime.timezone.utc):%Y-%m-%d %H:%M} UTC; runtime {runtime:.0f} s",
             f"- Scene: `data/scenes/default.json` at {args.size}, without self-shadowing and multiple scattering "
             "(what the convolutions approximate), no background; the reference sums 6,144 environment directions.",
             "- Hair pixels: lit in the reference and empty in a reference render with the lobe gains at 0 (the hair "
             "drawn black over the head), so the head and the hair's edges over it are left out. Thirds: the hair's "
             "rows split into three equal bands, top to bottom.",
             "- Relative L1: Σ|image − reference| / Σ reference over the pixels and channels; signed: Σ(image − "
             "reference) / Σ reference.",
             "- The SRBF lights: `hairshade fit-env --lights N` of the map, the scene's own fit at `lights.count` N "
             "(the same image as the scene's cached fit); the default scene has 16.",
             f"- Goal (issue 14, the improved variant): every third within {100 * goal:g}% relative L1 of the reference.",
             "", "| map | image | against | hair | top third | middle | bottom | signed (top / middle / bottom) | "
             f"thirds ≤ {100 * goal:g}% |", "|---|---|---|---:|---:|---:|---:|---:|---|"]
    for r in results:
        for (label, against), v in [(k, v) for k, v in r.items() if isinstance(k, tuple)]:
            ok = "yes" if max(v[1:4]) <= goal else "no"
            lines.append(f"| {r['map']} | {label} | {against} | {100 * v[0]:.2f}% | {100 * v[1]:.2f}% | "
                         f"{100 * v[2]:.2f}% | {100 * v[3]:.2f}% | {100 * v[4]:+.1f}% / {100 * v[5]:+.1f}% / "
                         f"{100 * v[6]:+.1f}% | {ok} |")
    lines += ["", "`xu_images.png`: each map's reference, the two variants and their signed error over the hair "
              "(red: brighter than the reference, blue: darker, full scale ±25% of the reference).", ""]
    (args.out / "xu_images.md").write_text("\n".join(lines))


def write_figure(args, images):
    fig, axes = plt.subplots(len(images), 5, figsize=(16, 2.9 * len(images)))
    axes = np.atleast_2d(axes)
    for i, (name, imgs, mask) in enumerate(images):
        ref = imgs["reference"]
        scale = np.percentile(ref[mask], 99) if mask.any() else 1.0
        for j, label in enumerate(("reference", "xu seed", "xu improved")):
            axes[i, j].imshow(np.clip(imgs[label] / scale, 0, 1) ** (1 / 2.2))
            axes[i, j].set_title(f"{name}: {label}", fontsize=8)
        for j, label in enumerate(("xu seed", "xu improved")):
            lum = lambda x: x @ np.array([0.2126, 0.7152, 0.0722])  # noqa: E731
            err = np.where(mask, (lum(imgs[label]) - lum(ref)) / np.maximum(lum(ref), 1e-3 * scale), np.nan)
            axes[i, 3 + j].imshow(err, cmap="RdBu_r", vmin=-0.25, vmax=0.25)
            axes[i, 3 + j].set_title(f"{label}: signed error / reference", fontsize=8)
        for ax in axes[i]:
            ax.axis("off")
    fig.tight_layout()
    fig.savefig(args.out / "xu_images.png", dpi=90)
    plt.close(fig)


if __name__ == "__main__":
    main()
