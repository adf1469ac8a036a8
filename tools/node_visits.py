#!/usr/bin/env python3
"""Processing-node visits of evolved GNP controllers on the test scenarios, by node function.

usage: node_visits.py [--gnp PATH] [--scenarios S,...] [--episodes N] [--min-share F] RUN...

For each run directory (or best.json), runs `gnp show --json` on each scenario, sums the visits
of the processing nodes over the scenarios by function, and prints one line per run with each
function's share of the processing visits (those at or above --min-share, default 0.02), and
whether at least two trained nodes (functions named frl_*) have 10 % or more each. The default
scenarios are the test battery's: test-set and close-to-wall-1..4. --json prints the shares as
JSON instead.
"""
import argparse
import json
import os
import shutil
import subprocess
import sys

BATTERY = ["test-set", "close-to-wall-1", "close-to-wall-2", "close-to-wall-3", "close-to-wall-4"]


def find_gnp(given):
    if given:
        return given
    here = os.path.dirname(os.path.abspath(__file__))
    for candidate in ("build/release/bin/gnp", "build/bin/gnp"):
        path = os.path.join(here, "..", candidate)
        if os.path.exists(path):
            return path
    return shutil.which("gnp")


def visits(gnp, best, scenarios, episodes):
    by_function = {}
    for scenario in scenarios:
        cmd = [gnp, "show", best, "--json", "--scenario", scenario]
        if episodes:
            cmd += ["--episodes", str(episodes)]
        shown = subprocess.run(cmd, capture_output=True, text=True)
        if shown.returncode != 0:
            sys.exit(f"node_visits: {' '.join(cmd)}: {shown.stderr.strip()}")
        for node in json.loads(shown.stdout)["nodes"]:
            if node["type"] != "processing":
                continue
            for sub in node["subs"]:
                by_function[sub["function"]] = by_function.get(sub["function"], 0) + sub.get("visits", 0)
    total = sum(by_function.values())
    return {f: v / total for f, v in by_function.items()} if total else {}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", nargs="+")
    parser.add_argument("--gnp")
    parser.add_argument("--scenarios", default=",".join(BATTERY))
    parser.add_argument("--episodes", type=int, default=0)
    parser.add_argument("--min-share", type=float, default=0.02)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args()
    gnp = find_gnp(args.gnp)
    if gnp is None:
        sys.exit("node_visits: no gnp binary found; --gnp PATH names it")
    out = {}
    for run in args.runs:
        best = os.path.join(run, "best.json") if os.path.isdir(run) else run
        shares = visits(gnp, best, args.scenarios.split(","), args.episodes)
        out[run] = shares
        if args.json:
            continue
        shown = sorted(((s, f) for f, s in shares.items() if s >= args.min_share), reverse=True)
        trained = sum(1 for f, s in shares.items() if f.startswith("frl_") and s >= 0.10)
        print(f"{run}: " + ", ".join(f"{f} {100 * s:.0f} %" for s, f in shown)
              + f"  [trained nodes >= 10 %: {trained}]")
    if args.json:
        json.dump(out, sys.stdout, indent=1, sort_keys=True)
        print()


if __name__ == "__main__":
    main()
