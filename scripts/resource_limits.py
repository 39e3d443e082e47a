#!/usr/bin/env python3
"""Issue 18's resource limits, measured: a hair file that claims 10^9 strands, a 16384 x 8192 map, 128 lights at
4K output. Each case runs `hairshade render` under /usr/bin/time; the report gives its exit status, message, peak
resident memory and wall time. Writes scripts/reports/resource_limits.md. Usage: resource_limits.py [--skip-4k]."""
import argparse
import os
import re
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BIN = os.environ.get("HAIRSHADE_BIN", os.path.join(ROOT, "build/bin/hairshade"))


def lying_hair_file(path):
    """A cyHair header that claims 10^9 strands and 2 x 10^9 points, followed by 120 bytes."""
    header = b"HAIR" + struct.pack("<IIIIff3f", 10**9, 2 * 10**9, 0x2, 1, 0.1, 0.0, 0.5, 0.5, 0.5) + b"\0" * 88
    with open(path, "wb") as f:
        f.write(header + b"\0" * 120)


def huge_map(path):
    """A 16384 x 8192 half-float EXR (a bright band for a sky, zip-compressed: small on disk, 1.6 GB decoded)."""
    import numpy as np
    import OpenImageIO as oiio
    w, h = 16384, 8192
    spec = oiio.ImageSpec(w, h, 3, "half")
    spec.attribute("compression", "zip")
    pixels = np.full((h, w, 3), 0.5, np.float16)
    pixels[:h // 80] = 20.0
    out = oiio.ImageOutput.create(path)
    out.open(path, spec)
    out.write_image(pixels)
    out.close()


def run(args, cwd):
    cmd = ["/usr/bin/time", "-f", "TIME %M %e", BIN, "render"] + args
    t = time.monotonic()
    p = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    err = p.stderr.replace("\r", "\n")
    m = re.search(r"TIME (\d+) ([\d.]+)", err)
    lines = [l for l in err.splitlines() if l.strip() and not l.startswith("TIME") and not l.rstrip().endswith("%")
             and "Command exited" not in l]
    message = next((l for l in lines if l.startswith("hairshade:")), lines[-1] if lines else "")
    fit = "cached" if "(cached;" in err else "new fit" if "(new fit;" in err else "-"
    return {"rc": p.returncode, "rss_mb": int(m.group(1)) / 1024 if m else 0, "fit": fit,
            "wall_s": float(m.group(2)) if m else time.monotonic() - t, "message": message.strip(),
            "wrote": next((l for l in (p.stdout + err).splitlines() if l.startswith("wrote")), "")}


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--skip-4k", action="store_true", help="leave out the 4K case (about 15-20 minutes on llvmpipe)")
    o = ap.parse_args()
    work = tempfile.mkdtemp(prefix="hairshade-limits-")
    rows = []
    lying_hair_file(os.path.join(work, "lie.hair"))
    with open(os.path.join(work, "lie.json"), "w") as f:
        f.write('{"hair": {"file": "lie.hair"}}\n')
    rows.append(("a .hair file whose header claims 10⁹ strands (2·10⁹ points), 248 bytes long",
                 run(["--scene", "lie.json", "--width", "64", "--height", "48", "--out", "lie.png"], work)))
    print("hair file done", flush=True)
    huge_map(os.path.join(work, "huge.exr"))
    with open(os.path.join(work, "huge.json"), "w") as f:
        f.write('{"lights": {"env": "huge.exr", "count": 16}, "hair": {"procedural": {"strands": 300}}}\n')
    rows.append(("a 16384×8192 map (half-float EXR, 1.6 GB as float RGB), 16 lights fitted, 64×48 image",
                 run(["--scene", "huge.json", "--width", "64", "--height", "48", "--out", "huge.png"], work)))
    print("map done", flush=True)
    if not o.skip_4k:
        rows.append(("the default scene with 128 lights at 3840×2160",
                     run(["--scene", os.path.join(ROOT, "data/scenes/default.json"), "--width", "3840", "--height",
                          "2160", "--set", "lights.count=128", "--out", "k4.png"], work)))
    lines = ["# Resource limits (issue 18)", "",
             "Written by `scripts/resource_limits.py` (llvmpipe, %s; the machine shared with other builds, so the "
             "times are indicative). Each case is a `hairshade render` under `/usr/bin/time`: its exit status, its "
             "message or what it wrote, its peak resident memory and its wall time." % time.strftime("%Y-%m-%d"),
             "A fit found in the cache (`HAIRSHADE_CACHE_DIR`) is not redone: the column says which.",
             "", "| case | exit | peak RSS | wall | lights fit | message / output |", "|---|---:|---:|---:|---|---|"]
    for what, r in rows:
        lines.append("| %s | %d | %.0f MB | %.1f s | %s | %s |" % (
            what, r["rc"], r["rss_mb"], r["wall_s"], r["fit"], (r["message"] if r["rc"] else r["wrote"]).replace("|", "/")))
    out = os.path.join(ROOT, "scripts/reports/resource_limits.md")
    with open(out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print("\n".join(lines))
    print("wrote", out)


if __name__ == "__main__":
    main()
