#!/usr/bin/env python3
"""A seeded random editor session under Xvfb that checks the window keeps answering and that memory and GL
objects do not grow without bound (issue 18). Usage: editor_soak.py MINUTES [--seed N] [--json OUT].

After a warm-up that visits every method, view, hair, map and image size once, the session returns to its first
state (a checkpoint) every few random actions; MINUTES of random actions follow the first checkpoint. It fails
when an action's frame does not come within STEP_LIMIT_S, when the editor exits with an error, or when at the
checkpoints (the same state each time) resident memory or the GL objects alive have grown."""
import argparse
import json
import os
import queue
import random
import re
import shutil
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
REPORT = re.compile(r"^report (step|checkpoint) (\d+): rss_kb=(\d+) gl_objects=(-?\d+)")
STEP_LIMIT_S = 180  # an action whose refined frame takes longer than this counts as a window that stopped answering


def base_state(envs, hairs, label):
    """Back to the session's first state (the method, view, hair, map, lights and window): what is alive then
    should not grow from one checkpoint to the next."""
    return [{"method": "xu"}, {"view": "shaded"}, {"hair": hairs[0]}, {"env": envs[0]}, {"lights": 8},
            {"resize": [640, 400]}, {"viewport_scale": 0.3}, {"report": label}]


def warm_up(envs, hairs):
    """Every method, view, hair and map once, and a second image size (the renderer keeps two sets of frame
    targets), so that the programs, tables and targets a session keeps exist before the first checkpoint."""
    out = [{"method": m} for m in ("table", "xu")] + [{"view": v} for v in ("R", "TT", "TRT", "transmittance")]
    out += [{"viewport_scale": 0.4}, {"exposure": 1.0}, {"resize": [800, 500]}, {"viewport_scale": 0.3}]
    # a stroke (the picking pass and the modifier buffers) and table's program for painted strands
    out += [{"paint": [[x, y] for y in (150, 250, 350) for x in range(300, 800, 50)], "radius": 24,
             "sigma_a_scale": [2, 2, 2]}, {"method": "table"},
            {"method": "xu"}, {"undo": 1}]
    out += [{"hair": h} for h in hairs[1:]] + [{"env": e} for e in envs[1:]]
    return out


def random_actions(rng, count, work, envs, hairs, first_step=0):
    """`count` actions drawn from what a user does, each followed by a report."""
    params = {"eta": (1.3, 1.9), "beta_R_deg": (3, 14), "alpha_R_deg": (-10, -2), "w_c_deg": (8, 30),
              "k_G": (0.2, 4), "eccentricity": (0.88, 1.1)}
    kinds = [("set", 6), ("orbit", 3), ("zoom", 1), ("view", 2), ("method", 2), ("lobe", 1), ("exposure", 1),
             ("melanin", 2), ("paint", 3), ("undo", 2), ("redo", 1), ("save_preset", 1), ("load_preset", 1),
             ("lights", 1), ("env", 1), ("hair", 1), ("resize", 1), ("viewport_scale", 1)]
    names = [k for k, w in kinds for _ in range(w)]
    saved = []
    out = []
    size = [640, 400]
    for step in range(count):
        kind = rng.choice(names)
        if kind == "set":
            key = rng.choice(sorted(params))
            lo, hi = params[key]
            a = {"set": "%s=%.4g" % (key, rng.uniform(lo, hi))}
        elif kind == "orbit":
            a = {"orbit": [rng.uniform(-40, 40), rng.uniform(-15, 15)]}
        elif kind == "zoom":
            a = {"zoom": rng.uniform(0.8, 1.25)}
        elif kind == "view":
            a = {"view": rng.choice(["shaded", "R", "TT", "TRT", "transmittance"])}
        elif kind == "method":
            a = {"method": rng.choice(["xu", "table"])}
        elif kind == "lobe":
            a = {"lobe": rng.choice(["R", "TT", "TRT"]), "on": rng.random() < 0.7, "gain": rng.uniform(0.5, 2)}
        elif kind == "exposure":
            a = {"exposure": rng.uniform(0.5, 2)}
        elif kind == "melanin":
            a = {"melanin": [rng.uniform(0.1, 4), rng.uniform(0, 1)]}
        elif kind == "paint":
            pts = [[rng.uniform(0.2, 0.9) * size[0], rng.uniform(0.2, 0.9) * size[1]] for _ in range(3)]
            a = {"paint": pts, "radius": rng.choice([6, 12, 24]), "sigma_a_scale": [rng.uniform(0.3, 3)] * 3}
        elif kind in ("undo", "redo"):
            # an appearance edit first, so that there is something to undo whatever came before (a hair change
            # clears the history); a redo right after its undo
            out.append({"melanin": [rng.uniform(0.1, 4), rng.uniform(0, 1)]})
            if kind == "redo":
                out.append({"undo": 1})
            a = {kind: 1}
        elif kind == "save_preset":
            path = os.path.join(work, "preset%d.json" % (len(saved) % 3))
            saved.append(path)
            a = {"save_preset": path}
        elif kind == "load_preset":
            if not saved:
                continue
            a = {"load_preset": rng.choice(saved)}
        elif kind == "lights":
            a = {"lights": rng.choice([4, 8, 12, 16])}
        elif kind == "env":
            a = {"env": rng.choice(envs)}
        elif kind == "hair":
            a = {"hair": rng.choice(hairs)}
        elif kind == "resize":
            size = [rng.choice([480, 640, 800]), rng.choice([320, 400, 500])]
            a = {"resize": size}
        else:
            a = {"viewport_scale": rng.choice([0.2, 0.3, 0.4])}
        out.append(a)
        out.append({"report": "step %d" % (first_step + step)})
    return out


def median(v):
    v = sorted(v)
    return v[len(v) // 2] if v else 0


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("minutes", type=float)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--json", help="write the figures here")
    ap.add_argument("--bin", default=os.environ.get("HAIRSHADE_BIN", os.path.join(ROOT, "build/bin/hairshade")))
    o = ap.parse_args()
    if o.minutes <= 0:
        sys.exit("editor_soak: MINUTES must be > 0")
    rng = random.Random(o.seed)
    work = tempfile.mkdtemp(prefix="hairshade-soak-")
    envs = [os.path.join(ROOT, "data/envmaps/studio.exr")]
    blender = os.path.expanduser("~/.cache/hairshade/hdri")
    envs += [os.path.join(blender, f) for f in ("forest.exr", "courtyard.exr") if os.path.exists(os.path.join(blender, f))]
    hairs = ["procedural:head", "procedural:curly", "procedural:straight", os.path.join(ROOT, "data/hair/curly.hair")]
    count = max(12, int(o.minutes * 180))  # more than the time allows (about two actions a second were measured)
    block = 10 if o.minutes < 2 else 25  # random actions between checkpoints
    actions = warm_up(envs, hairs) + base_state(envs, hairs, "checkpoint 0")
    for k in range(0, count, block):
        actions += random_actions(rng, block, work, envs, hairs, k) + base_state(envs, hairs, "checkpoint %d" % (k // block + 1))
    script = os.path.join(work, "soak.json")
    with open(script, "w") as f:
        json.dump(actions, f)
    # -n: a server number of this process's own, from which -a looks upwards (parallel tests do not collide)
    cmd = ["xvfb-run", "-a", "-n", str(600 + os.getpid() % 300), "-s", "-screen 0 1024x768x24", o.bin, "edit", "--script", script, "--size", "640x400",
           "--viewport-scale", "0.3", "--set", "hair.procedural.strands=3000"]
    print("editor_soak: %.1f min, seed %d, %d actions drawn; %s" % (o.minutes, o.seed, count, script), flush=True)
    start = time.monotonic()
    deadline = None  # MINUTES of random session after the warm-up's checkpoint
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=work)
    # both pipes drained by threads: an undrained stderr (the fits' progress) fills and blocks the editor
    lines, err_lines = queue.Queue(), []
    threading.Thread(target=lambda: [lines.put(l) for l in proc.stdout], daemon=True).start()
    threading.Thread(target=lambda: err_lines.extend(proc.stderr), daemon=True).start()
    samples, last_report, failure, finished = [], start, None, False
    while True:
        try:
            line = lines.get(timeout=0.2)
        except queue.Empty:
            line = None
        m = REPORT.match(line) if line else None
        if m:
            now = time.monotonic()
            samples.append({"kind": m.group(1), "n": int(m.group(2)), "t_s": round(now - start, 2),
                            "rss_kb": int(m.group(3)), "gl_objects": int(m.group(4)),
                            "wait_s": round(now - last_report, 2)})
            last_report = now
            if deadline is None and m.group(1) == "checkpoint":
                deadline = now + o.minutes * 60
        now = time.monotonic()
        if proc.poll() is not None and lines.empty():
            finished = True
            break
        if now - last_report > STEP_LIMIT_S:
            failure = "the window stopped answering: no step completed in %d s (after %s)" % (
                STEP_LIMIT_S, "%s %d" % (samples[-1]["kind"], samples[-1]["n"]) if samples else "none")
            break
        if deadline is not None and now >= deadline:
            break
    if not finished:
        proc.terminate()
        try:
            proc.wait(20)
        except subprocess.TimeoutExpired:
            proc.kill()
    time.sleep(0.5)  # the stderr thread's last lines
    err = "".join(err_lines)
    elapsed = time.monotonic() - start
    if finished and proc.returncode != 0 and not failure:
        failure = "the editor exited %d: %s" % (proc.returncode, err.strip().splitlines()[-1:] or "")
    if len(samples) < 4 and not failure:
        failure = "only %d steps completed in %.0f s" % (len(samples), elapsed)
    figures = {"minutes": o.minutes, "seed": o.seed, "steps": len(samples), "elapsed_s": round(elapsed, 1),
               "exit": "finished the script" if finished else "stopped at the time limit"}
    checks = [x for x in samples if x["kind"] == "checkpoint"]
    if len(checks) < 2 and not failure:
        failure = "only %d checkpoints reached in %.0f s (at least 2 are needed to compare)" % (len(checks), elapsed)
    if samples:
        figures.update({"checkpoints": len(checks), "slowest_step_s": max(x["wait_s"] for x in samples),
                        "rss_kb_max": max(x["rss_kb"] for x in samples),
                        "gl_objects_max": max(x["gl_objects"] for x in samples), "samples": samples})
    if len(checks) >= 2:
        rss0, gl0 = checks[0]["rss_kb"], checks[0]["gl_objects"]
        later = checks[1:]
        rss_late = median([x["rss_kb"] for x in later[len(later) // 2:]])
        gl_late = max(x["gl_objects"] for x in later)
        figures.update({"rss_kb_checkpoint0": rss0, "rss_kb_late_median": rss_late, "gl_objects_checkpoint0": gl0,
                        "gl_objects_later_max": gl_late})
        # growth without bound: in the same state, memory well above the first checkpoint's, or more GL objects
        if not failure and rss_late > rss0 * 1.25 + 64 * 1024:
            failure = "resident memory grew from %d MB to %d MB at the checkpoints" % (rss0 // 1024, rss_late // 1024)
        if not failure and gl_late > gl0 + 4:
            failure = "GL objects alive at the checkpoints grew from %d to %d" % (gl0, gl_late)
    figures["result"] = failure or "ok"
    if not failure:
        shutil.rmtree(work, ignore_errors=True)
    if o.json:
        with open(o.json, "w") as f:
            json.dump(figures, f, indent=1)
    print("editor_soak: %d steps, %d checkpoints in %.0f s (%s); at the checkpoints RSS %s -> %s MB (late median),"
          " GL objects %s -> %s (later max); slowest step %.1f s: %s"
          % (len(samples), figures.get("checkpoints", 0), elapsed, figures["exit"],
             figures.get("rss_kb_checkpoint0", 0) // 1024, figures.get("rss_kb_late_median", 0) // 1024,
             figures.get("gl_objects_checkpoint0"), figures.get("gl_objects_later_max"),
             figures.get("slowest_step_s", 0), figures["result"]))
    sys.exit(1 if failure else 0)


if __name__ == "__main__":
    main()
