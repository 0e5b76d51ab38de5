#!/usr/bin/env bash
# The default campaign (for now, until `teamtask campaign` lands): generate
# every instance family, solve each instance with every built-in heuristic,
# verify every solution with the independent checker, and print a table.
# Usage: scripts/main-job.sh [OUT_DIR]   (default out/main)
set -euo pipefail
cd "$(dirname "$0")/.."
TEAMTASK=${TEAMTASK:-build/cli/teamtask}
OUT=${1:-out/main}
mkdir -p "$OUT/instances" "$OUT/solutions"
FAMILIES=(uniform clustered tight-windows heterogeneous return tethered)
SEEDS=(1 2 3)
# Every method this build offers except those that need a time limit budget.
mapfile -t METHODS < <("$TEAMTASK" methods | awk '{print $1}')

results="$OUT/results.csv"
tmp="$results.tmp.$$"
echo "instance,family,method,status,objective,runtime_s,verified" >"$tmp"
total=$(( ${#FAMILIES[@]} * ${#SEEDS[@]} * ${#METHODS[@]} ))
done_jobs=0
for family in "${FAMILIES[@]}"; do
  agents=8; tasks=40
  [ "$family" = tethered ] && tasks=$agents
  for seed in "${SEEDS[@]}"; do
    name="$family-a$agents-t$tasks-s$seed"
    inst="$OUT/instances/$name.json"
    "$TEAMTASK" generate --family "$family" --agents $agents --tasks $tasks --seed "$seed" --out "$inst" >/dev/null
    for method in "${METHODS[@]}"; do
      [ "$method" = assignment ] && [ "$family" != tethered ] && continue
      sol="$OUT/solutions/$name.$method.json"
      "$TEAMTASK" solve "$inst" --method "$method" --time-limit 20 --out "$sol" >/dev/null
      verified=yes
      "$TEAMTASK" verify "$inst" "$sol" >/dev/null || verified=NO
      python3 - "$sol" "$name" "$family" "$method" "$verified" >>"$tmp" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"{sys.argv[2]},{sys.argv[3]},{sys.argv[4]},{s['status']},{s['objective']:.6f},"
      f"{s['stats']['runtime_s']:.6f},{sys.argv[5]}")
PY
      done_jobs=$((done_jobs + 1))
      if [ -t 2 ]; then
        printf '\r[%d/%d] %s %s            ' "$done_jobs" "$total" "$name" "$method" >&2
      else
        printf '[%d/%d] %s %s\n' "$done_jobs" "$total" "$name" "$method" >&2
      fi
    done
  done
done
[ -t 2 ] && echo >&2
mv "$tmp" "$results"

# Summary: mean objective, mean runtime and verification per family and method.
python3 - "$results" "$OUT/report.md" <<'PY'
import csv, sys, collections
rows = list(csv.DictReader(open(sys.argv[1])))
groups = collections.OrderedDict()
for r in rows:
    groups.setdefault((r["family"], r["method"]), []).append(r)
lines = ["| family | method | instances | mean objective | mean runtime (ms) | verified |",
         "|---|---|---:|---:|---:|---|"]
for (family, method), rs in groups.items():
    obj = sum(float(r["objective"]) for r in rs) / len(rs)
    t = 1000 * sum(float(r["runtime_s"]) for r in rs) / len(rs)
    ok = sum(r["verified"] == "yes" for r in rs)
    lines.append(f"| {family} | {method} | {len(rs)} | {obj:.2f} | {t:.3f} | {ok}/{len(rs)} |")
text = "# teamtask main job\n\n" + "\n".join(lines) + "\n"
open(sys.argv[2], "w").write(text)
print("\n".join(lines))
bad = [r for r in rows if r["verified"] != "yes"]
if bad:
    print(f"\n{len(bad)} solutions FAILED verification", file=sys.stderr)
    sys.exit(1)
PY
echo
echo "results: $results"
echo "report:  $OUT/report.md"
