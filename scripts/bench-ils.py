#!/usr/bin/env python3
"""Measures `teamtask solve --method ils` on the vendored benchmarks (docs/ils.md "Benchmarks").

Usage: scripts/bench-ils.py [--build DIR] [--time-limit S] [--exact S] > rows.csv

Rows: OPTW m = 1 on the 100-customer Solomon-based files (optw_m1_values.csv),
TOPTW m = 2, 3, 4 on c101, r101, rc101 (no published values are vendored: with
--exact S the row also has exact's incumbent and bound after S seconds), and a
sample of Chao's TOP files with their best-known values (bks_chao_DarioDaF.txt).
Every solution is checked by `teamtask verify`; the script stops at the first failure.
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

from benchmark_values import top_best_known

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(ROOT, "data", "benchmarks")
TOP_SAMPLE = [
    "Set_32_234/p1.2.k.txt", "Set_32_234/p1.3.o.txt", "Set_32_234/p1.4.r.txt",
    "Set_21_234/p2.2.k.txt", "Set_21_234/p2.3.h.txt",
    "Set_33_234/p3.2.t.txt", "Set_33_234/p3.4.p.txt",
    "Set_100_234/p4.2.j.txt", "Set_100_234/p4.3.t.txt", "Set_100_234/p4.4.t.txt",
    "Set_66_234/p5.2.z.txt", "Set_66_234/p5.3.x.txt", "Set_66_234/p5.4.y.txt",
    "Set_64_234/p6.2.n.txt", "Set_64_234/p6.3.n.txt", "Set_64_234/p6.4.n.txt",
    "Set_102_234/p7.2.t.txt", "Set_102_234/p7.3.t.txt", "Set_102_234/p7.4.t.txt",
]


def solve(tt, work, fmt, path, m, method, limit):
    inst = os.path.join(work, "i.json")
    out = os.path.join(work, "s.json")
    cmd = [tt, "import", "--format", fmt, path, "--out", inst]
    if m is not None:
        cmd += ["--vehicles", str(m)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    subprocess.run([tt, "solve", inst, "--method", method, "--time-limit", str(limit), "--out", out],
                   check=True, stdout=subprocess.DEVNULL)
    # Every solution through the independent checker (exit 1: infeasible or a wrong objective).
    subprocess.run([tt, "verify", inst, out], check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--exact", type=float, default=0.0, help="exact's time limit on the TOPTW rows (0: none)")
    ap.add_argument("--only", default="", help="optw, toptw or top (default: all)")
    a = ap.parse_args()
    tt = os.path.join(a.build, "cli", "teamtask")
    w = csv.writer(sys.stdout)
    w.writerow(["set", "instance", "m", "reference", "reference_kind", "ils", "gap_pct", "runtime_s",
                "iterations", "status", "sga", "exact", "exact_bound"])

    def row(set_name, name, m, ref, kind, s, exact=None):
        obj = s["objective"]
        gap = "" if ref in (None, "") or float(ref) == 0 else f"{100.0 * (float(ref) - obj) / float(ref):.2f}"
        stats = s.get("stats", {})
        extra = stats.get("extra", stats)
        w.writerow([set_name, name, m, ref, kind, f"{obj:g}", gap, f"{stats.get('runtime_s', 0):.2f}",
                    int(extra.get("iterations", 0)), s.get("status"), f"{extra.get('start_objective', 0):g}",
                    "" if exact is None else f"{exact['objective']:g}",
                    "" if exact is None or exact.get("bound") is None else f"{exact['bound']:g}"])
        sys.stdout.flush()

    with tempfile.TemporaryDirectory() as work:
        optw = os.path.join(BENCH, "optw_toptw")
        if a.only in ("", "optw"):
            with open(os.path.join(optw, "optw_m1_values.csv")) as f:
                for r in csv.DictReader(f):
                    path = os.path.join(optw, "c_r_rc_100_100", r["instance"] + ".txt")
                    s = solve(tt, work, "toptw", path, 1, "ils", a.time_limit)
                    row("optw", r["instance"], 1, r["value"], r["status"], s)
        if a.only in ("", "toptw"):
            for name in ["c101", "r101", "rc101"]:
                for m in [2, 3, 4]:
                    path = os.path.join(optw, "c_r_rc_100_100", name + ".txt")
                    s = solve(tt, work, "toptw", path, m, "ils", a.time_limit)
                    e = solve(tt, work, "toptw", path, m, "exact", a.exact) if a.exact > 0 else None
                    row("toptw", name, m, "", "", s, e)
        if a.only in ("", "top"):
            bks = top_best_known()
            for rel in TOP_SAMPLE:
                name = os.path.basename(rel)
                s = solve(tt, work, "top", os.path.join(BENCH, "top_chao", rel), None, "ils", a.time_limit)
                row("top", name[:-4], int(name.split(".")[1]), bks.get(name, ""), "best-known", s)


if __name__ == "__main__":
    main()
