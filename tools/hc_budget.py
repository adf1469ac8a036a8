#!/usr/bin/env python3
"""Hill-climbing against none at an equal evaluation budget, from a gnp compare report.

usage: hc_budget.py REPORT [--with gnp-frl] [--without gnp-frl-no-hc] [--json FILE]

For each seed of the two methods, reads RUN/stats.csv and takes the mean fitness of the three
fittest (`top3_mean`) of the last generation logged at or before 25 %, 50 % and 100 % of the
budget (the config's stop.max_evaluations); prints the means over seeds, Welch's t-test and the
Mann-Whitney U test (two-sided, SciPy). From the final checkpoint of each run with the stage it
also sums the hill-climbing tallies: attempts, candidates whose fitness differed from their
parent's (the move changed the outcome of the episodes) and candidates kept.
"""
import argparse
import csv
import glob
import json
import os
import sys

from scipy import stats


def runs(report, method):
    dirs = sorted(glob.glob(os.path.join(report, "methods", method, "seed-*", "run")),
                  key=lambda d: int(d.split("seed-")[1].split(os.sep)[0]))
    if not dirs:
        sys.exit(f"hc_budget: no runs of {method} in {report}/methods")
    return dirs


def budget(run):
    with open(os.path.join(run, "config.json")) as f:
        return json.load(f)["stop"]["max_evaluations"]


def top3_at(run, evaluations):
    best = None
    with open(os.path.join(run, "stats.csv")) as f:
        for row in csv.DictReader(f):
            if int(row["evaluations"]) <= evaluations:
                best = float(row["top3_mean"])
    return best


def tallies(run):
    checkpoints = sorted(glob.glob(os.path.join(run, "checkpoints", "gen-*.json")))
    if not checkpoints:
        return {}
    with open(checkpoints[-1]) as f:
        return json.load(f).get("counters", {})


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("report")
    parser.add_argument("--with", dest="with_hc", default="gnp-frl")
    parser.add_argument("--without", default="gnp-frl-no-hc")
    parser.add_argument("--json", help="also write the figures to this file")
    args = parser.parse_args()
    a, b = runs(args.report, args.with_hc), runs(args.report, args.without)
    total = budget(a[0])
    if budget(b[0]) != total:
        sys.exit(f"hc_budget: different budgets: {total} vs {budget(b[0])}")
    out = {"with": args.with_hc, "without": args.without, "budget": total, "seeds": len(a),
           "points": []}
    print(f"{args.with_hc} ({len(a)} seeds) vs {args.without} ({len(b)} seeds), "
          f"budget {total} evaluations: top-3 mean fitness")
    for share in (0.25, 0.5, 1.0):
        x = [top3_at(r, share * total) for r in a]
        y = [top3_at(r, share * total) for r in b]
        welch = stats.ttest_ind(x, y, equal_var=False).pvalue
        mwu = stats.mannwhitneyu(x, y, alternative="two-sided").pvalue
        mx, my = sum(x) / len(x), sum(y) / len(y)
        out["points"].append({"share": share, "with": x, "without": y, "mean_with": mx,
                              "mean_without": my, "welch_p": welch, "mann_whitney_p": mwu})
        print(f"  {100 * share:5.0f} %: {mx:.3f} vs {my:.3f}  Welch p {welch:.3f}, "
              f"Mann-Whitney p {mwu:.3f}")
    counts = {}
    for r in a:
        for k, v in tallies(r).items():
            counts[k] = counts.get(k, 0) + v
    out["tallies"] = counts
    attempts = counts.get("hill_climb.attempts", 0)
    if attempts:
        print(f"  hill-climbing candidates: {attempts}, outcome changed "
              f"{counts.get('hill_climb.changed', 0)} "
              f"({100 * counts.get('hill_climb.changed', 0) / attempts:.1f} %), kept "
              f"{counts.get('hill_climb.accepted', 0)} "
              f"({100 * counts.get('hill_climb.accepted', 0) / attempts:.1f} %)")
    else:
        print("  no hill-climbing tallies in the checkpoints (runs made before the stage kept them)")
    if args.json:
        with open(args.json, "w") as f:
            json.dump(out, f, indent=1)
            f.write("\n")


if __name__ == "__main__":
    main()
