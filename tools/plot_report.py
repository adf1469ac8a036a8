#!/usr/bin/env python3
"""Figures of a `gnp compare` report, as PNG and SVG in REPORT/figures/.

    python3 tools/plot_report.py report/ [--gnp build/release/bin/gnp]

Needs matplotlib (Debian: apt-get install -y python3-matplotlib); the GNP graphs also need
Graphviz `dot` and a `gnp` binary, and are skipped without them. Figures:

  learning_angle_50, learning_angle_500   mean |angle to ball| per 50 / 500 training steps
  learning_close_wall_500                 close-to-wall steps per 500 training steps
      (trained methods: mean over the seeds, band = 95% confidence interval of the mean)
  evolution_best                          best fitness per generation (evolved methods, band)
  hill_climbing_top3                      mean fitness of the three fittest against evaluations,
                                          each evolved method with a hill-climb stage beside the
                                          evolved method with the same genome and none
  traces                                  robot and ball paths of the first seed on the field,
                                          one row per method, one column per traced scenario
  graph-<method>                          the best GNP graph of the first seed (gnp show --dot)
"""

import argparse
import csv
import json
import math
import os
import shutil
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Rectangle  # noqa: E402
from matplotlib.ticker import MaxNLocator  # noqa: E402

# Two-sided 95% Student t critical values by degrees of freedom; 1.96 beyond the table.
T95 = [None, 12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228, 2.201, 2.179,
       2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060,
       2.056, 2.052, 2.048, 2.045, 2.042]


def t95(dof):
    return T95[dof] if dof < len(T95) else 1.96


def mean_band(rows):
    """Per index: mean and 95% CI half-width over the rows (cut to the shortest)."""
    n = min(len(r) for r in rows)
    means, halves = [], []
    for i in range(n):
        v = [r[i] for r in rows if not math.isnan(r[i])]
        if not v:
            means.append(math.nan)
            halves.append(math.nan)
            continue
        m = sum(v) / len(v)
        means.append(m)
        if len(v) < 2:
            halves.append(0.0)
            continue
        sd = math.sqrt(sum((x - m) ** 2 for x in v) / (len(v) - 1))
        halves.append(t95(len(v) - 1) * sd / math.sqrt(len(v)))
    return means, halves


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def number(text):
    try:
        return float(text)
    except (TypeError, ValueError):
        return math.nan


def seed_dirs(report, method):
    base = os.path.join(report, "methods", method)
    if not os.path.isdir(base):
        return []
    seeds = [d for d in os.listdir(base) if d.startswith("seed-") and d[5:].isdigit()]
    return [os.path.join(base, d) for d in sorted(seeds, key=lambda d: int(d[5:]))]


def save(fig, out_dir, name, written):
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, f"{name}.{ext}")
        fig.savefig(path, dpi=120 if ext == "png" else None, bbox_inches="tight")
        written.append(path)
    plt.close(fig)


def band_plot(ax, x, means, halves, label):
    line, = ax.plot(x, means, label=label, linewidth=1.2)
    lo = [m - h for m, h in zip(means, halves)]
    hi = [m + h for m, h in zip(means, halves)]
    ax.fill_between(x, lo, hi, color=line.get_color(), alpha=0.2, linewidth=0)


def grouped(values, k, how):
    """Consecutive groups of k values (full groups only), averaged or summed."""
    out = []
    for i in range(0, len(values) - k + 1, k):
        g = values[i:i + k]
        out.append(sum(g) / k if how == "mean" else sum(g))
    return out


def learning_curves(report, methods, out_dir, written):
    curves = {}
    for m in methods:
        if m["kind"] != "train":
            continue
        runs = []
        for d in seed_dirs(report, m["name"]):
            path = os.path.join(d, "curve.csv")
            if os.path.exists(path):
                runs.append(read_csv(path))
        if runs and runs[0]:
            curves[m["name"]] = (m["label"], runs)
    if not curves:
        print("plot_report: no trained methods, no learning curves")
        return
    specs = [("learning_angle_50", 50, "mean_abs_ball_angle_deg", "mean",
              "mean |angle to ball| per 50 steps (deg)"),
             ("learning_angle_500", 500, "mean_abs_ball_angle_deg", "mean",
              "mean |angle to ball| per 500 steps (deg)"),
             ("learning_close_wall_500", 500, "close_to_wall_steps", "sum",
              "close-to-wall steps per 500 steps")]
    for name, window, column, how, ylabel in specs:
        fig, ax = plt.subplots(figsize=(8, 4.5))
        drawn = 0
        for label, runs in curves.values():
            steps = [int(r["step"]) for r in runs[0]]
            base = steps[0] if steps else 0
            if base == 0 or window % base != 0:
                print(f"plot_report: {label}: curve window {base} does not divide {window}")
                continue
            k = window // base
            rows = [grouped([number(r[column]) for r in run], k, how) for run in runs]
            means, halves = mean_band(rows)
            x = [(i + 1) * window for i in range(len(means))]
            band_plot(ax, x, means, halves, f"{label} ({len(runs)} seeds)")
            drawn += 1
        if drawn == 0:
            plt.close(fig)
            continue
        ax.set_xlabel("training step")
        ax.set_ylabel(ylabel)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, out_dir, name, written)


def read_stats(run_dir):
    path = os.path.join(run_dir, "stats.csv")
    if not os.path.exists(path):
        return None
    rows = read_csv(path)
    return {
        "generation": [int(r["generation"]) for r in rows],
        "evaluations": [number(r["evaluations"]) for r in rows],
        "best": [number(r["best"]) for r in rows],
        "top3_mean": [number(r.get("top3_mean")) for r in rows],
    }


def evolved(report, methods):
    out = []
    for m in methods:
        if m["kind"] != "evolve":
            continue
        runs, config = [], None
        for d in seed_dirs(report, m["name"]):
            s = read_stats(os.path.join(d, "run"))
            if s:
                runs.append(s)
                if config is None:
                    with open(os.path.join(d, "run", "config.json")) as f:
                        config = json.load(f)
        if runs:
            out.append((m, runs, config))
    return out


def evolution_figures(report, methods, out_dir, written):
    runs = evolved(report, methods)
    if not runs:
        print("plot_report: no evolved methods, no evolution figures")
        return
    cols = min(3, len(runs))
    rows = (len(runs) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.5 * cols, 3.3 * rows), squeeze=False)
    for ax in axes.flat[len(runs):]:
        ax.axis("off")
    for ax, (m, seeds, _) in zip(axes.flat, runs):
        means, halves = mean_band([s["best"] for s in seeds])
        band_plot(ax, seeds[0]["generation"][:len(means)], means, halves, "best")
        ax.set_title(f"{m['label']} ({len(seeds)} seeds)", fontsize=9)
        ax.set_xlabel("generation")
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_ylabel("best fitness")
        ax.grid(alpha=0.3)
    fig.tight_layout()
    save(fig, out_dir, "evolution_best", written)

    def has_hill_climb(config):
        return any((s.get("id") if isinstance(s, dict) else s) == "hill-climb"
                   for s in config.get("pipeline", []))

    # A method with hill-climbing beside those that differ from it in the pipeline only (the
    # same genome space and problem): gnp-frl and gnp-frl-no-hc, not gnp-walls and gnp.
    pairs = []
    for m, seeds, config in runs:
        if not has_hill_climb(config):
            continue
        partners = [(pm, ps) for pm, ps, pc in runs
                    if not has_hill_climb(pc) and pc.get("genome") == config.get("genome")
                    and pc.get("problem") == config.get("problem")]
        if partners:
            pairs.append(((m, seeds), partners))
    if not pairs:
        print("plot_report: no evolved method with hill-climbing, no top-3 figure")
        return
    fig, axes = plt.subplots(1, len(pairs), figsize=(6.5 * len(pairs), 4), squeeze=False)
    for ax, ((m, seeds), partners) in zip(axes.flat, pairs):
        for pm, ps in [(m, seeds)] + partners:
            means, halves = mean_band([s["top3_mean"] for s in ps])
            band_plot(ax, ps[0]["evaluations"][:len(means)], means, halves,
                      f"{pm['label']} ({len(ps)} seeds)")
        ax.set_xlabel("evaluations")
        ax.set_ylabel("mean fitness of the three fittest")
        ax.set_title("with vs without hill-climbing", fontsize=9)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    save(fig, out_dir, "hill_climbing_top3", written)


def field_size(summary):
    world = summary.get("scoring", {}).get("problem", {}).get("params", {}).get("world")
    if isinstance(world, dict):
        return world.get("field_width_m", 1.5), world.get("field_height_m", 1.3)
    return 1.5, 1.3


def segments(rows, xkey, ykey):
    """Paths split where the ball respawned, so no line jumps across the field."""
    out, cur = [], []
    for r in rows:
        if "ball_respawned" in r.get("events", "") and cur:
            out.append(cur)
            cur = []
        cur.append((number(r[xkey]), number(r[ykey])))
    if cur:
        out.append(cur)
    return out


def traces_figure(report, summary, methods, out_dir, written):
    scenarios = []
    table = []
    for m in methods:
        dirs = seed_dirs(report, m["name"])
        tdir = os.path.join(dirs[0], "traces") if dirs else None
        if not tdir or not os.path.isdir(tdir):
            continue
        files = sorted(f[:-4] for f in os.listdir(tdir) if f.endswith(".csv"))
        for f in files:
            if f not in scenarios:
                scenarios.append(f)
        table.append((m, tdir))
    if not table:
        print("plot_report: no traces")
        return
    w, h = field_size(summary)
    fig, axes = plt.subplots(len(table), len(scenarios),
                             figsize=(2.6 * len(scenarios), 2.35 * len(table)), squeeze=False)
    for i, (m, tdir) in enumerate(table):
        for j, sc in enumerate(scenarios):
            ax = axes[i][j]
            ax.add_patch(Rectangle((0, 0), w, h, fill=False, linewidth=1.5, color="0.3"))
            for spine in ax.spines.values():
                spine.set_visible(False)
            ax.set_xlim(-0.03, w + 0.03)
            ax.set_ylim(-0.03, h + 0.03)
            ax.set_aspect("equal")
            ax.set_xticks([])
            ax.set_yticks([])
            if i == 0:
                ax.set_title(sc, fontsize=8)
            if j == 0:
                ax.set_ylabel(m["label"], fontsize=7)
            path = os.path.join(tdir, sc + ".csv")
            if not os.path.exists(path):
                continue
            rows = read_csv(path)
            if not rows:
                continue
            for seg in segments(rows, "ball_x_m", "ball_y_m"):
                ax.plot([p[0] for p in seg], [p[1] for p in seg], color="tab:orange",
                        linewidth=0.8, linestyle=":")
            xs = [number(r["robot_x_m"]) for r in rows]
            ys = [number(r["robot_y_m"]) for r in rows]
            ax.plot(xs, ys, color="tab:blue", linewidth=0.8)
            ax.plot(xs[0], ys[0], marker="s", color="tab:blue", markersize=4)
            ax.plot(number(rows[0]["ball_x_m"]), number(rows[0]["ball_y_m"]), marker="o",
                    color="tab:orange", markersize=4)
            spawns = [r for r in rows if "ball_respawned" in r.get("events", "")]
            ax.plot([number(r["ball_x_m"]) for r in spawns], [number(r["ball_y_m"]) for r in spawns],
                    linestyle="none", marker="o", markerfacecolor="none", color="tab:orange",
                    markersize=4)
            hits = [r for r in rows if "ball_reached" in r.get("events", "")]
            ax.plot([number(r["robot_x_m"]) for r in hits], [number(r["robot_y_m"]) for r in hits],
                    linestyle="none", marker="*", color="tab:green", markersize=5)
            walls = [r for r in rows if "wall_contact" in r.get("events", "")]
            ax.plot([number(r["robot_x_m"]) for r in walls],
                    [number(r["robot_y_m"]) for r in walls],
                    linestyle="none", marker=".", color="tab:red", markersize=2)
    fig.tight_layout(rect=(0, 0, 1, 0.985))
    fig.suptitle("robot (blue, square: start), ball (orange: start, rings: respawns, dotted: "
                 "rolling), reaches (green stars), wall contacts (red)", fontsize=8, y=0.999)
    save(fig, out_dir, "traces", written)


def find_gnp(given):
    if given:
        return given if os.path.exists(given) or shutil.which(given) else None
    if os.environ.get("GNP"):
        return os.environ["GNP"]
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    for candidate in ("build/release/bin/gnp", "build/bin/gnp"):
        path = os.path.join(here, candidate)
        if os.path.exists(path):
            return path
    return shutil.which("gnp")


def graphs(report, methods, out_dir, written, gnp):
    evolve = [m for m in methods if m["kind"] == "evolve"]
    if not evolve:
        return
    dot = shutil.which("dot")
    if dot is None or gnp is None:
        print("plot_report: no GNP graphs (" + ("Graphviz dot" if dot is None else "a gnp binary")
              + " not found; --gnp PATH names the binary)")
        return
    for m in evolve:
        dirs = seed_dirs(report, m["name"])
        best = os.path.join(dirs[0], "run", "best.json") if dirs else None
        if not best or not os.path.exists(best):
            continue
        # The run's node models are in its own folder; show runs the best's episodes to count
        # node visits, from the report's folder so relative config paths resolve as they did.
        shown = subprocess.run([gnp, "show", best, "--dot"], capture_output=True, text=True)
        if shown.returncode != 0:
            print(f"plot_report: gnp show {best} failed: {shown.stderr.strip()}")
            continue
        dot_file = os.path.join(out_dir, f"graph-{m['name']}.dot")
        with open(dot_file, "w") as f:
            f.write(shown.stdout)
        for ext in ("png", "svg"):
            path = os.path.join(out_dir, f"graph-{m['name']}.{ext}")
            subprocess.run([dot, f"-T{ext}", dot_file, "-o", path], check=True)
            written.append(path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("report", help="a gnp compare output directory")
    parser.add_argument("--gnp", help="the gnp binary, for the GNP graphs (gnp show --dot)")
    args = parser.parse_args()
    summary_file = os.path.join(args.report, "summary.json")
    if not os.path.exists(summary_file):
        sys.exit(f"plot_report: {summary_file} not found: run gnp compare first")
    with open(summary_file) as f:
        summary = json.load(f)
    methods = summary["methods"]
    out_dir = os.path.join(args.report, "figures")
    os.makedirs(out_dir, exist_ok=True)
    written = []
    learning_curves(args.report, methods, out_dir, written)
    evolution_figures(args.report, methods, out_dir, written)
    traces_figure(args.report, summary, methods, out_dir, written)
    graphs(args.report, methods, out_dir, written, find_gnp(args.gnp))
    print(f"plot_report: {len(written)} files in {out_dir}")


if __name__ == "__main__":
    main()
