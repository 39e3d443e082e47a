# The stability map (issue 14 §1): heatmaps of xu's and table's error against the reference over the axes where they break.
import argparse
import datetime
import json
import shlex
import subprocess
import sys
import time
from collections import OrderedDict
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
ANALYSIS = Path(__file__).resolve().parent / "stability_analysis.md"  # hand-written, included verbatim
LOBES = ("R", "TT", "TRT", "total")
METHODS = ("xu", "improved", "table")  # xu: the seed variant (eval's default); improved: xu.variant improved
# issue 2's floor (scripts/reports/xu_accuracy.md): 1e-3 x the median reference total (luminance) of its 1500
# samples over Marschner's Table 1 ranges; kept fixed so that the errors here read the same way as there.
FLOOR = 5.849e-06
REFERENCE_TOLERANCE = 1e-4  # the reference's relative quadrature tolerance (1e-4 of I, far below the errors mapped)
DEFAULT_PARAMS = {}  # hairshade's defaults: eta 1.55, beta_R 7.5 deg, brown sigma_a (0.54, 0.91, 1.78), a = 1
SWEEP_BATCH = 50000
BRIGHT_FRACTION = 0.01  # the summary's second measure: floor at 1% of the map's brightest reference total


def parse_args():
    p = argparse.ArgumentParser(description="Stability map of the fast convolutions against the reference.")
    p.add_argument("--bin", type=Path, default=REPO / "build/bin/hairshade", help="hairshade executable")
    p.add_argument("--out", type=Path, default=REPO / "scripts/reports", help="output folder")
    p.add_argument("--threads", type=int, default=2, help="threads of each hairshade eval")
    p.add_argument("--sweep", type=int, default=1000000, help="samples of the NaN/Inf sweep (xu and table)")
    p.add_argument("--coarse", action="store_true", help="every grid at about half its resolution (a quick check)")
    p.add_argument("--replot", action="store_true",
                   help="rewrite stability.md and .png from the stability.json of an earlier run (no evaluation)")
    return p.parse_args()


def direction(theta_deg, phi_deg):
    t, p = np.radians(theta_deg), np.radians(phi_deg)
    return [float(np.sin(t)), float(np.cos(t) * np.cos(p)), float(np.cos(t) * np.sin(p))]


def luminance(rgb):
    if any(v is None for v in rgb):  # nlohmann::json writes NaN and Inf as null
        return float("nan")
    return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]


def run_eval(binary, params, queries, threads):
    request = {"params": params, "queries": queries}
    r = subprocess.run(["nice", "-n", "19", str(binary), "eval", "--threads", str(threads)],
                       input=json.dumps(request), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"hairshade eval failed (exit {r.returncode}):\n{r.stderr[-2000:]}")
    return [[luminance(res[lobe]) for lobe in LOBES] for res in json.loads(r.stdout)["results"]]


# ---------------------------------------------------------------------------------------------- the maps
# A map: a 2D grid; cell(x, y) gives (params, theta_o, theta_xi, dphi, lambda). phi_o = 0, phi_xi = dphi.


class Map:
    def __init__(self, key, title, xlabel, xs, ylabel, ys, cell, table=True, xlog=False, ylog=False, note=""):
        self.key, self.title, self.xlabel, self.ylabel = key, title, xlabel, ylabel
        self.xs, self.ys, self.cell, self.table = np.asarray(xs, float), np.asarray(ys, float), cell, table
        self.xlog, self.ylog, self.note = xlog, ylog, note
        self.values = {}  # method -> array (ny, nx, 4) of luminances in LOBES order

    def cells(self):
        for j, y in enumerate(self.ys):
            for i, x in enumerate(self.xs):
                yield j, i, self.cell(x, y)

    def error(self, method, lobe="total"):
        """|Y_method - Y_ref| of the lobe over max(Y_ref,total, FLOOR), shape (ny, nx)."""
        k = LOBES.index(lobe)
        ref = self.values["reference"]
        return np.abs(self.values[method][..., k] - ref[..., k]) / np.maximum(ref[..., 3], FLOOR)

    def signed(self, method):
        ref = self.values["reference"]
        return (self.values[method][..., 3] - ref[..., 3]) / np.maximum(ref[..., 3], FLOOR)


def grid(lo, hi, n, coarse):
    return np.linspace(lo, hi, max(3, (n + 1) // 2) if coarse else n)


def log_grid(lo, hi, n, coarse):
    return np.geomspace(lo, hi, max(3, (n + 1) // 2) if coarse else n)


def make_maps(coarse):
    maps = []
    thetas = grid(-90.0, 90.0, 13, coarse)
    for lam in (0.1, 0.5):
        for dphi in (0.0, 40.0, 90.0, 180.0):
            maps.append(Map(f"theta_l{lam:g}_p{dphi:g}", f"(θ_o, θ_ξ), Δφ = {dphi:g}°, λ = {lam:g}",
                            "θ_ξ (deg)", thetas, "θ_o (deg)", thetas,
                            lambda x, y, lam=lam, dphi=dphi: (DEFAULT_PARAMS, y, x, dphi, lam)))
    etas = grid(1.3, 2.0, 8, coarse)
    tds = grid(0.0, 85.0, 18, coarse)
    for dphi in (30.0, 180.0):
        maps.append(Map(f"eta_td_p{dphi:g}", f"(η, θ_d), θ_o = θ_d, θ_ξ = −θ_d, Δφ = {dphi:g}°, λ = 0.3",
                        "η", etas, "θ_d (deg)", tds,
                        lambda x, y, dphi=dphi: ({"eta": round(float(x), 6)}, y, -y, dphi, 0.3),
                        note="white line: η′(θ_d) = 2"))
    dphis = grid(0.0, 180.0, 13, coarse)
    maps.append(Map("eccentricity", "eccentricity a × Δφ, θ_o = 20°, θ_ξ = −10°, λ = 0.3", "eccentricity a",
                    grid(0.85, 1.15, 7, coarse), "Δφ (deg)", dphis,
                    lambda x, y: ({"eccentricity": round(float(x), 6)}, 20.0, -10.0, y, 0.3), table=False,
                    note="table: for circular fibres only (the renderer shades a ≠ 1 by xu)"))
    sigmas = [0.0, 0.5, 1.0, 2.0, 4.0, 7.0, 10.0, 15.0, 20.0]
    if coarse:
        sigmas = sigmas[::2]
    maps.append(Map("sigma_a", "σ_a (grey, all channels) × Δφ, θ_o = 20°, θ_ξ = −10°, λ = 0.3", "σ_a", sigmas,
                    "Δφ (deg)", dphis,
                    lambda x, y: ({"sigma_a": [float(x)] * 3}, 20.0, -10.0, y, 0.3)))
    lams = log_grid(0.01, 2.0, 10, coarse)
    maps.append(Map("beta_lambda", "β_R × λ, θ_o = 15°, θ_ξ = −10°, Δφ = 20°", "β_R (deg)",
                    grid(1.0, 20.0, 8, coarse), "λ", lams,
                    lambda x, y: ({"beta_R_deg": round(float(x), 6)}, 15.0, -10.0, 20.0, round(float(y), 6)),
                    ylog=True))
    maps.append(Map("lambda_dphi", "λ × Δφ, θ_o = 20°, θ_ξ = −10°", "λ", log_grid(0.01, 2.0, 12, coarse),
                    "Δφ (deg)", dphis,
                    lambda x, y: (DEFAULT_PARAMS, 20.0, -10.0, y, round(float(x), 6)), xlog=True))
    axis_o = [-90.0, -89.5, -88.0, -85.0, -80.0, -70.0, 70.0, 80.0, 85.0, 88.0, 89.5, 90.0]
    if coarse:
        axis_o = axis_o[::2]
    maps.append(Map("fibre_axis", "viewer near the fibre axis: θ_o × θ_ξ, Δφ = 90°, λ = 0.3", "θ_ξ (deg)",
                    grid(-80.0, 80.0, 9, coarse), "θ_o (deg)", axis_o,
                    lambda x, y: (DEFAULT_PARAMS, y, x, 90.0, 0.3), note="rows not evenly spaced"))
    pole_j = [50.0, 60.0, 70.0, 75.0, 80.0, 85.0, 88.0, 89.5, 90.0]
    if coarse:
        pole_j = pole_j[::2]
    for dphi in (0.0, 90.0):
        maps.append(Map(f"pole_p{dphi:g}", f"light near a pole: λ × θ_ξ, θ_o = −20°, Δφ = {dphi:g}°", "λ",
                        log_grid(0.05, 2.0, 10, coarse), "θ_ξ (deg)", pole_j,
                        lambda x, y, dphi=dphi: (DEFAULT_PARAMS, -20.0, y, dphi, round(float(x), 6)),
                        xlog=True, note="rows not evenly spaced"))
    return maps


def query(theta_o, theta_j, dphi, lam, method):
    q = {"op": "convolve", "wo": direction(theta_o, 0.0), "xi": direction(theta_j, dphi), "lambda": float(lam),
         "method": "xu" if method == "improved" else method}
    if method == "improved":
        q["variant"] = "improved"
    if method == "reference":
        q["tolerance"] = REFERENCE_TOLERANCE
    return q


def evaluate_maps(binary, maps, threads):
    """One hairshade eval per distinct parameter set (so one table build each), all maps' cells batched."""
    groups = OrderedDict()  # params json -> list of (map, j, i, method, query)
    for m in maps:
        for method in ("xu", "improved", "table", "reference"):
            m.values[method] = np.full((len(m.ys), len(m.xs), 4), np.nan)
        for j, i, (params, to, tj, dphi, lam) in m.cells():
            key = json.dumps(params, sort_keys=True)
            for method in ("xu", "improved", "reference") + (("table",) if m.table else ()):
                groups.setdefault(key, []).append((m, j, i, method, query(to, tj, dphi, lam, method)))
    start = time.time()
    for g, (key, items) in enumerate(groups.items()):
        results = run_eval(binary, json.loads(key), [it[4] for it in items], threads)
        for (m, j, i, method, _), y in zip(items, results):
            m.values[method][j, i] = y
        print(f"params {g + 1}/{len(groups)} {key}: {len(items)} queries, {time.time() - start:.0f} s", flush=True)


# ------------------------------------------------------------------------------------------ the NaN sweep
SWEEP_PARAMS = [  # every extreme of DESIGN §4.10's ranges, crossed; eta 1.2 / 1.55 / 2.0 puts eta' across 2
    {"eta": eta, "beta_R_deg": beta, "sigma_a": [s] * 3, "eccentricity": a}
    for eta in (1.2, 1.55, 2.0) for beta in (1.0, 20.0) for s in (0.0, 20.0) for a in (0.85, 1.0, 1.15)
]
SWEEP_EXTREME_THETA = (-90.0, -89.99, 89.99, 90.0)
SWEEP_EXTREME_LAMBDA = (0.01, 2.0)


def sweep_queries(rng, n, method):
    # half the thetas at the extremes (+-90 and just inside), half uniform; lambdas likewise at 0.01 / 2
    def thetas():
        t = rng.uniform(-90.0, 90.0, n)
        pick = rng.random(n) < 0.5
        t[pick] = rng.choice(SWEEP_EXTREME_THETA, pick.sum())
        return t

    to, tj = thetas(), thetas()
    lam = np.exp(rng.uniform(np.log(0.01), np.log(2.0), n))
    pick = rng.random(n) < 0.5
    lam[pick] = rng.choice(SWEEP_EXTREME_LAMBDA, pick.sum())
    po, pj = rng.uniform(-180.0, 180.0, n), rng.uniform(-180.0, 180.0, n)
    pick = rng.random(n) < 0.2  # some lights exactly in the viewer's plane: dphi = 0 or 180 degrees
    pj[pick] = po[pick] + rng.choice((0.0, 180.0), pick.sum())
    extra = {"variant": "improved"} if method == "improved" else {}
    return [{"op": "convolve", "wo": direction(to[k], po[k]), "xi": direction(tj[k], pj[k]),
             "lambda": float(f"{lam[k]:.6g}"), "method": "xu" if method == "improved" else method, **extra}
            for k in range(n)]


def nan_sweep(binary, total, threads):
    """Counts non-finite lobes of xu and table over `total` samples each, spread over SWEEP_PARAMS."""
    rng = np.random.default_rng(14)
    out = {}
    for method in METHODS:
        plist = [p for p in SWEEP_PARAMS if method != "table" or p["eccentricity"] == 1.0]
        per = total // len(plist)
        bad, count, negative, start = 0, 0, 0, time.time()
        for p in plist:
            done = 0
            while done < per:
                n = min(SWEEP_BATCH, per - done)
                y = np.array(run_eval(binary, p, sweep_queries(rng, n, method), threads))
                bad += int(np.sum(~np.isfinite(y).all(axis=1)))
                negative += int(np.sum(np.nan_to_num(y, nan=0.0) < 0.0))
                count += n
                done += n
        out[method] = {"samples": count, "non_finite": bad, "negative": negative, "sets": len(plist),
                       "seconds": time.time() - start}
        print(f"sweep {method}: {count} samples, {bad} non-finite, {time.time() - start:.0f} s", flush=True)
    return out


# ------------------------------------------------------------------------------------------- the report
def pct(x):
    return "–" if not np.isfinite(x) else f"{100 * x:.3g}%"


def fmt_axis(v):
    return f"{v:.3g}"


def dominant_lobe(m, method, j, i):
    return max(("R", "TT", "TRT"), key=lambda lobe: m.error(method, lobe)[j, i])


def map_summary_rows(maps):
    rows = []
    for m in maps:
        for method in METHODS:
            if method == "table" and not m.table:
                continue
            e = m.error(method)
            j, i = np.unravel_index(np.nanargmax(e), e.shape)
            ref = m.values["reference"][..., 3]
            bright = np.abs(m.values[method][..., 3] - ref) / np.maximum(ref, BRIGHT_FRACTION * np.nanmax(ref))
            rows.append(f"| {m.title} | {method} | {pct(np.nanmedian(e))} | {pct(np.nanmax(e))} at "
                        f"{m.xlabel.split(' ')[0]} = {fmt_axis(m.xs[i])}, {m.ylabel.split(' ')[0]} = "
                        f"{fmt_axis(m.ys[j])} ({dominant_lobe(m, method, j, i)}, signed "
                        f"{pct(m.signed(method)[j, i])}; Y_ref {ref[j, i] / np.nanmax(ref):.2g} of the map's "
                        f"brightest) | {100 * np.mean(e < 0.05):.0f}% | {100 * np.mean(e < 0.10):.0f}% | "
                        f"{pct(np.nanmax(bright))} |")
    return rows


def cell_table(m, method):
    """A compact text grid of the total error (percent) for the md: rows y, columns x."""
    e = m.error(method)
    head = "| " + m.ylabel + " \\ " + m.xlabel + " | " + " | ".join(fmt_axis(x) for x in m.xs) + " |"
    lines = [head, "|---|" + "---:|" * len(m.xs)]
    for j, y in enumerate(m.ys):
        cells = []
        for i in range(len(m.xs)):
            v = e[j, i]
            cells.append("nan" if not np.isfinite(v) else (f"**{100 * v:.0f}**" if v > 0.10 else f"{100 * v:.1f}"))
        lines.append(f"| {fmt_axis(y)} | " + " | ".join(cells) + " |")
    return lines


def write_markdown(maps, sweep, path, info):
    lines = [
        "# The stability map: where xu and table fail against the exact convolution",
        "",
        "## How this was produced",
        "",
        f"- Command: `{info['command']}`",
        f"- Date: {info['date']}; runtime {info['runtime']:.0f} s (maps {info['map_seconds']:.0f} s, sweep "
        f"{info['sweep_seconds']:.0f} s) on the shared 2-core machine under `nice -n 19` (indicative)",
        f"- Build: {info['provenance']}",
        "- Every cell: one `convolve` query per method to `hairshade eval` (the shader mirror: `xu` with m = 4; "
        "`table`, Ren et al.'s convolution table of the cell's parameters at the shader's size, built once per "
        "parameter set), against `reference` (the exact model's nested adaptive quadrature, tolerance "
        f"{REFERENCE_TOLERANCE:g}). One `eval` per distinct parameter set ({info['groups']} in all), "
        f"`--threads {info['threads']}`.",
        "- Geometry: fibre tangent +x, ω = (sin θ, cos θ cos φ, cos θ sin φ); viewer at φ_o = 0, the light's "
        "centre ξ at φ_ξ = Δφ. Parameters are hairshade's defaults (η 1.55, α_R −7.5°, β_R 7.5°, brown "
        "σ_a = (0.54, 0.91, 1.78), a = 1, w_c 15°, Δη 0.3, k_G 1) except the map's own axis.",
        "- **Error** (issue 2's definition, `scripts/reports/xu_accuracy.md`): |Y_fast − Y_ref| / max(Y_ref,total, "
        f"floor) on the luminance Y = 0.2126 r + 0.7152 g + 0.0722 b, floor = {FLOOR:.4g} = issue 2's 1e-3 × "
        "median reference total over Marschner's Table 1 ranges (fixed, so the numbers compare with that "
        "report's). A lobe's error is measured against the cell's reference *total*.",
        "- Figure: `stability.png`, one heatmap per map and method, log colour scale 0.1 %–100 %, "
        "contours at 5 % (white) and 10 % (black). `stability.json`: every cell's luminances per lobe and method.",
        "- Time: the maps' reference quadratures take most of it; the machine was shared with other sessions' "
        "renders (load about 4 on 2 cores). `--coarse` halves every grid, `--sweep N` sizes the NaN sweep "
        "(10⁶ by default, about 10 minutes of this run), `--replot` rewrites md and png from `stability.json`.",
        "- Where each method fails, with causes and pinned tests, and the valid region: the section "
        "[Where each method fails, and why](#where-each-method-fails-and-why) below the summary.",
        "",
        "## Summary per map",
        "",
        "Worst cell: its lobe with the largest error, and the signed error of the total (fast − ref) / ref.",
        "",
        "The last column is the worst error again with the floor raised to 1% of the map's brightest reference "
        "total (so it leaves out cells that are dim next to the same hair lit elsewhere in the map).",
        "",
        "| map | method | median | worst (lobe, signed; its Y_ref) | cells < 5% | cells < 10% | worst, 1% floor |",
        "|---|---|---:|---|---:|---:|---:|",
        *map_summary_rows(maps),
        "",
        "## No NaN or Inf",
        "",
        f"Random samples over every extreme crossed: η ∈ {{1.2, 1.55, 2.0}} (η′ across 2), β_R ∈ {{1°, 20°}}, "
        f"σ_a ∈ {{0, 20}}, a ∈ {{0.85, 1, 1.15}} (table: a = 1 only); θ_o, θ_ξ half at "
        f"{list(SWEEP_EXTREME_THETA)}° and half uniform in [−90°, 90°]; λ half at {list(SWEEP_EXTREME_LAMBDA)} and "
        "half log-uniform in [0.01, 2]; φ uniform.",
        "",
        "| method | samples | parameter sets | non-finite | negative lobe values | seconds |",
        "|---|---:|---:|---:|---:|---:|",
        *[f"| {k} | {v['samples']} | {v['sets']} | {v['non_finite']} | {v['negative']} | {v['seconds']:.0f} |"
          for k, v in sweep.items()],
        "",
        "The unit tests (`tests/unit/test_stability_*.cpp`) repeat this at 10⁴ samples through the C++ mirror.",
        "",
    ]
    if ANALYSIS.exists():
        lines += [ANALYSIS.read_text().strip(), ""]
    lines += ["## The maps cell by cell (total error in %, bold above 10%)", ""]
    for m in maps:
        for method in METHODS:
            if method == "table" and not m.table:
                continue
            lines += [f"### {m.title} — {method}", ""]
            if m.note:
                lines += [m.note, ""]
            lines += cell_table(m, method) + [""]
    path.write_text("\n".join(lines))


def plot_map(ax, m, method, fig):
    e = np.clip(m.error(method), 1e-3, 1.0)
    xs = np.arange(len(m.xs))
    ys = np.arange(len(m.ys))
    im = ax.pcolormesh(xs, ys, e, norm=LogNorm(1e-3, 1.0), cmap="viridis", shading="nearest")
    if np.nanmax(e) > 0.05 and np.nanmin(e) < 0.05:
        ax.contour(xs, ys, e, levels=[0.05], colors="w", linewidths=0.8)
    if np.nanmax(e) > 0.10 and np.nanmin(e) < 0.10:
        ax.contour(xs, ys, e, levels=[0.10], colors="k", linewidths=0.8)
    step_x = max(1, -(-len(m.xs) // 7))
    ax.set_xticks(xs[::step_x])
    ax.set_xticklabels([fmt_axis(v) for v in m.xs[::step_x]], fontsize=6)
    step_y = max(1, -(-len(m.ys) // 7))
    ax.set_yticks(ys[::step_y])
    ax.set_yticklabels([fmt_axis(v) for v in m.ys[::step_y]], fontsize=6)
    if m.key.startswith("eta_td"):  # eta'(theta_d) = sqrt(eta^2 - sin^2) / cos = 2: 3 cos^2 = eta^2 - 1
        etas = np.linspace(m.xs[0], m.xs[-1], 100)
        cos2 = (etas ** 2 - 1.0) / 3.0
        ok = (cos2 > 0) & (cos2 <= 1)
        td = np.degrees(np.arccos(np.sqrt(cos2[ok])))
        ax.plot(np.interp(etas[ok], m.xs, xs), np.interp(td, m.ys, ys), color="w", lw=1.0, ls="--")
    ax.set_xlabel(m.xlabel, fontsize=7)
    ax.set_ylabel(m.ylabel, fontsize=7)
    ax.set_title(f"{method}: {m.title}", fontsize=7)
    return im


def write_figure(maps, path):
    panels = [(m, method) for m in maps for method in METHODS if method != "table" or m.table]
    cols = 4
    rows = (len(panels) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 3.4 * rows))
    im = None
    for ax, (m, method) in zip(axes.flat, panels):
        im = plot_map(ax, m, method, fig)
    for ax in list(axes.flat)[len(panels):]:
        ax.axis("off")
    fig.suptitle("relative error of the total against the reference, |Y_fast − Y_ref| / max(Y_ref, floor) "
                 "(white contour 5%, black 10%)", fontsize=10)
    fig.tight_layout(rect=(0, 0, 0.96, 0.98))
    cax = fig.add_axes((0.965, 0.3, 0.01, 0.4))
    fig.colorbar(im, cax=cax)
    fig.savefig(path, dpi=90)
    plt.close(fig)


def write_raw(maps, sweep, info, path):
    out = {"_run": {"sweep": sweep, "info": info}}
    for m in maps:
        out[m.key] = {"title": m.title, "x": m.xs.tolist(), "y": m.ys.tolist(),
                      **{method: np.where(np.isfinite(m.values[method]), m.values[method], -1).tolist()
                         for method in m.values}}
    path.write_text(json.dumps(out))


def read_raw(maps, path):
    """Fills the maps' values from an earlier run's stability.json; returns its (sweep, info)."""
    raw = json.loads(path.read_text())
    for m in maps:
        for method in [k for k in ("xu", "improved", "table", "reference") if k in raw[m.key]]:
            v = np.array(raw[m.key][method], float)
            m.values[method] = np.where(v == -1, np.nan, v)
    return raw["_run"]["sweep"], raw["_run"]["info"]


def provenance(binary):
    def git(*a):
        r = subprocess.run(["git", "--no-optional-locks", "-C", str(REPO), *a], capture_output=True, text=True)
        return r.stdout.strip() if r.returncode == 0 else "unknown"

    dirty = git("status", "--porcelain", "--untracked-files=no")
    state = f"with {len(dirty.splitlines())} modified tracked file(s)" if dirty else "clean"
    return f"git {git('rev-parse', '--short', 'HEAD')} ({state})"


def main():
    args = parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    start = time.time()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    maps = make_maps(args.coarse)
    if args.replot:
        sweep, info = read_raw(maps, args.out / "stability.json")
        write_figure(maps, args.out / "stability.png")
        write_markdown(maps, sweep, args.out / "stability.md", info)
        print(f"rewrote {args.out}/stability.{{md,png}} from stability.json")
        return
    evaluate_maps(args.bin, maps, args.threads)
    map_seconds = time.time() - start
    sweep = nan_sweep(args.bin, args.sweep, args.threads) if args.sweep > 0 else {}
    info = {"command": shlex.join(["nice", "-n", "19", "/usr/bin/python3", *sys.argv]), "date": date,
            "runtime": time.time() - start, "map_seconds": map_seconds,
            "sweep_seconds": time.time() - start - map_seconds, "provenance": provenance(args.bin),
            "threads": args.threads,
            "groups": len({json.dumps(m.cell(x, y)[0], sort_keys=True) for m in maps for x in m.xs for y in m.ys})}
    write_raw(maps, sweep, info, args.out / "stability.json")
    write_figure(maps, args.out / "stability.png")
    write_markdown(maps, sweep, args.out / "stability.md", info)
    print(f"wrote {args.out}/stability.{{md,png,json}} in {time.time() - start:.0f} s")


if __name__ == "__main__":
    main()
