#!/usr/bin/python3
# A melanin x beta_R parameter sweep of the default scene into a labelled contact sheet, on one renderer.
#   PYTHONPATH=build/python /usr/bin/python3 scripts/examples/contact_sheet.py --out sheet.png
import argparse
import time

import hairshade
from sweep import base_scene, cells, contact_sheet, grid


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="contact_sheet.png", help="the sheet (PNG)")
    ap.add_argument("--size", type=int, nargs=2, default=[200, 150], metavar=("W", "H"), help="a cell's size")
    ap.add_argument("--strands", type=int, default=4000, help="procedural strands")
    ap.add_argument("--backend", default="auto", help="auto, egl or osmesa")
    a = ap.parse_args()
    renderer = hairshade.Renderer(backend=a.backend)
    scene, cell = base_scene(*a.size, a.strands)
    t = time.perf_counter()
    results = [(i, j, renderer.render(scene, set=dict(cell, **overrides)).display) for i, j, overrides in cells()]
    seconds = time.perf_counter() - t
    contact_sheet(grid(results), a.out, f"hairshade: eumelanin (rows) x β_R (columns), {a.strands} strands, "
                                        f"{renderer.backend} ({renderer.gl_renderer})")
    print(f"{len(results)} renders in {seconds:.1f} s on one renderer; wrote {a.out}")


if __name__ == "__main__":
    main()
