"""Compares two run directories byte for byte, less the checkpoints' timing objects.

usage: compare_runs.py RUN_A RUN_B [--final-only]
stats.csv must be equal; the newest checkpoint of each must be of the same generation and equal;
so must every other checkpoint of a generation both hold (with checkpoint.coalesce, the default,
which generations a run writes depends on timing; with --final-only only the newest are
compared). Exit status 1 with a message naming the first difference.
"""
import json
import os
import sys


def stripped(path):
    with open(path) as f:
        doc = json.load(f)
    doc.pop("timing", None)
    return json.dumps(doc, sort_keys=True)


def main():
    a, b = sys.argv[1], sys.argv[2]
    final_only = "--final-only" in sys.argv[3:]
    with open(os.path.join(a, "stats.csv"), "rb") as fa, open(os.path.join(b, "stats.csv"), "rb") as fb:
        if fa.read() != fb.read():
            sys.exit(f"stats.csv differs between {a} and {b}")
    names_a = sorted(n for n in os.listdir(os.path.join(a, "checkpoints")) if n.startswith("gen-") and n.endswith(".json"))
    names_b = sorted(n for n in os.listdir(os.path.join(b, "checkpoints")) if n.startswith("gen-") and n.endswith(".json"))
    if not names_a or not names_b or names_a[-1] != names_b[-1]:
        sys.exit(f"newest checkpoints differ: {names_a[-1:]} vs {names_b[-1:]}")
    common = [names_a[-1]] if final_only else sorted(set(names_a) & set(names_b))
    for name in common:
        if stripped(os.path.join(a, "checkpoints", name)) != stripped(os.path.join(b, "checkpoints", name)):
            sys.exit(f"checkpoint {name} differs between {a} and {b}")


if __name__ == "__main__":
    main()
