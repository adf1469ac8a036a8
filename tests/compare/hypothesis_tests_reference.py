#!/usr/bin/env python3
"""Reference values of compare/hypothesis_tests.hpp computed by SciPy (and NumPy), on fixed data.

    python3 tests/compare/hypothesis_tests_reference.py OUT.json

writes the data and SciPy's results; tests/compare/data/hypothesis_tests_reference.json is its
output, committed for machines without SciPy. hypothesis_tests_test.cpp runs this script when
SciPy is installed and checks the C++ results (and the committed file) against what it writes.
"""
import json
import math
import sys

import numpy as np
import scipy
from scipy import stats

CASES = {
    # Small samples without ties: the exact Mann-Whitney distribution.
    "exact_5_6": ([1.83, 0.50, 1.62, 2.48, 1.68], [0.878, 0.647, 0.598, 2.05, 1.06, 1.29]),
    "exact_separated_3_3": ([10.0, 11.5, 12.25], [1.0, 2.0, 3.5]),
    "exact_2_2": ([0.1, 0.4], [0.2, 0.3]),
    "exact_8_12": ([21.3, 19.8, 25.1, 22.7, 18.4, 24.9, 20.05, 23.3],
                   [17.2, 16.9, 21.1, 15.4, 19.1, 18.8, 14.7, 20.6, 16.2, 17.75, 22.05, 13.9]),
    # Ties: the normal approximation with tie correction even for small samples.
    "ties_small": ([3.0, 4.0, 4.0, 5.0, 7.0], [1.0, 3.0, 3.0, 4.0, 6.0, 6.0]),
    # Ten seeds each (the report's default): the normal approximation.
    "asymptotic_10_10": ([18.01, 17.42, 19.3, 16.84, 18.77, 17.95, 18.22, 17.1, 19.04, 18.5],
                         [17.32, 16.9, 17.88, 16.41, 17.05, 16.66, 18.02, 16.23, 17.51, 16.98]),
    "asymptotic_ties_10_10": ([457.0, 455.0, 461.0, 457.0, 449.0, 452.0, 460.0, 455.0, 458.0,
                               451.0],
                              [454.0, 457.0, 450.0, 448.0, 454.0, 452.0, 446.0, 449.0, 455.0,
                               447.0]),
    "far_apart_10_10": ([0.91, 0.95, 0.93, 0.97, 0.92, 0.96, 0.94, 0.98, 0.90, 0.99],
                        [0.11, 0.15, 0.13, 0.17, 0.12, 0.16, 0.14, 0.18, 0.10, 0.19]),
    "unequal_sizes_12_9": ([2.5, 3.1, 2.9, 3.6, 2.2, 3.3, 2.8, 3.0, 2.4, 3.9, 2.7, 3.2],
                           [3.4, 3.8, 4.1, 3.5, 4.4, 3.9, 4.0, 3.7, 4.6]),
    # One constant sample: t is finite, Welch's df come from the other's variance alone.
    "one_constant": ([5.0, 5.0, 5.0, 5.0], [4.1, 5.3, 6.2, 4.8, 5.9]),
    # Everything equal: t = 0/0 is undefined, U gives p = 1.
    "all_equal": ([2.0, 2.0, 2.0], [2.0, 2.0, 2.0]),
}

HOLM = [
    [0.01, 0.04, 0.03, 0.005],
    [0.2, 0.001, 0.04, 0.04, 0.9, 0.011, 0.5, 0.03],
    [0.6, 0.7, 0.8],
    [0.02, float("nan"), 0.01, 0.5],
]


def number(x):
    x = float(x)
    return None if math.isnan(x) else x


def holm(p):
    finite = [i for i, v in enumerate(p) if not math.isnan(v)]
    finite.sort(key=lambda i: p[i])
    m = len(finite)
    out = [float("nan")] * len(p)
    running = 0.0
    for j, i in enumerate(finite):
        running = max(running, min(1.0, (m - j) * p[i]))
        out[i] = running
    return out


def main():
    cases = []
    for name, (x, y) in CASES.items():
        with np.errstate(all="ignore"):
            t = stats.ttest_ind(x, y, equal_var=False)
            u = stats.mannwhitneyu(x, y)
        diff = np.sign(np.subtract.outer(np.array(x), np.array(y)))
        cases.append({
            "name": name, "x": x, "y": y,
            "welch_t": number(t.statistic), "welch_p": number(t.pvalue),
            "u1": number(u.statistic), "u_p": number(u.pvalue),
            "cliffs_delta": float(diff.sum() / diff.size),
        })
    holm_cases = [{"p": [number(v) for v in p], "adjusted": [number(v) for v in holm(p)]}
                  for p in HOLM]
    out = {"scipy": scipy.__version__, "cases": cases, "holm": holm_cases}
    with open(sys.argv[1], "w") as f:
        json.dump(out, f, indent=1)
        f.write("\n")


if __name__ == "__main__":
    main()
