#!/usr/bin/env python3
"""Runs `teamtask solve --method exact` over the vendored benchmark sets (docs/exact.md "Benchmarks").

Usage: scripts/bench-exact.py --sets optw50,optw200,pr [--m 1] [--time-limit 60] [--ils 10]
                              [--out rows.csv] [--build DIR]

Sets (data/benchmarks/, format and distance conventions in its README.md):
  optw100  Solomon-based c1/r1/rc1, 100 customers (reference: optw_m1_values.csv, m = 1 only)
  optw50   the same with 50 customers
  optw200  the c2/r2/rc2 series (long horizons)
  pr       Cordeau-based pr01-pr20
  top      Chao, Golden & Wasil, every file (m = the file's number of paths; reference: the
           best-known values of bks_chao_DarioDaF.txt); --only-top SET_DIR[,SET_DIR] restricts it
For the TOPTW sets every m of --m is run (e.g. --m 2,3,4).

Every solution (exact's and, with --ils S, that of `--method ils --time-limit S`) goes through
`teamtask verify`; the script stops at the first failure. Rows are appended to --out as they finish,
so an interrupted run continues where it stopped (rows already in the file are skipped; a torn last
line is dropped). One row per (set, instance, m): exact's status, objective, bound, the gap to the
bound, its runtime, and ILS's objective and gap to exact's bound.
"""

import argparse
import csv
import json
import os
import subprocess
import sys
import tempfile

from benchmark_values import top_best_known
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BENCH = os.path.join(ROOT, "data", "benchmarks")
OPTW = os.path.join(BENCH, "optw_toptw")
TOPTW_DIRS = {
    "optw100": ["c_r_rc_100_100"],
    "optw50": ["c_r_rc_100_50"],
    "optw200": ["c_r_rc_200_100"],
    "pr": ["pr01_10", "pr11_20"],
}
FIELDS = ["set", "instance", "m", "reference", "reference_kind", "status", "objective", "bound",
          "gap_to_bound_pct", "runtime_s", "bp_nodes", "ils", "ils_gap_to_bound_pct", "load_average"]


def instances(sets, ms, only_top):
    """(set, name, file, format, m or None, reference, reference kind) in a fixed order."""
    published = {}
    with open(os.path.join(OPTW, "optw_m1_values.csv")) as f:
        for r in csv.DictReader(f):
            published[r["instance"]] = (r["value"], r["status"])
    for s in sets:
        if s in TOPTW_DIRS:
            for d in TOPTW_DIRS[s]:
                for fname in sorted(os.listdir(os.path.join(OPTW, d))):
                    if not fname.endswith(".txt"):
                        continue
                    name = fname[:-4]
                    for m in ms:
                        ref, kind = published.get(name, ("", "")) if s == "optw100" and m == 1 else ("", "")
                        yield s, name, os.path.join(OPTW, d, fname), "toptw", m, ref, kind
        elif s == "top":
            bks = top_best_known()
            dirs = only_top or sorted(d for d in os.listdir(os.path.join(BENCH, "top_chao")) if d.startswith("Set_"))
            for d in dirs:
                for fname in sorted(os.listdir(os.path.join(BENCH, "top_chao", d))):
                    if fname.endswith(".txt"):
                        yield ("top", fname[:-4], os.path.join(BENCH, "top_chao", d, fname), "top",
                               int(fname.split(".")[1]), bks.get(fname, ""), "best-known")
        else:
            sys.exit(f"bench-exact: unknown set '{s}' (expected optw100, optw50, optw200, pr or top)")


def solve(tt, work, inst, method, limit, threads):
    out = os.path.join(work, method + ".json")
    cmd = [tt, "solve", inst, "--method", method, "--time-limit", str(limit), "--out", out]
    if method == "exact":
        cmd += ["--threads", str(threads)]
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    # The independent checker (exit 1: infeasible or a wrong objective).
    subprocess.run([tt, "verify", inst, out], check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return json.load(f)


def done_rows(path):
    """Keys of the complete rows already in the file (a torn last line is dropped)."""
    if not os.path.exists(path):
        return set()
    with open(path) as f:
        text = f.read()
    lines = text.split("\n")
    if not text.endswith("\n"):
        lines = lines[:-1]
    keep = [l for l in lines if l]
    with open(path + ".tmp", "w") as f:
        f.write("".join(l + "\n" for l in keep))
    os.replace(path + ".tmp", path)
    return {(r["set"], r["instance"], r["m"]) for r in csv.DictReader(keep)} if keep else set()


def gap(bound, value):
    return "" if bound is None or bound == 0 else f"{100.0 * (bound - value) / abs(bound):.2f}"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--sets", default="optw50,optw200,pr")
    ap.add_argument("--m", default="1", help="comma-separated team sizes for the TOPTW sets")
    ap.add_argument("--only-top", default="", help="comma-separated Set_* directories of the top set")
    ap.add_argument("--time-limit", type=float, default=60.0)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--ils", type=float, default=0.0, help="also run ils with this time limit (0: no)")
    ap.add_argument("--out", default="bench-exact.csv")
    a = ap.parse_args()
    tt = os.path.join(a.build, "cli", "teamtask")
    ms = [int(x) for x in a.m.split(",")]
    done = done_rows(a.out)
    todo = [r for r in instances(a.sets.split(","), ms, [d for d in a.only_top.split(",") if d])
            if (r[0], r[1], str(r[4])) not in done]
    new_file = not os.path.exists(a.out) or os.path.getsize(a.out) == 0
    with open(a.out, "a", newline="") as f, tempfile.TemporaryDirectory() as work:
        w = csv.writer(f)
        if new_file:
            w.writerow(FIELDS)
        for k, (set_name, name, path, fmt, m, ref, kind) in enumerate(todo):
            inst = os.path.join(work, "i.json")
            cmd = [tt, "import", "--format", fmt, path, "--out", inst]
            if fmt == "toptw":
                cmd += ["--vehicles", str(m)]
            subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
            load = os.getloadavg()[0]
            t0 = time.time()
            e = solve(tt, work, inst, "exact", a.time_limit, a.threads)
            stats = e.get("stats", {})
            bound = e.get("bound")
            ils = solve(tt, work, inst, "ils", a.ils, 1)["objective"] if a.ils > 0 else None
            w.writerow([set_name, name, m, ref, kind, e["status"], f"{e['objective']:g}",
                        "" if bound is None else f"{bound:.6g}", gap(bound, e["objective"]),
                        f"{stats.get('runtime_s', 0.0):.2f}", int(stats.get("bp_nodes", 0)),
                        "" if ils is None else f"{ils:g}", "" if ils is None else gap(bound, ils), f"{load:.1f}"])
            f.flush()
            print(f"[{k + 1}/{len(todo)}] {set_name} {name} m={m}: {e['status']} {e['objective']:g}"
                  f" bound {bound} ({time.time() - t0:.0f} s)", file=sys.stderr, flush=True)


if __name__ == "__main__":
    main()
