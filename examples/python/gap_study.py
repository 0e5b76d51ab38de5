#!/usr/bin/env python3
"""Optimality gaps of SGA, CBBA and CNP against the exact optimum on 20
generated instances (docs/python.md, "Example: a gap study").

    python3 examples/python/gap_study.py [--out DIR] [--instances 20] [--agents 4] [--tasks 12]

Prints a pandas table per method (mean and worst gap, instances solved to
the optimum, mean runtime) and writes DIR/gaps.png (box plot of the gaps)
and DIR/gaps.csv (one row per instance and method). Every solution is
checked by the independent checker; an unverified one stops the study.
gap = (optimum - objective) / optimum, over the instances whose optimum is
proved (exact with status "optimal") and positive.
"""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

import teamtask  # noqa: E402

METHODS = ["sga", "cbba", "cnp", "exact"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="gap-study", help="output folder (default: gap-study)")
    parser.add_argument("--instances", type=int, default=20)
    parser.add_argument("--family", default="uniform")
    parser.add_argument("--agents", type=int, default=4)
    parser.add_argument("--tasks", type=int, default=12)
    parser.add_argument("--max-bundle", type=int, default=3)
    parser.add_argument("--time-limit", type=float, default=60.0, help="exact's limit per instance (s)")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)

    rows = []
    for seed in range(1, args.instances + 1):
        problem = teamtask.generate(family=args.family, agents=args.agents, tasks=args.tasks, seed=seed,
                                    max_bundle=args.max_bundle)
        for method in METHODS:
            options = {"time_limit": args.time_limit} if method == "exact" else {}
            solution = teamtask.solve(problem, method=method, **options)
            report = teamtask.verify(problem, solution)
            if not report.ok:
                sys.exit(f"{problem.name} {method}: not verified: {report.violations[0]['message']}")
            rows.append({"instance": problem.name, "seed": seed, "method": method,
                         "status": solution.status, "objective": solution.objective,
                         "runtime_s": solution.stats["runtime_s"]})
    df = pd.DataFrame(rows)

    exact = df[df.method == "exact"].set_index("instance")
    optimum = exact.objective.where((exact.status == "optimal") & (exact.objective > 0))
    df["optimum"] = df.instance.map(optimum)
    df["gap"] = (df.optimum - df.objective) / df.optimum
    df.to_csv(os.path.join(args.out, "gaps.csv"), index=False)

    table = (df.dropna(subset=["gap"]).groupby("method", sort=False)
             .agg(instances=("gap", "size"), mean_gap=("gap", "mean"), worst_gap=("gap", "max"),
                  at_optimum=("gap", lambda g: int((g.abs() <= 1e-6).sum())),
                  mean_runtime_s=("runtime_s", "mean"))
             .reindex(METHODS))
    print(f"{args.instances} instances {args.family} a{args.agents} t{args.tasks} L{args.max_bundle}; "
          f"{int(optimum.notna().sum())} proved optima")
    with pd.option_context("display.float_format", "{:.4f}".format):
        print(table.to_string())

    heuristics = [m for m in METHODS if m != "exact"]
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.boxplot([df[df.method == m].gap.dropna() for m in heuristics], labels=heuristics)
    ax.set_ylabel("gap to the optimum")
    ax.set_title(f"{args.family} a{args.agents} t{args.tasks}: {args.instances} instances")
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    png = os.path.join(args.out, "gaps.png")
    fig.savefig(png, dpi=100)
    print(f"plot: {png}")


if __name__ == "__main__":
    main()
