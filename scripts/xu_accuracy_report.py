# Measures Xu et al.'s closed-form convolution against the reference quadrature (hairshade eval) and writes a report.
import argparse
import csv
import datetime
import hashlib
import json
import shlex
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

REPO = Path(__file__).resolve().parent.parent
ANALYSIS = Path(__file__).resolve().parent / "xu_accuracy_analysis.md"  # hand-written, included verbatim
LOBES = ("R", "TT", "TRT", "total")
GEOMETRIES_PER_SET = 30
SIGMA_A_RATIO = (0.42, 0.70, 1.37)
# Marschner 2003 Table 1 ranges, drawn uniformly (sigma_a_scale log-uniformly).
PARAM_RANGES = {
    "eta": (1.5, 1.6),
    "alpha_R_deg": (-10.0, -5.0),
    "beta_R_deg": (5.0, 10.0),
    "w_c_deg": (10.0, 25.0),
    "delta_eta": (0.2, 0.4),
    "eccentricity": (0.85, 1.0),
    "k_G": (0.5, 5.0),
}
SIGMA_A_SCALE_RANGE = (0.05, 5.0)
DELTA_H_M = 0.5
THETA_RANGE = (-80.0, 80.0)
PHI_RANGE = (-180.0, 180.0)
LAMBDA_RANGE = (0.05, 2.0)
LAMBDA_BANDS = ((0.05, 0.1), (0.1, 0.3), (0.3, 1.0), (1.0, 2.0))
THETA_BANDS = ((0.0, 30.0), (30.0, 60.0), (60.0, 80.0))
VALID_LAMBDA = (0.1, 1.0)
VALID_THETA = 60.0
FLOOR_FRACTION = 1e-3
WORST_COUNT = 10
M_VALUES = (2, 3, 4, 6, 8)  # xu's longitudinal quadrature intervals, for speed against accuracy
PARAM_COLUMNS = (*PARAM_RANGES, "delta_h_M", "sigma_a_scale")
GEOMETRY_COLUMNS = ("theta_o_deg", "phi_o_deg", "theta_j_deg", "phi_j_deg", "lambda")


def parse_args():
    p = argparse.ArgumentParser(description="Accuracy report of the xu convolution against the reference.")
    p.add_argument("--samples", type=int, default=1500, help="number of (parameter set, geometry) samples")
    p.add_argument("--seed", type=int, default=1, help="random seed (the run is deterministic in it)")
    p.add_argument("--bin", type=Path, default=REPO / "build/bin/hairshade", help="hairshade executable")
    p.add_argument("--bench", type=Path, default=REPO / "build/bin/hairshade_bench", help="hairshade_bench executable")
    p.add_argument("--out", type=Path, default=REPO / "scripts/reports", help="output folder")
    return p.parse_args()


def exact6(x):
    """Rounds to 6 significant digits so that the printed inputs are the exact inputs."""
    return float(f"{x:.6g}")


def log_uniform(rng, lo, hi, size=None):
    return np.exp(rng.uniform(np.log(lo), np.log(hi), size))


def draw_params(rng):
    p = {k: exact6(rng.uniform(lo, hi)) for k, (lo, hi) in PARAM_RANGES.items()}
    p["delta_h_M"] = DELTA_H_M
    p["sigma_a_scale"] = exact6(log_uniform(rng, *SIGMA_A_SCALE_RANGE))
    return p


def draw_geometry(rng, n):
    g = {
        "theta_o_deg": rng.uniform(*THETA_RANGE, n),
        "phi_o_deg": rng.uniform(*PHI_RANGE, n),
        "theta_j_deg": rng.uniform(*THETA_RANGE, n),
        "phi_j_deg": rng.uniform(*PHI_RANGE, n),
        "lambda": log_uniform(rng, *LAMBDA_RANGE, n),
    }
    return {k: np.array([exact6(x) for x in v]) for k, v in g.items()}


def direction(theta_deg, phi_deg):
    t, p = np.radians(theta_deg), np.radians(phi_deg)
    return [float(np.sin(t)), float(np.cos(t) * np.cos(p)), float(np.cos(t) * np.sin(p))]


def request_params(p):
    r = {k: p[k] for k in (*PARAM_RANGES, "delta_h_M")}
    r["sigma_a"] = [exact6(p["sigma_a_scale"] * c) for c in SIGMA_A_RATIO]
    return r


def query(geometry, i, method):
    """method: "xu" (the seed variant), "improved" (xu's improved variant) or "reference"."""
    q = {
        "op": "convolve",
        "wo": direction(geometry["theta_o_deg"][i], geometry["phi_o_deg"][i]),
        "xi": direction(geometry["theta_j_deg"][i], geometry["phi_j_deg"][i]),
        "lambda": float(geometry["lambda"][i]),
        "method": "xu" if method == "improved" else method,
    }
    if method == "improved":
        q["variant"] = "improved"
    return q


def luminance(rgb):
    return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]


def run_eval(binary, request):
    r = subprocess.run([str(binary), "eval"], input=json.dumps(request), capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"hairshade eval failed (exit {r.returncode}):\n{r.stderr}")
    return [[luminance(res[lobe]) for lobe in LOBES] for res in json.loads(r.stdout)["results"]]


def evaluate_set(binary, params, geometry):
    """Returns (xu, improved, ref) luminances, each of shape (n, 4) in LOBES order."""
    n = len(geometry["lambda"])
    queries = [query(geometry, i, m) for i in range(n) for m in ("xu", "improved", "reference")]
    y = np.array(run_eval(binary, {"params": request_params(params), "queries": queries}))
    return y[0::3], y[1::3], y[2::3]


def m_sweep_errors(binary, data, floor):
    """Total error of xu for each m in M_VALUES against the references already computed."""
    denom = np.maximum(data["ref_total"], floor)
    errors = {}
    for m in M_VALUES:
        xu_total = np.empty(len(denom))
        for s in np.unique(data["set"]):
            idx = np.flatnonzero(data["set"] == s)
            params = {k: float(data[k][idx[0]]) for k in PARAM_COLUMNS}
            geometry = {k: data[k][idx] for k in GEOMETRY_COLUMNS}
            queries = [dict(query(geometry, i, "xu"), m=m) for i in range(len(idx))]
            xu_total[idx] = np.array(run_eval(binary, {"params": request_params(params), "queries": queries}))[:, 3]
        errors[m] = np.abs(xu_total - data["ref_total"]) / denom
    return errors


def m_sweep_times(bench, repetitions=1):
    """Seconds per (pixel, light) of xu for each m, and of the improved variant (key "improved"), from
    hairshade_bench (one thread): one run's real time, or with repetitions > 1 the median of that many runs' CPU
    time."""
    cmd = [str(bench), "--benchmark_filter=BM_Xu(Improved)?Convolution", "--benchmark_format=json"]
    if repetitions > 1:
        cmd += [f"--benchmark_repetitions={repetitions}", "--benchmark_report_aggregates_only=true"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"{bench} failed (exit {r.returncode}):\n{r.stderr}")
    scale = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
    times = {}
    for b in json.loads(r.stdout)["benchmarks"]:
        if repetitions > 1 and b.get("aggregate_name") != "median":
            continue
        name = b.get("run_name", b["name"])
        key = "improved" if name.startswith("BM_XuImproved") else int(name.split("/")[1])
        times[key] = b["cpu_time" if repetitions > 1 else "real_time"] * scale[b["time_unit"]]
    return times


def set_sizes(samples):
    full, rest = divmod(samples, GEOMETRIES_PER_SET)
    return [GEOMETRIES_PER_SET] * full + ([rest] if rest else [])


def collect(binary, samples, seed):
    """Draws and evaluates all samples; returns a dict of per-sample columns."""
    rng = np.random.default_rng(seed)
    sizes = set_sizes(samples)
    parts = []
    start = time.time()
    for s, n in enumerate(sizes):
        params = draw_params(rng)
        geometry = draw_geometry(rng, n)
        xu, imp, ref = evaluate_set(binary, params, geometry)
        part = {"set": np.full(n, s)}
        part.update({k: np.full(n, v) for k, v in params.items()})
        part.update(geometry)
        part.update({f"xu_{lobe}": xu[:, j] for j, lobe in enumerate(LOBES)})
        part.update({f"imp_{lobe}": imp[:, j] for j, lobe in enumerate(LOBES)})
        part.update({f"ref_{lobe}": ref[:, j] for j, lobe in enumerate(LOBES)})
        parts.append(part)
        done = sum(sizes[: s + 1])
        elapsed = time.time() - start
        eta = elapsed / done * (samples - done)
        print(f"set {s + 1}/{len(sizes)}: {done}/{samples} samples, {elapsed:.0f} s elapsed, ~{eta:.0f} s left",
              flush=True)
    return {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}


def add_errors(data):
    """Adds err_<lobe> (relative to the reference total) and signed_err_total; returns the floor used."""
    floor = FLOOR_FRACTION * float(np.median(data["ref_total"]))
    denom = np.maximum(data["ref_total"], floor)
    for lobe in LOBES:
        data[f"err_{lobe}"] = np.abs(data[f"xu_{lobe}"] - data[f"ref_{lobe}"]) / denom
        data[f"err_imp_{lobe}"] = np.abs(data[f"imp_{lobe}"] - data[f"ref_{lobe}"]) / denom
    data["signed_err_total"] = (data["xu_total"] - data["ref_total"]) / denom
    data["signed_err_imp_total"] = (data["imp_total"] - data["ref_total"]) / denom
    return floor


def write_csv(data, path):
    columns = ["sample", *data]
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for i in range(len(data["lambda"])):
            w.writerow([i] + [f"{data[k][i]:.6g}" for k in data])


def stats(x):
    if len(x) == 0:
        return (np.nan,) * 3
    return float(np.median(x)), float(np.percentile(x, 95)), float(np.max(x))


def pct(x):
    return "–" if np.isnan(x) else f"{100 * x:.3g}%"


def in_band(x, lo, hi, last):
    return (x >= lo) & ((x <= hi) if last else (x < hi))


def band_masks(x, bands, unit=""):
    return [(f"{lo:g}–{hi:g}{unit}", in_band(x, lo, hi, k == len(bands) - 1)) for k, (lo, hi) in enumerate(bands)]


def valid_mask(data):
    return ((data["lambda"] >= VALID_LAMBDA[0]) & (data["lambda"] <= VALID_LAMBDA[1])
            & (np.abs(data["theta_o_deg"]) <= VALID_THETA) & (np.abs(data["theta_j_deg"]) <= VALID_THETA))


def error_table(data, first_header, rows, prefix="err"):
    """Markdown table: one row per (label, mask), each lobe cell 'median / p95 / max' (prefix err: the seed
    variant, err_imp: the improved one)."""
    lines = [f"| {first_header} | n | " + " | ".join(f"{lobe} (median / p95 / max)" for lobe in LOBES) + " |",
             "|---|---:|" + "---:|" * len(LOBES)]
    for label, mask in rows:
        cells = [" / ".join(pct(v) for v in stats(data[f"{prefix}_{lobe}"][mask])) for lobe in LOBES]
        lines.append(f"| {label} | {int(mask.sum())} | " + " | ".join(cells) + " |")
    return lines


def signed_summary(signed):
    return (f"Signed error of the total (xu − ref) / ref: median {pct(np.median(signed))}, "
            f"5th–95th percentile {pct(np.percentile(signed, 5))} … {pct(np.percentile(signed, 95))}; "
            f"xu is above the reference in {100 * np.mean(signed > 0):.0f}% of these samples.")


def worst_indices(data):
    worst = np.max([data[f"err_{lobe}"] for lobe in LOBES], axis=0)
    return np.argsort(-worst)[:WORST_COUNT]


def worst_sample_lines(data, rank, i):
    params = {k: float(data[k][i]) for k in PARAM_COLUMNS}
    geometry = {k: float(data[k][i]) for k in GEOMETRY_COLUMNS}
    one = {k: np.array([v]) for k, v in geometry.items()}
    request = {"params": request_params(params), "queries": [query(one, 0, m) for m in ("xu", "reference")]}
    worst_lobe = max(LOBES, key=lambda lobe: data[f"err_{lobe}"][i])
    lines = [f"### {rank}. sample {i} (set {data['set'][i]}) — worst lobe {worst_lobe}, "
             f"error {pct(data[f'err_{worst_lobe}'][i])}",
             "",
             "θ_o = {theta_o_deg:g}°, φ_o = {phi_o_deg:g}°, θ_j = {theta_j_deg:g}°, φ_j = {phi_j_deg:g}°, "
             "λ = {lambda:g}".format(**geometry) + f"; sigma_a = {params['sigma_a_scale']:g} × {list(SIGMA_A_RATIO)}",
             "",
             "| lobe | Y xu | Y reference | error (rel. to ref total) |",
             "|---|---:|---:|---:|"]
    for lobe in LOBES:
        lines.append(f"| {lobe} | {data[f'xu_{lobe}'][i]:.4g} | {data[f'ref_{lobe}'][i]:.4g} | "
                     f"{pct(data[f'err_{lobe}'][i])} |")
    lines += ["", "```sh", f"echo '{json.dumps(request)}' | build/bin/hairshade eval", "```", ""]
    return lines


def provenance(binary):
    def git(*a):
        r = subprocess.run(["git", "--no-optional-locks", "-C", str(REPO), *a], capture_output=True, text=True)
        return r.stdout.strip() if r.returncode == 0 else "unknown"

    dirty = git("status", "--porcelain", "--untracked-files=no")
    sha = hashlib.sha256(binary.read_bytes()).hexdigest()[:16]
    state = f"with {len(dirty.splitlines())} modified tracked file(s)" if dirty else "clean"
    shown = binary.resolve().relative_to(REPO) if binary.resolve().is_relative_to(REPO) else binary
    return f"git {git('rev-parse', '--short', 'HEAD')} ({state}); `{shown}` sha256 {sha}…"


def write_markdown(data, path, info):
    valid = valid_mask(data)
    signed = data["signed_err_total"]
    param_lines = [f"- `{k}` uniform in [{lo:g}, {hi:g}]" for k, (lo, hi) in PARAM_RANGES.items()]
    lines = [
        "# Accuracy of the Xu et al. 2011 convolution against the reference quadrature",
        "",
        "## How this was produced",
        "",
        f"- Command: `{info['command']}`",
        f"- Date: {info['date']}; runtime {info['runtime']:.0f} s",
        f"- Build: {info['provenance']}",
        f"- Samples: {len(signed)} ({info['sets']} parameter sets, up to {GEOMETRIES_PER_SET} geometries each, "
        f"one `hairshade eval` per set with both methods per geometry); seed {info['seed']}",
        "- Parameters (Marschner 2003 Table 1 ranges), one draw per set:",
        *[f"  {line}" for line in param_lines],
        f"  - `delta_h_M` = {DELTA_H_M:g}; `sigma_a` = s × {list(SIGMA_A_RATIO)}, "
        f"s log-uniform in [{SIGMA_A_SCALE_RANGE[0]:g}, {SIGMA_A_SCALE_RANGE[1]:g}]",
        f"- Geometry, per sample: θ_o, θ_j uniform in [{THETA_RANGE[0]:g}°, {THETA_RANGE[1]:g}°], "
        f"φ_o, φ_j uniform in [{PHI_RANGE[0]:g}°, {PHI_RANGE[1]:g}°], "
        f"λ log-uniform in [{LAMBDA_RANGE[0]:g}, {LAMBDA_RANGE[1]:g}]; "
        "ω = (sin θ, cos θ cos φ, cos θ sin φ), fibre tangent +x; xu with the default m = 4",
        "- All sampled inputs are rounded to 6 significant digits, so the CSV values are the exact inputs.",
        "- Both of xu's variants (`\"variant\": \"seed\"`, the default, and `\"improved\"`) in the same `eval` "
        "calls; the tables up to the speed section are the seed variant's, the improved one has its own section.",
        "- Error per sample and lobe: |Y_xu − Y_ref| / max(Y_ref,total, floor) on the luminance "
        "Y = 0.2126 r + 0.7152 g + 0.0722 b; every lobe is measured relative to the reference *total* of its "
        f"sample. floor = {FLOOR_FRACTION:g} × median(Y_ref,total) = {info['floor']:.4g}.",
        "- Files: `xu_accuracy.csv` (raw per-sample numbers, luminances), `xu_accuracy.png` (figure), "
        "`xu_speed_accuracy.png` (speed against accuracy).",
        "",
        "## Error distribution",
        "",
        *error_table(data, "samples", [("all", np.ones(len(signed), bool))]),
        "",
        signed_summary(signed),
        "",
        "### By λ",
        "",
        *error_table(data, "λ", band_masks(data["lambda"], LAMBDA_BANDS)),
        "",
        "### By |θ_o|",
        "",
        *error_table(data, r"\|θ_o\|", band_masks(np.abs(data["theta_o_deg"]), THETA_BANDS, "°")),
        "",
        "### By |θ_j|",
        "",
        *error_table(data, r"\|θ_j\|", band_masks(np.abs(data["theta_j_deg"]), THETA_BANDS, "°")),
        "",
        "## Valid regime",
        "",
        f"Restricted to λ ∈ [{VALID_LAMBDA[0]:g}, {VALID_LAMBDA[1]:g}], |θ_o| ≤ {VALID_THETA:g}°, "
        f"|θ_j| ≤ {VALID_THETA:g}°.",
        "",
        *error_table(data, "samples", [("valid regime", valid)]),
        "",
        signed_summary(signed[valid]),
        "",
        "## Speed against accuracy: quadrature intervals m",
        "",
        "Xu's longitudinal integral uses m piecewise-linear intervals (seed §3.2). Error of the total over the "
        "same samples and references; time per (pixel, light) on one CPU thread from `hairshade_bench` "
        f"(`{info['bench']}`). The figure `xu_speed_accuracy.png` charts it.",
        "",
        "| m | time per (pixel, light) | total median | p95 | max |",
        "|---:|---:|---:|---:|---:|",
        *[f"| {m} | {info['m_times'][m] * 1e6:.2f} µs | "
          + " | ".join(pct(v) for v in stats(info['m_errors'][m])) + " |" for m in M_VALUES],
        "",
        "## The improved variant (`xu.variant` \"improved\")",
        "",
        "`glsl/hs_xu_improved.glsl` (issue 14 §2): R from least-squares C_k(θ_d, η) instead of Schlick's; TT as a "
        "Gaussian less its value at the edge of its azimuthal range |φ − π| < π − 2 asin(1/η′), zero beyond, through "
        "the exact peak and energy; TRT through its exact glint-rule energy with linear-Gaussian tails; a "
        "three-point Gauss–Hermite longitudinal rule about the maximum of the exact light profile × M_p × "
        "cos²θ_i / cos²θ_d instead of m piecewise-linear intervals. The same samples and references.",
        "",
        "| samples | n | seed total (median / p95 / max) | improved total (median / p95 / max) |",
        "|---|---:|---:|---:|",
        *[f"| {label} | {int(mask.sum())} | " + " / ".join(pct(v) for v in stats(data['err_total'][mask])) + " | "
          + " / ".join(pct(v) for v in stats(data['err_imp_total'][mask])) + " |"
          for label, mask in [("all", np.ones(len(signed), bool)), *band_masks(data["lambda"], LAMBDA_BANDS),
                              ("valid regime", valid)]],
        "",
        "Per lobe, all samples:",
        "",
        *error_table(data, "samples", [("all", np.ones(len(signed), bool))], "err_imp"),
        "",
        signed_summary(data["signed_err_imp_total"]).replace("(xu − ref)", "(improved − ref)"),
        "",
        *error_table(data, "λ", band_masks(data["lambda"], LAMBDA_BANDS), "err_imp"),
        "",
        f"Time per (pixel, light), same benchmark run: {info['m_times']['improved'] * 1e6:.2f} µs "
        f"({info['m_times']['improved'] / info['m_times'][4]:.2f}× the seed's m = 4) on the CPU mirror. In the renderer "
        "(llvmpipe) a light's frame cost is measured by scripts/xu_variant_cost.py: "
        "[xu_variant_cost.md](xu_variant_cost.md).",
        "",
        f"Goal (issue 14): median ≤ 1% and p95 ≤ 5% of the total over these ranges. Measured: median "
        f"{pct(np.median(data['err_imp_total']))}, p95 {pct(np.percentile(data['err_imp_total'], 95))}; "
        f"{int(np.sum(data['err_imp_total'] > 0.05))} samples above 5%, of which the largest lobe error is R in "
        f"{int(np.sum((data['err_imp_total'] > 0.05) & (data['err_imp_R'] >= np.maximum(data['err_imp_TT'], data['err_imp_TRT']))))}, "
        f"TT in {int(np.sum((data['err_imp_total'] > 0.05) & (data['err_imp_TT'] > np.maximum(data['err_imp_R'], data['err_imp_TRT']))))}, "
        f"TRT in {int(np.sum((data['err_imp_total'] > 0.05) & (data['err_imp_TRT'] > np.maximum(data['err_imp_R'], data['err_imp_TT']))))}.",
        "",
        f"## The {WORST_COUNT} worst samples",
        "",
        "Ranked by the largest of the four errors (R, TT, TRT, total). Y values are luminances; "
        "each command reproduces the sample (the first result is xu, the second the reference).",
        "",
    ]
    for rank, i in enumerate(worst_indices(data), 1):
        lines += worst_sample_lines(data, rank, i)
    lines += ["## Where it fails and why", "", ANALYSIS.read_text().strip(), ""]
    path.write_text("\n".join(lines))


def plot_histogram(ax, data):
    err = np.maximum(data["err_total"], 1e-6)
    imp = np.maximum(data["err_imp_total"], 1e-6)
    bins = np.logspace(np.log10(min(err.min(), imp.min())), np.log10(max(err.max(), imp.max())), 50)
    ax.hist(err, bins=bins, color="0.4", alpha=0.7, label="seed variant")
    ax.hist(imp, bins=bins, color="C3", alpha=0.5, label="improved variant")
    ax.axvline(0.05, color="k", lw=0.8, ls=":")
    ax.set_xscale("log")
    ax.set_xlabel("relative error of the total (below 1e-6 counted at 1e-6)")
    ax.set_ylabel("samples")
    ax.set_title("(1) total relative error (dotted: 5%)")
    ax.legend(fontsize=7)


def binned(x, y, edges, q):
    idx = np.clip(np.digitize(x, edges) - 1, 0, len(edges) - 2)
    return np.array([np.percentile(y[idx == b], q) if np.any(idx == b) else np.nan for b in range(len(edges) - 1)])


def plot_vs_lambda(ax, data):
    edges = np.logspace(np.log10(LAMBDA_RANGE[0]), np.log10(LAMBDA_RANGE[1]), 11)
    centres = np.sqrt(edges[:-1] * edges[1:])
    for lobe, colour in zip(LOBES, ("C0", "C1", "C2", "k")):
        err = data[f"err_{lobe}"]
        ax.plot(centres, binned(data["lambda"], err, edges, 50), "-o", ms=3, color=colour, label=f"{lobe} median")
        ax.plot(centres, binned(data["lambda"], err, edges, 95), "--", color=colour, label=f"{lobe} p95")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("λ")
    ax.set_ylabel("relative error")
    ax.set_title("(2) per-lobe error vs λ (solid median, dashed p95)")
    ax.legend(fontsize=6, ncol=2)


def plot_vs_theta(ax, data):
    edges = np.arange(THETA_RANGE[0], THETA_RANGE[1] + 1, 10.0)
    centres = 0.5 * (edges[:-1] + edges[1:])
    for key, label, colour in (("theta_o_deg", "θ_o", "C3"), ("theta_j_deg", "θ_j", "C4")):
        ax.plot(centres, binned(data[key], data["err_total"], edges, 95), "-o", ms=3, color=colour,
                label=f"p95 vs {label}")
        ax.plot(centres, binned(data[key], data["err_total"], edges, 50), ":", color=colour,
                label=f"median vs {label}")
    ax.set_yscale("log")
    ax.set_xlabel("θ (degrees, 10° bands)")
    ax.set_ylabel("relative error of the total")
    ax.set_title("(3) total error vs θ_o and θ_j")
    ax.legend(fontsize=7)


def plot_scatter(ax, data, floor):
    low = 1e-3 * floor
    for lobe, colour in zip(LOBES, ("C0", "C1", "C2", "k")):
        ax.scatter(np.maximum(data[f"ref_{lobe}"], low), np.maximum(data[f"xu_{lobe}"], low), s=3, alpha=0.4,
                   color=colour, label=lobe, linewidths=0)
    hi = max(max(data[f"{method}_{lobe}"].max() for lobe in LOBES) for method in ("xu", "ref"))
    ax.plot([low, hi], [low, hi], color="0.5", lw=0.8)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("Y reference")
    ax.set_ylabel("Y xu")
    ax.set_title(f"(4) xu vs reference (values below {low:.1e} = floor/1000 clipped)")
    ax.legend(fontsize=7, markerscale=3)


def write_figure(data, floor, path):
    fig, axes = plt.subplots(2, 2, figsize=(12, 9))
    plot_histogram(axes[0, 0], data)
    plot_vs_lambda(axes[0, 1], data)
    plot_vs_theta(axes[1, 0], data)
    plot_scatter(axes[1, 1], data, floor)
    fig.suptitle(f"xu vs reference convolution, {len(data['lambda'])} samples")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write_speed_figure(info, path):
    fig, ax = plt.subplots(figsize=(6, 4.5))
    t = [info["m_times"][m] * 1e6 for m in M_VALUES]
    for q, style, label in ((50, "o-", "median"), (95, "s--", "95th percentile")):
        e = [np.percentile(info["m_errors"][m], q) for m in M_VALUES]
        ax.plot(t, e, style, label=label)
        for m, x, y in zip(M_VALUES, t, e):
            ax.annotate(f"m={m}", (x, y), textcoords="offset points", xytext=(4, 4), fontsize=8)
        x_imp, y_imp = info["m_times"]["improved"] * 1e6, np.percentile(info["imp_errors"], q)
        ax.plot([x_imp], [y_imp], "*" if q == 50 else "X", color="C3", ms=11,
                label=f"improved variant, {label}")
    ax.set_xlabel("time per (pixel, light), µs, one CPU thread")
    ax.set_ylabel("relative error of the total")
    ax.set_yscale("log")
    ax.set_title("xu: speed against accuracy (seed variant over m; improved variant)")
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def main():
    args = parse_args()
    args.out.mkdir(parents=True, exist_ok=True)
    start = time.time()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    data = collect(args.bin, args.samples, args.seed)
    floor = add_errors(data)
    print("xu for each m ...", flush=True)
    m_errors = m_sweep_errors(args.bin, data, floor)
    m_times = m_sweep_times(args.bench)
    info = {"command": shlex.join([sys.executable, *sys.argv]), "date": date, "runtime": time.time() - start,
            "seed": args.seed, "sets": len(set_sizes(args.samples)), "floor": floor,
            "provenance": provenance(args.bin), "m_errors": m_errors, "m_times": m_times,
            "imp_errors": data["err_imp_total"],
            "bench": args.bench.resolve().relative_to(REPO) if args.bench.resolve().is_relative_to(REPO) else args.bench}
    write_csv(data, args.out / "xu_accuracy.csv")
    write_figure(data, floor, args.out / "xu_accuracy.png")
    write_markdown(data, args.out / "xu_accuracy.md", info)
    write_speed_figure(info, args.out / "xu_speed_accuracy.png")
    print(f"wrote {args.out}/xu_accuracy.{{md,png,csv}} and xu_speed_accuracy.png in {time.time() - start:.0f} s")


if __name__ == "__main__":
    main()
