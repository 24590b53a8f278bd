"""The report of an fdphong-bench run: FLIP per run, plots, Markdown tables and the issue's targets.

Usage (through bench/report, which provides the virtual environment):
    report.py OUT/bench.csv [--images DIR] [--markdown FILE] [--prefix bench-]

Writes OUT/bench-report.csv (the input plus flip_mean, flip_p99, flip_mean_image), PNG plots into
--images (default: OUT), and the Markdown tables into --markdown (default: OUT/report.md).
FLIP (flip_evaluator.evaluate(ref, test, "LDR")) is scored over the pixels the per-pixel Phong
reference covers (alpha > 0), like PSNR and RMSE; flip_mean_image is the mean over the whole frame.
Scores are cached in OUT/flip-cache.json by image path and modification time.
"""
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

NUMERIC = {
    "width", "height", "lights", "shininess", "level", "error_target", "frame_ms", "frame_ms_min", "frame_ms_max",
    "frames", "warmup", "warmup_ms", "gpu_ms", "cpu_generate_ms", "cpu_submit_ms", "base_triangles", "patches",
    "patches_culled", "patches_culled_backface", "patches_culled_frustum", "patches_whole", "patches_subdivided",
    "triangles_generated", "evaluation_invocations", "draw_calls", "peak_rss_mib", "psnr", "rmse", "max_error",
    "pixels_over_2", "pixels_over_8", "covered_pixels", "crack_pixels", "flip_mean", "flip_p99", "flip_mean_image",
    "counterpart_psnr", "counterpart_max_error", "counterpart_max_difference", "counterpart_pixels_differing",
    "shading_rmse", "coverage_differences", "p99_error", "budget_ms", "silhouette_flips", "max_shading_error",
}
FAMILY_STYLE = {
    "phong": ("black", "*"), "gouraud": ("tab:gray", "X"), "phong-lean": ("tab:olive", "P"),
    "gouraud-lean": ("tab:brown", "x"), "mixed": ("black", "D"), "quadratic": ("tab:pink", "p"),
    "uniform": ("tab:blue", "o"),
    "adaptive": ("tab:red", "D"), "conventional": ("tab:green", "s"), "ablation": ("tab:purple", "v"),
    "cpu-recursive": ("tab:orange", "^"),
}
PSNR_TARGET = 45.0


def load(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    for r in rows:
        for k in list(r):
            if k in NUMERIC and r[k] != "":
                r[k] = float(r[k])
    return rows


def read_rgba(path):
    image = mpimg.imread(path)  # PNG: float32 in 0..1
    if image.ndim == 2:
        image = np.stack([image] * 3 + [np.ones_like(image)], axis=-1)
    if image.shape[2] == 3:
        image = np.concatenate([image, np.ones(image.shape[:2] + (1,), image.dtype)], axis=-1)
    return image


FLIP_MARGIN = 32  # pixels kept around the covered region: wider than FLIP's filters at 67 ppd


def flip_one(job):
    """FLIP of one run over the covered pixels of the reference. The images are cropped to the
    union of both images' coverage plus a margin (background on both sides scores 0 and costs time)."""
    import flip_evaluator

    ref_path, test_path = job
    ref, test = read_rgba(ref_path), read_rgba(test_path)
    cover = (ref[:, :, 3] > 0) | (test[:, :, 3] > 0)
    ys, xs = np.nonzero(cover)
    if len(ys):
        y0, y1 = max(ys.min() - FLIP_MARGIN, 0), min(ys.max() + FLIP_MARGIN + 1, ref.shape[0])
        x0, x1 = max(xs.min() - FLIP_MARGIN, 0), min(xs.max() + FLIP_MARGIN + 1, ref.shape[1])
    else:
        y0, y1, x0, x1 = 0, ref.shape[0], 0, ref.shape[1]
    r, t = ref[y0:y1, x0:x1], test[y0:y1, x0:x1]
    error_map, _, _ = flip_evaluator.evaluate(np.ascontiguousarray(r[:, :, :3]), np.ascontiguousarray(t[:, :, :3]),
                                              "LDR", applyMagma=False)
    error_map = np.asarray(error_map)
    if error_map.ndim == 3:
        error_map = error_map[:, :, 0]
    covered = r[:, :, 3] > 0
    values = error_map[covered] if covered.any() else error_map.ravel()
    whole = float(error_map.sum()) / float(ref.shape[0] * ref.shape[1])  # mean over the whole frame
    return float(values.mean()), float(np.percentile(values, 99)), whole


def score_flip(rows, base, jobs):
    """Fills flip_mean, flip_p99, flip_mean_image; results are cached by image path and mtime."""
    import json
    from multiprocessing import Pool

    cache_path = os.path.join(base, "flip-cache.json")
    try:
        with open(cache_path) as f:
            cache = json.load(f)
    except (OSError, ValueError):
        cache = {}

    def key(r):
        paths = [os.path.join(base, r["reference"]), os.path.join(base, r["image"])]
        return "|".join(f"{p}@{os.path.getmtime(p):.0f}" for p in paths)

    todo = [r for r in rows if r.get("image") and r.get("reference")]
    missing = [r for r in todo if key(r) not in cache]
    work = [(os.path.join(base, r["reference"]), os.path.join(base, r["image"])) for r in missing]
    with Pool(max(1, jobs)) as pool:
        for i, (r, result) in enumerate(zip(missing, pool.imap(flip_one, work))):
            cache[key(r)] = result
            if sys.stderr.isatty():
                print(f"\rFLIP {i + 1}/{len(missing)}", end="", file=sys.stderr, flush=True)
    if missing and sys.stderr.isatty():
        print(file=sys.stderr)
    with open(cache_path, "w") as f:
        json.dump(cache, f)
    for r in todo:
        r["flip_mean"], r["flip_p99"], r["flip_mean_image"] = cache[key(r)]


def write_csv(rows, path):
    keys = list(rows[0].keys())
    for extra in ("flip_mean", "flip_p99", "flip_mean_image"):
        if extra not in keys:
            keys.append(extra)
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: fmt(r.get(k, "")) for k in keys})


def fmt(v, digits=4):
    if isinstance(v, float):
        if v == int(v) and abs(v) < 1e15:
            return str(int(v))
        return f"{v:.{digits}g}"
    return str(v)


def views(rows):
    out = []
    for r in rows:
        if r["view"] not in out:
            out.append(r["view"])
    return out


def in_view(rows, view):
    return [r for r in rows if r["view"] == view]


def find(rows, method):
    for r in rows:
        if r["method"] == method:
            return r
    return None


def fastest_phong(vr):
    """The faster of fdphong's per-pixel Phong and the lean peer's (phong-lean), or fdphong's alone."""
    runs = [r for r in (find(vr, "phong"), find(vr, "phong-lean")) if r]
    return min(runs, key=lambda r: r["frame_ms"]) if runs else None


def fastest_gouraud(vr):
    runs = [r for r in (find(vr, "gouraud"), find(vr, "gouraud-lean")) if r]
    return min(runs, key=lambda r: r["frame_ms"]) if runs else None


def pareto(points):
    """Points (time, psnr) not dominated by a faster run with at least the same PSNR."""
    best = []
    for t, q, r in sorted(points, key=lambda p: (p[0], -p[1])):
        if not best or q > best[-1][1]:
            best.append((t, q, r))
    return best


def psnr_for_plot(r):
    return min(r["psnr"], 80.0)  # identical images report 999 dB


# ---- plots -----------------------------------------------------------------------------------

def plot_time_vs_error(rows, path, scene_views, metric="psnr"):
    n = len(scene_views)
    cols = min(n, 2)
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(7 * cols, 4.8 * ((n + cols - 1) // cols)),
                             squeeze=False)
    for ax, view in zip(axes.ravel(), scene_views):
        vr = [r for r in in_view(rows, view) if r["family"] != "phong"]
        for family, (colour, marker) in FAMILY_STYLE.items():
            pts = [r for r in vr if r["family"] == family]
            if not pts:
                continue
            ys = [psnr_for_plot(r) if metric == "psnr" else r.get("flip_mean", float("nan")) for r in pts]
            ax.scatter([r["frame_ms"] for r in pts], ys, c=colour, marker=marker, s=28, label=family, alpha=0.8)
        phong = find(in_view(rows, view), "phong")
        if phong:
            ax.axvline(phong["frame_ms"], color="black", ls="--", lw=1, label=f"per-pixel Phong {phong['frame_ms']:.1f} ms")
        lean = find(in_view(rows, view), "phong-lean")
        if lean:
            ax.axvline(lean["frame_ms"], color="tab:olive", ls="--", lw=1,
                       label=f"phong-lean {lean['frame_ms']:.1f} ms")
        if metric == "psnr":
            ax.axhline(PSNR_TARGET, color="tab:red", ls=":", lw=1, label="45 dB")
            front = pareto([(r["frame_ms"], psnr_for_plot(r), r) for r in vr])
        else:
            front = pareto([(r["frame_ms"], -r["flip_mean"], r) for r in vr if "flip_mean" in r])
            front = [(t, -q, r) for t, q, r in front]
        if front:
            ax.step([p[0] for p in front], [p[1] for p in front], where="post", color="gold", lw=2.5, alpha=0.7,
                    zorder=0, label="Pareto front")
        ax.set_xscale("log")
        ax.set_xlabel("median frame time (ms, log)")
        ax.set_ylabel("PSNR vs per-pixel Phong, covered pixels (dB)" if metric == "psnr" else "mean FLIP, covered pixels")
        ax.set_title(view)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="lower right" if metric == "psnr" else "upper right")
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def plot_cost_vs_level(rows, path, scene_views):
    n = len(scene_views)
    cols = min(n, 2)
    fig, axes = plt.subplots((n + cols - 1) // cols, cols, figsize=(7 * cols, 4.5 * ((n + cols - 1) // cols)),
                             squeeze=False)
    series = [("uniform native", lambda r: r["family"] == "uniform" and r["pattern"] == "native", "tab:blue", "o"),
              ("uniform lattice", lambda r: r["family"] == "uniform" and r["pattern"] == "lattice", "tab:cyan", "o"),
              ("conventional TES", lambda r: r["family"] == "conventional", "tab:green", "s"),
              ("CPU recursive", lambda r: r["family"] == "cpu-recursive", "tab:orange", "^")]
    for ax, view in zip(axes.ravel(), scene_views):
        vr = in_view(rows, view)
        for label, pick, colour, marker in series:
            pts = sorted([r for r in vr if pick(r)], key=lambda r: r["level"])
            if pts:
                ax.plot([r["level"] for r in pts], [r["frame_ms"] for r in pts], marker=marker, color=colour, label=label)
        for name, colour in (("phong", "black"), ("gouraud", "tab:gray"), ("phong-lean", "tab:olive"),
                             ("gouraud-lean", "tab:brown"), ("mixed", "black"), ("quadratic", "tab:pink")):
            r = find(vr, name)
            if r:
                ax.axhline(r["frame_ms"], color=colour, ls="--", lw=1, label=f"{name} {r['frame_ms']:.1f} ms")
        ax.set_xscale("log", base=2)
        ax.set_yscale("log")
        ax.set_xticks([1, 2, 4, 8, 16, 32])
        ax.set_xticklabels(["1", "2", "4", "8", "16", "32"])
        ax.set_xlabel("uniform level L (segments per edge)")
        ax.set_ylabel("median frame time (ms, log)")
        ax.set_title(view)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7)
    for ax in axes.ravel()[n:]:
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def ablation_rows(vr):
    """(label, base run, [(scheme, run)]) for each ablation point of a view."""
    out = []
    groups = {}
    for r in vr:
        if r["family"] != "ablation":
            continue
        where = r["method"].split(" ", 2)[2]  # "L8" or "adaptive e2"
        groups.setdefault(where, []).append(r)
    for where, runs in groups.items():
        base = find(vr, "uniform native " + where) if where.startswith("L") else find(vr, where)
        if base:
            out.append((where, base, [(r["ablation"], r) for r in runs]))
    return out


def plot_ablation(rows, path, scene_views):
    schemes = ["dual_space", "culling", "htest", "recovery", "batching", "specialisation", "clusters"]
    n = len(scene_views)
    fig, axes = plt.subplots(1, n, figsize=(4.2 * n, 4.2), squeeze=False)
    for ax, view in zip(axes.ravel(), scene_views):
        groups = ablation_rows(in_view(rows, view))
        width = 0.8 / max(len(groups), 1)
        for g, (where, base, runs) in enumerate(groups):
            ratio = {s: r["frame_ms"] / base["frame_ms"] for s, r in runs}
            xs = [i + g * width for i in range(len(schemes))]
            ax.bar(xs, [ratio.get(s, float("nan")) for s in schemes], width=width, label=f"around {where}")
        ax.axhline(1.0, color="black", lw=1)
        ax.set_xticks([i + 0.4 - width / 2 for i in range(len(schemes))])
        ax.set_xticklabels([s.replace("_", " ") + " off" for s in schemes], rotation=35, ha="right", fontsize=8)
        ax.set_ylabel("frame time / all schemes on")
        ax.set_title(view, fontsize=9)
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)


def best_at_parity(vr, family="adaptive"):
    ok = [r for r in vr if r["family"] == family and r["psnr"] >= PSNR_TARGET]
    return min(ok, key=lambda r: r["frame_ms"]) if ok else None


def plot_axes(rows, path):
    axis_views = [v for v in views(rows) if in_view(rows, v)[0]["axis"] in ("size", "lights", "shininess")]
    if not axis_views:
        return False
    scene = in_view(rows, axis_views[0])[0]["scene"]
    base = [v for v in views(rows) if in_view(rows, v)[0]["axis"] == "scene" and in_view(rows, v)[0]["scene"] == scene]
    fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for ax, (axis, key, label) in zip(axes, [("size", "height", "frame height (px)"), ("lights", "lights", "lights"),
                                             ("shininess", "shininess", "shininess")]):
        vs = base + [v for v in axis_views if in_view(rows, v)[0]["axis"] == axis]
        xs, ph, pl, go, ad = [], [], [], [], []
        for v in sorted(vs, key=lambda v: in_view(rows, v)[0][key]):
            vr = in_view(rows, v)
            xs.append(vr[0][key])
            ph.append(find(vr, "phong")["frame_ms"])
            lean = find(vr, "phong-lean")
            pl.append(lean["frame_ms"] if lean else float("nan"))
            go.append(find(vr, "gouraud")["frame_ms"])
            b = best_at_parity(vr)
            ad.append(b["frame_ms"] if b else float("nan"))
        ax.plot(xs, ph, "k*-", label="per-pixel Phong")
        if not all(math.isnan(t) for t in pl):
            ax.plot(xs, pl, "P--", color="tab:olive", label="phong-lean")
        ax.plot(xs, go, "X-", color="tab:gray", label="Gouraud")
        ax.plot(xs, ad, "D-", color="tab:red", label="fastest adaptive >= 45 dB")
        ax.set_xlabel(label)
        ax.set_ylabel("median frame time (ms)")
        ax.set_yscale("log")
        ax.set_title(f"{scene}: {axis} (others at base)")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return True


# ---- Markdown --------------------------------------------------------------------------------

def md_table(header, lines):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(fmt(c) if not isinstance(c, str) else c for c in line) + " |" for line in lines]
    return "\n".join(out)


def ms(v):
    return f"{v:.2f}" if isinstance(v, float) else str(v)


def db(v):
    return "identical" if v >= 999 else f"{v:.2f}"


def flip(r, key):
    return f"{r[key]:.4f}" if isinstance(r.get(key), float) else "-"


def view_table(vr):
    header = ["method", "ms", "min ms", "frames", "triangles", "culled", "whole", "draws", "MiB", "PSNR dB",
              "RMSE", "max", ">2/255", ">8/255", "FLIP mean", "FLIP p99"]
    lines = []
    for r in vr:
        lines.append([r["method"], ms(r["frame_ms"]), ms(r["frame_ms_min"]), int(r["frames"]),
                      int(r["triangles_generated"]), int(r["patches_culled"]), int(r["patches_whole"]),
                      int(r["draw_calls"]), f"{r['peak_rss_mib']:.0f}", db(r["psnr"]), f"{r['rmse']:.2f}",
                      int(r["max_error"]), int(r["pixels_over_2"]), int(r["pixels_over_8"]), flip(r, "flip_mean"),
                      flip(r, "flip_p99")])
    return md_table(header, lines)


def budget_table(rows):
    """Quality reached against a frame-time budget (the budget family): per view, each budget with the
    error target FrameBudget settled at, the frame time there against the budget, and the PSNR."""
    lines = []
    for v in views(rows):
        runs = sorted([r for r in in_view(rows, v) if r["family"] == "budget"], key=lambda r: r["budget_ms"])
        best = -1.0
        for r in runs:
            monotone = r["psnr"] >= best - 0.5
            best = max(best, r["psnr"])
            lines.append([v, r["method"], ms(r["budget_ms"]), f"{r['error_target']:.2f}", ms(r["frame_ms"]),
                          f"{r['frame_ms'] / r['budget_ms']:.2f}x", db(r["psnr"]), "yes" if monotone else "NO"])
    if not lines:
        return ""
    return ("\n### Frame budget: quality reached against the budget\n\nFrameBudget steers the adaptive error "
            "target over 30 frames towards the budget (a multiple of the view's Gouraud frame time), then the run "
            "times the target it reached. Target: <= 1.25x the budget wherever it is at least 2x Gouraud, and a larger "
            "budget never a PSNR lower by more than 0.5 dB (last column).\n\n" +
            md_table(["view", "method", "budget ms", "target reached", "frame ms", "/ budget", "PSNR",
                      "PSNR >= smaller budgets' - 0.5 dB"], lines))


DENSE_SCENES = ("dense", "engine")


def skip_targets(rows):
    """The cluster tier's targets at 1920x1080, 8 lights: dense scenes <= 0.3x the faster Phong and <= 1.2x
    Gouraud; coarse scenes (shininess 64 and 256) <= 0.35x the faster Phong and <= 2x Gouraud."""
    lines = []
    for v in views(rows):
        vr = in_view(rows, v)
        r0 = vr[0]
        if (int(r0["width"]), int(r0["height"]), int(r0["lights"])) != (1920, 1080, 8):
            continue
        dense = r0["scene"] in DENSE_SCENES
        if not dense and int(r0["shininess"]) not in (64, 256):
            continue
        want_p, want_g = (0.3, 1.2) if dense else (0.35, 2.0)
        b, fp, g = best_at_parity(vr), fastest_phong(vr), find(vr, "gouraud")
        if b is None or fp is None or g is None:
            lines.append([v, "dense" if dense else "coarse", "none >= 45 dB", "-", "-", "-", "missed"])
            continue
        rp, rg = b["frame_ms"] / fp["frame_ms"], b["frame_ms"] / g["frame_ms"]
        fg = fastest_gouraud(vr)
        verdict = "met" if rp <= want_p and rg <= want_g else "missed"
        lines.append([v, f"{'dense' if dense else 'coarse'}: <= {want_p}x / <= {want_g}x",
                      f"{b['method']}, {db(b['psnr'])} dB, {ms(b['frame_ms'])} ms",
                      f"{rp:.2f}x ({fp['method']} {ms(fp['frame_ms'])} ms)",
                      f"{rg:.2f}x (Gouraud {ms(g['frame_ms'])} ms)",
                      f"{b['frame_ms'] / fg['frame_ms']:.2f}x ({fg['method']})", verdict])
    if not lines:
        return ""
    return ("\n### Skipping at scale: adaptive at PSNR >= 45 dB, 1920x1080, 8 lights\n\n"
            "Dense scenes (dense, engine): <= 0.3x the faster Phong (fdphong's or phong-lean) and <= 1.2x fdphong's "
            "Gouraud; coarse scenes at shininess 64 and 256: <= 0.35x the faster Phong and <= 2x Gouraud.\n\n" +
            md_table(["view", "target", "fastest adaptive >= 45 dB", "/ faster Phong", "/ Gouraud", "/ faster Gouraud",
                      "verdict"], lines))


# The methods a user could pick for a view (no ablations, no budget runs: those are experiments).
CHOICES = ("phong", "phong-lean", "gouraud", "gouraud-lean", "mixed", "quadratic", "uniform", "adaptive",
           "conventional", "cpu-recursive")
SUBDIVISION = ("uniform", "adaptive")


def fastest_at(vr, psnr, families=CHOICES):
    runs = [r for r in vr if r["family"] in families and r["psnr"] >= psnr]
    return min(runs, key=lambda r: r["frame_ms"]) if runs else None


def fastest_methods(rows):
    """Per view: the fastest method at PSNR >= 45 dB and at >= 40 dB, fdphong's subdivision against it,
    and where the two rivals (mixed, quadratic) stand."""
    lines = []
    for v in views(rows):
        vr = in_view(rows, v)
        cells = [v]
        for psnr in (45.0, 40.0):
            best, sub = fastest_at(vr, psnr), fastest_at(vr, psnr, SUBDIVISION)
            cells.append(f"{best['method']} ({ms(best['frame_ms'])} ms, {db(best['psnr'])} dB)" if best else "none")
            cells.append(f"{sub['method']}: {sub['frame_ms'] / best['frame_ms']:.2f}x" if sub and best else "none")
        for rival in ("mixed", "quadratic"):
            r = find(vr, rival)
            cells.append(f"{ms(r['frame_ms'])} ms, {db(r['psnr'])} dB" if r else "-")
        lines.append(cells)
    if not lines:
        return ""
    return ("\n### The fastest method per view\n\nEvery method a user could pick (no ablations, no budget runs); "
            "\"subdivision\" is fdphong's fastest uniform or adaptive run at that quality, as a multiple of the "
            "fastest method's time.\n\n" +
            md_table(["view", "fastest >= 45 dB", "subdivision / it", "fastest >= 40 dB", "subdivision / it",
                      "mixed", "quadratic"], lines))


def targets(rows):
    text = []
    # 1. adaptive at parity vs Phong and Gouraud
    lines = []
    for v in views(rows):
        vr = in_view(rows, v)
        phong, gouraud = find(vr, "phong"), find(vr, "gouraud")
        b = best_at_parity(vr)
        if b is None:
            best_psnr = max((r["psnr"] for r in vr if r["family"] == "adaptive"), default=float("nan"))
            lines.append([v, "none >= 45 dB", f"best adaptive {best_psnr:.1f} dB", "-", "-", "missed", "-", "-"])
            continue
        rp, rg = b["frame_ms"] / phong["frame_ms"], b["frame_ms"] / gouraud["frame_ms"]
        fp, fg = fastest_phong(vr), fastest_gouraud(vr)
        verdict = "met" if rp <= 0.5 and rg <= 2 else "missed"
        lines.append([v, b["method"], f"{db(b['psnr'])} dB, {ms(b['frame_ms'])} ms",
                      f"{rp:.2f}x (Phong {ms(phong['frame_ms'])} ms)", f"{rg:.2f}x (Gouraud {ms(gouraud['frame_ms'])} ms)",
                      verdict, f"{b['frame_ms'] / fp['frame_ms']:.2f}x ({fp['method']} {ms(fp['frame_ms'])} ms)",
                      f"{b['frame_ms'] / fg['frame_ms']:.2f}x ({fg['method']} {ms(fg['frame_ms'])} ms)"])
    text.append("### Adaptive subdivision at PSNR >= 45 dB against per-pixel Phong and Gouraud "
                "(target: <= 0.5x Phong and <= 2x Gouraud)\n\nThe target is judged against fdphong's own Phong and "
                "Gouraud modes; the last two columns give the same ratios against the faster of fdphong's mode and "
                "its lean peer (a hand-written shader for the view's light set).\n")
    text.append(md_table(["view", "fastest adaptive >= 45 dB", "its PSNR, time", "/ Phong", "/ Gouraud", "target",
                          "/ faster Phong", "/ faster Gouraud"], lines))
    text.append(skip_targets(rows))
    text.append(fastest_methods(rows))
    text.append(budget_table(rows))
    # 2. TES vs CPU recursive, 3. FD TES vs conventional TES, per level
    for title, peer, want in (("Tessellation stages against the CPU recursive peer at the same level "
                               "(target: CPU / TES >= 5)", "cpu-recursive", 5.0),
                              ("Forward-difference TES against the conventional TES at the same level "
                               "(target: conventional / FD >= 1)", "conventional", 1.0)):
        lines = []
        for v in views(rows):
            vr = in_view(rows, v)
            cells = []
            for r in sorted([r for r in vr if r["family"] == peer], key=lambda r: r["level"]):
                fd = find(vr, f"uniform native L{int(r['level'])}")
                if fd:
                    ratio = r["frame_ms"] / fd["frame_ms"]
                    cells.append(f"L{int(r['level'])}: {ratio:.2f}" + ("" if ratio >= want else "*"))
            if cells:
                lines.append([v, " ".join(cells)])
        text.append(f"\n### {title}\n\nRatio of frame times, peer / forward-difference TES (all schemes on); "
                    f"`*` marks a level where the target is missed.\n")
        text.append(md_table(["view", "per level"], lines))
    return "\n".join(text)


def lean_table(rows):
    """Per view: fdphong's Phong and Gouraud modes against the lean peers (frame-time ratio, and the
    lean image against the library's: max channel difference over the whole frame, 0..255)."""
    lines = []
    for v in views(rows):
        vr = in_view(rows, v)
        cells = [v]
        for mode in ("phong", "gouraud"):
            lib, lean = find(vr, mode), find(vr, mode + "-lean")
            if not lib or not lean:
                cells += [ms(lib["frame_ms"]) if lib else "-", "-", "-", "-"]
                continue
            diff = lean.get("counterpart_max_difference", "")
            cells += [ms(lib["frame_ms"]), ms(lean["frame_ms"]), f"{lib['frame_ms'] / lean['frame_ms']:.2f}x",
                      str(int(diff)) if isinstance(diff, float) and diff >= 0 else "-"]
        lines.append(cells)
    if all(c == "-" for line in lines for c in line[2:4]):
        return "No lean peer ran (they need `--backend egl`).\n"
    return ("fdphong's mode / its lean peer, the same lighting in a shader generated for the view's light set; "
            "`max diff`: the largest RGBA channel difference between the two images over the whole frame (0..255).\n\n"
            + md_table(["view", "fdphong Phong ms", "phong-lean ms", "fdphong / lean Phong", "max diff",
                        "fdphong Gouraud ms", "gouraud-lean ms", "fdphong / lean Gouraud", "max diff"], lines))


# The modes and configurations auto is measured against (fdphong's own, no peers).
MODES = ("phong", "gouraud", "mixed", "quadratic", "uniform", "adaptive")


def auto_table(rows):
    """Auto (the corpus runs it at its default target) against every mode, with the auto-mode issue's four marks:
    >= 45 dB (Gouraud's PSNR where that is >= 45); <= 1.1x the fastest other mode at auto's PSNR or more;
    <= 0.5x Phong where Gouraud is under 45 dB; <= 1.15x Gouraud where it is at 45 dB or more."""
    lines, marks = [], {"quality": [0, 0], "fastest": [0, 0], "phong": [0, 0], "gouraud": [0, 0]}
    for v in views(rows):
        vr = in_view(rows, v)
        a = next((r for r in vr if r["family"] == "auto"), None)
        phong, gouraud = find(vr, "phong"), find(vr, "gouraud")
        if not (a and phong and gouraud):
            continue
        other = fastest_at(vr, a["psnr"], MODES)
        good = gouraud["psnr"] >= 45
        checks = {"quality": a["psnr"] >= (gouraud["psnr"] - 0.01 if good else 45),
                  "fastest": other is None or a["frame_ms"] <= 1.1 * other["frame_ms"]}
        checks["gouraud" if good else "phong"] = (a["frame_ms"] <= 1.15 * gouraud["frame_ms"] if good
                                                  else a["frame_ms"] <= 0.5 * phong["frame_ms"])
        for k, ok in checks.items():
            marks[k][0] += ok
            marks[k][1] += 1
        quad, l8 = find(vr, "quadratic"), find(vr, "uniform native L8")
        e2 = find(vr, "adaptive e2")
        kinds = f"{int(a['clusters_gouraud'])}/{int(a['clusters_phong'])}/{int(a['clusters_subdiv'])}"
        lines.append([v.split("-1920x1080")[0], f"{ms(a['frame_ms'])}, {db(a['psnr'])}, {kinds}", ms(phong["frame_ms"]),
                      f"{ms(gouraud['frame_ms'])}, {db(gouraud['psnr'])}",
                      f"{ms(quad['frame_ms'])}, {db(quad['psnr'])}" if quad else "-",
                      f"{ms(e2['frame_ms'])}, {db(e2['psnr'])}" if e2 else "-",
                      f"{ms(l8['frame_ms'])}, {db(l8['psnr'])}" if l8 else "-",
                      f"{other['method']} {ms(other['frame_ms'])}" if other else "none",
                      f"{a['frame_ms'] / phong['frame_ms']:.2f}", f"{a['frame_ms'] / gouraud['frame_ms']:.2f}",
                      f"{a['frame_ms'] / other['frame_ms']:.2f}" if other else "-",
                      ", ".join(k if ok else f"**not {k}**" for k, ok in checks.items())])
    if not lines:
        return ""
    summary = "; ".join(f"{k}: {n} of {m}" for k, (n, m) in marks.items())
    return ("\n## Auto against every mode\n\nAuto at its default target; clusters Gouraud / per pixel / subdivided. "
            "\"Fastest other\": fdphong's fastest mode or configuration (" + ", ".join(MODES) + ") at auto's PSNR or "
            "more. Marks: quality (>= 45 dB, or Gouraud's PSNR where that is >= 45), fastest (<= 1.1x that), phong "
            "(<= 0.5x Phong where Gouraud is under 45 dB), gouraud (<= 1.15x Gouraud where it is at 45 dB or more). "
            "Met: " + summary + ".\n\n" +
            md_table(["mesh", "auto: ms, dB, G/P/S", "Phong ms", "Gouraud ms, dB", "quadratic ms, dB",
                      "adaptive e2 ms, dB", "L8 ms, dB", "fastest other at >= auto's dB", "auto / Phong",
                      "auto / Gouraud", "auto / that", "marks"], lines))


def corpus_report(rows, images, prefix):
    """fdphong-bench --corpus: adaptive targets against the cheapest uniform level of equal or higher PSNR."""
    meshes = views(rows)
    ratios, draws, promise = [], [], []
    fig, axes = plt.subplots(2, len(meshes), figsize=(3.2 * len(meshes), 6.4), squeeze=False)
    for col, v in enumerate(meshes):
        vr = in_view(rows, v)
        uni = sorted([r for r in vr if r["family"] == "uniform" and r.get("psnr") != ""], key=lambda r: r["level"])
        ada = sorted([r for r in vr if r["family"] == "adaptive" and r.get("psnr") != ""], key=lambda r: r["error_target"])
        gouraud, phong = find(vr, "gouraud"), find(vr, "phong")
        cells = []
        for a in ada:
            better = [u for u in uni if u["psnr"] >= a["psnr"]]
            if not better:
                cells.append("none")
                continue
            u = min(better, key=lambda r: r["triangles_generated"])
            cells.append(f"{a['triangles_generated'] / max(u['triangles_generated'], 1):.2f} / "
                         f"{a['frame_ms'] / u['frame_ms']:.2f} (L{int(u['level'])})")
        label = v.split("-1920x1080")[0]
        base = int(vr[0]["base_triangles"]) if vr and vr[0].get("base_triangles") != "" else 0
        ratios.append([label, str(base), db(gouraud["psnr"]) if gouraud else "", ms(phong["frame_ms"]) if phong else ""]
                      + cells)
        l8 = next((u for u in uni if u["level"] == 8), None)
        draws.append([label, str(int(l8["draw_calls"])) if l8 else ""] + [str(int(a["draw_calls"])) for a in ada])
        promise.append([label] + [f"{a['shading_rmse']:.2f}" + ("" if a["shading_rmse"] <= a["error_target"] else " **over**")
                                  for a in ada])
        for row, key in ((0, "triangles_generated"), (1, "frame_ms")):
            ax = axes[row][col]
            for fam, pts, style in (("uniform", uni, "o-"), ("adaptive", ada, "D-")):
                ax.plot([r["psnr"] for r in pts], [r[key] for r in pts], style, color=FAMILY_STYLE[fam][0], label=fam, ms=3)
            if gouraud:
                ax.plot([gouraud["psnr"]], [gouraud[key]], "X", color="tab:gray", label="gouraud")
            if phong and key == "frame_ms":
                ax.axhline(phong["frame_ms"], color="black", lw=0.8, ls=":", label="phong")
            ax.set_yscale("log")
            ax.set_title(label if row == 0 else "", fontsize=8)
            ax.set_xlabel("PSNR (dB)", fontsize=7)
            ax.set_ylabel("triangles" if row == 0 else "frame ms", fontsize=7)
            ax.tick_params(labelsize=6)
    axes[0][0].legend(fontsize=6)
    fig.tight_layout()
    plot = os.path.join(images, prefix + "corpus.png")
    fig.savefig(plot, dpi=110)
    plt.close(fig)
    targets = [f"e{fmt(t)}" for t in sorted({r["error_target"] for r in rows if r["family"] == "adaptive"})]
    md = [f"Renderer: `{rows[0]['renderer']}`, backend `{rows[0]['backend']}`, CPU `{rows[0]['cpu']}` "
          f"({int(rows[0]['cores'])} cores), commit `{rows[0]['commit'][:12]}`, {len(rows)} runs, {len(meshes)} meshes.\n",
          "## Adaptive triangles / time over the cheapest uniform level of equal or higher PSNR\n",
          md_table(["mesh", "triangles", "Gouraud", "Phong"] + targets, ratios),
          "\n## Draw calls: uniform L8 and each adaptive target\n", md_table(["mesh", "L8"] + targets, draws),
          "\n## The error target: shading RMSE (1/255) at each target\n", md_table(["mesh"] + targets, promise),
          auto_table(rows), "\n## Every run\n"]
    for v in meshes:
        md.append(f"\n### {v}\n")
        md.append(view_table(in_view(rows, v)))
    return md, plot


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("csv")
    ap.add_argument("--images", help="directory for the PNG plots (default: beside the CSV)")
    ap.add_argument("--markdown", help="Markdown tables (default: report.md beside the CSV)")
    ap.add_argument("--prefix", default="bench-", help="file name prefix of the plots")
    ap.add_argument("--no-flip", action="store_true", help="skip FLIP (fast)")
    ap.add_argument("--jobs", type=int, default=os.cpu_count() or 1, help="FLIP processes")
    args = ap.parse_args()
    base = os.path.dirname(os.path.abspath(args.csv))
    images = args.images or base
    os.makedirs(images, exist_ok=True)
    rows = load(args.csv)
    if not rows:
        sys.exit("report: the CSV has no runs")
    if not args.no_flip:
        score_flip(rows, base, args.jobs)
    write_csv(rows, os.path.join(base, "bench-report.csv"))
    if any(r["axis"] == "corpus" for r in rows):
        md, plot = corpus_report([r for r in rows if r["axis"] == "corpus"], images, args.prefix)
        md_path = args.markdown or os.path.join(base, "report.md")
        with open(md_path, "w") as f:
            f.write("\n".join(md) + "\n")
        print(f"report: corpus, {len(rows)} runs -> {md_path}, {plot}")
        return

    scene_views = [v for v in views(rows) if in_view(rows, v)[0]["axis"] in ("scene", "base")]
    plots = {}
    plots["time-vs-error"] = os.path.join(images, args.prefix + "time-vs-error.png")
    plot_time_vs_error(rows, plots["time-vs-error"], scene_views)
    if not args.no_flip:
        plots["time-vs-flip"] = os.path.join(images, args.prefix + "time-vs-flip.png")
        plot_time_vs_error(rows, plots["time-vs-flip"], scene_views, metric="flip")
    plots["cost-vs-level"] = os.path.join(images, args.prefix + "cost-vs-level.png")
    plot_cost_vs_level(rows, plots["cost-vs-level"], scene_views)
    plots["ablation"] = os.path.join(images, args.prefix + "ablation.png")
    plot_ablation(rows, plots["ablation"], scene_views)
    axes_plot = os.path.join(images, args.prefix + "axes.png")
    if plot_axes(rows, axes_plot):
        plots["axes"] = axes_plot

    md = [f"Renderer: `{rows[0]['renderer']}`, backend `{rows[0]['backend']}`, CPU `{rows[0]['cpu']}` "
          f"({int(rows[0]['cores'])} cores), commit `{rows[0]['commit'][:12]}`, {len(rows)} runs.\n",
          "## Targets\n", targets(rows), "\n## Lean peers\n", lean_table(rows),
          "\n## Ablation: frame time with one scheme off / all on\n"]
    ab = []
    for v in scene_views:
        for where, b, runs in ablation_rows(in_view(rows, v)):
            cells = {s: f"{r['frame_ms'] / b['frame_ms']:.2f} ({int(r['triangles_generated'])} tri)" for s, r in runs}
            # Phong and Gouraud have only the specialisation to switch off: the rest is n/a, not skipped.
            missing = "n/a" if where in ("phong", "gouraud") else "skipped"
            ab.append([v, where, f"{ms(b['frame_ms'])} ms, {int(b['triangles_generated'])} tri"] +
                      [cells.get(s, missing) for s in ["dual_space", "culling", "htest", "recovery", "batching",
                                                       "specialisation", "clusters"]])
    md.append(md_table(["view", "around", "all on", "dual space off", "culling off", "H-test off", "recovery off",
                        "batching off", "specialisation off", "clusters off"], ab))
    md.append("\n## Every run\n")
    for v in views(rows):
        md.append(f"\n### {v}\n")
        md.append(view_table(in_view(rows, v)))
    md_path = args.markdown or os.path.join(base, "report.md")
    with open(md_path, "w") as f:
        f.write("\n".join(md) + "\n")
    print(f"report: {len(rows)} runs -> {os.path.join(base, 'bench-report.csv')}, {md_path}, "
          + ", ".join(plots.values()))


if __name__ == "__main__":
    main()
