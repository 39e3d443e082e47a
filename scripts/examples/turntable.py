#!/usr/bin/python3
# A turntable: N views around the hair (camera.yaw_deg) into a numbered PNG sequence for a video.
#   PYTHONPATH=build/python /usr/bin/python3 scripts/examples/turntable.py --views 36 --out turntable/
#   ffmpeg -framerate 24 -i turntable/frame_%03d.png -pix_fmt yuv420p turntable.mp4
import argparse
import os
import time

import hairshade


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--scene", help="scene file (default: the bundled default scene)")
    ap.add_argument("--views", type=int, default=36, help="views over 360 degrees")
    ap.add_argument("--out", default="turntable", help="folder for frame_000.png ...")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE", help="as hairshade render --set")
    ap.add_argument("--backend", default="auto", help="auto, egl or osmesa")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    renderer = hairshade.Renderer(backend=a.backend)
    try:
        from tqdm import tqdm
        views = tqdm(range(a.views), unit="view")
    except ImportError:
        views = range(a.views)
    t = time.perf_counter()
    for k in views:
        frame = renderer.render(a.scene, set=a.set + [f"camera.yaw_deg={360.0 * k / a.views:g}"])
        frame.save(os.path.join(a.out, f"frame_{k:03d}.png"))
    print(f"{a.views} views in {time.perf_counter() - t:.1f} s ({frame.stats['width']}x{frame.stats['height']}, "
          f"{frame.stats['method']}); wrote {a.out}/frame_000.png ..")


if __name__ == "__main__":
    main()
