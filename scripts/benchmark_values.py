"""Published values of the vendored benchmarks (data/benchmarks/README.md),
shared by scripts/bench-exact.py and scripts/bench-ils.py."""

import os

BENCH = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "data", "benchmarks")


def top_best_known():
    """File name -> best-known total score (as text) of the TOP sets (top_chao/bks_chao_DarioDaF.txt)."""
    bks = {}
    with open(os.path.join(BENCH, "top_chao", "bks_chao_DarioDaF.txt")) as f:
        for line in f:
            parts = line.split()
            if len(parts) == 2:
                bks[parts[0]] = parts[1]
    return bks
