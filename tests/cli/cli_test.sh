#!/usr/bin/env bash
# cli_test.sh SCENARIO [ARGS...]: one end-to-end scenario of the teamtask CLI.
# Environment: TEAMTASK (the executable), TEST_DATA, BENCHMARKS, MPIEXEC,
# TEAMTASK_SOURCE (the source tree).
set -uo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# expect STATUS CMD...: runs CMD, captures output in $work/out, checks the status.
expect() {
  local want=$1; shift
  "$@" >"$work/out" 2>&1
  local got=$?
  [ "$got" -eq "$want" ] || { cat "$work/out" >&2; fail "'$*' exited $got, expected $want"; }
}

# The reduced missions campaign of campaign_missions_report and campaign_missions_mpi.
missions_config() {
  cat >"$1" <<'EOF2'
{"format": "teamtask-campaign/1", "name": "m",
 "missions": [{"family": ["pop-up", "partitioned"], "agents": 4, "tasks": 8, "seeds": [1, 2], "bound_time_limit": 10},
              {"family": "tethered", "agents": 4, "seeds": [1]}]}
EOF2
}

scenario=$1; shift
case "$scenario" in
  help_exits_0)
    expect 0 "$TEAMTASK" --help
    for cmd in generate import solve verify; do
      expect 0 "$TEAMTASK" "$cmd" --help
      grep -q -- "--" "$work/out" || fail "$cmd --help lists no option"
    done ;;
  usage_error_exits_2)
    expect 2 "$TEAMTASK"
    expect 2 "$TEAMTASK" solve
    expect 2 "$TEAMTASK" generate --agents x --tasks 3 --out "$work/a.json"
    expect 2 "$TEAMTASK" frobnicate ;;
  unknown_method_exits_2)
    "$TEAMTASK" generate --family uniform --agents 2 --tasks 4 --out "$work/i.json" >/dev/null
    expect 2 "$TEAMTASK" solve "$work/i.json" --method nonsense --out "$work/s.json"
    grep -q "sga" "$work/out" || fail "message does not list the available methods"
    [ ! -e "$work/s.json" ] || fail "output written despite the error" ;;
  generate_is_deterministic)
    for f in uniform clustered tight-windows heterogeneous return tethered; do
      "$TEAMTASK" generate --family "$f" --agents 5 --tasks 5 --seed 42 --network tree --out "$work/a.json" >/dev/null || fail "generate $f"
      "$TEAMTASK" generate --family "$f" --agents 5 --tasks 5 --seed 42 --network tree --out "$work/b.json" >/dev/null || fail "generate $f"
      cmp -s "$work/a.json" "$work/b.json" || fail "$f: two runs differ"
      "$TEAMTASK" generate --family "$f" --agents 5 --tasks 5 --seed 43 --network tree --out "$work/c.json" >/dev/null || fail "generate $f"
      ! cmp -s "$work/a.json" "$work/c.json" || fail "$f: seeds 42 and 43 give the same file"
    done ;;
  every_family_solves_and_verifies)
    for f in uniform clustered tight-windows heterogeneous return tethered; do
      for fuel in constant path; do
        tasks=25; [ "$f" = tethered ] && tasks=6
        "$TEAMTASK" generate --family "$f" --agents 6 --tasks $tasks --seed 3 --fuel-model $fuel --out "$work/i.json" >/dev/null || fail "generate $f"
        expect 0 "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/s.json"
        expect 0 "$TEAMTASK" verify "$work/i.json" "$work/s.json"
        grep -q "^OK" "$work/out" || fail "verify printed no OK line"
      done
    done ;;
  timing_audit)
    # General score functions: eq. 2.2 insertions pass verify --timing; t = lo on revisit
    # tasks is caught; --retime never lowers the objective; bad --score is 2.
    expect 2 "$TEAMTASK" generate --agents 3 --tasks 9 --score cubic --out "$work/x.json"
    grep -q -- "--score" "$work/out" || fail "bad --score not named"
    [ ! -e "$work/x.json" ] || fail "output written despite the error"
    "$TEAMTASK" generate --family uniform --agents 5 --tasks 30 --seed 2 --score revisit-gaussian --out "$work/i.json" >/dev/null || fail generate
    grep -q '"kind": "revisit"' "$work/i.json" || fail "no revisit scores written"
    for m in sga cbba cnp; do
      expect 0 "$TEAMTASK" solve "$work/i.json" --method $m --record-insertions --out "$work/$m.json"
      expect 0 "$TEAMTASK" verify --timing "$work/i.json" "$work/$m.json"
      grep -q "insertions re-solved" "$work/out" || fail "$m: no insertion audit line"
      grep -q "paths re-timed" "$work/out" || fail "$m: no path audit line"
    done
    expect 0 "$TEAMTASK" solve "$work/i.json" --method sga --timing earliest --record-insertions --out "$work/e.json"
    expect 1 "$TEAMTASK" verify --timing "$work/i.json" "$work/e.json"
    grep -q "insertion_shortfall" "$work/out" || fail "earliest timing not reported short"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method sga --retime --out "$work/r.json"
    expect 0 "$TEAMTASK" verify "$work/i.json" "$work/r.json"
    python3 - "$work/sga.json" "$work/r.json" <<'PY' || fail "--retime lowered the objective"
import json, sys
a, b = (json.load(open(f))["objective"] for f in sys.argv[1:3])
sys.exit(0 if b >= a - 1e-9 * max(1, abs(a)) else 1)
PY
    expect 2 "$TEAMTASK" solve "$work/i.json" --method sga --timing late --out "$work/y.json" ;;
  tampered_objective_fails_verify)
    "$TEAMTASK" generate --family uniform --agents 4 --tasks 20 --seed 5 --out "$work/i.json" >/dev/null
    "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/s.json" >/dev/null
    sed -E 's/"objective": ([-0-9.e+]+)/"objective": 1e9/' "$work/s.json" >"$work/t.json"
    expect 1 "$TEAMTASK" verify "$work/i.json" "$work/t.json"
    grep -q "objective" "$work/out" || fail "violation not named" ;;
  missing_agent_fails_verify)
    "$TEAMTASK" generate --family uniform --agents 3 --tasks 10 --seed 5 --out "$work/i.json" >/dev/null
    "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/s.json" >/dev/null
    python3 - "$work/s.json" "$work/t.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["agents"] = s["agents"][1:]
json.dump(s, open(sys.argv[2], "w"))
PY
    expect 1 "$TEAMTASK" verify "$work/i.json" "$work/t.json"
    grep -qi "agent" "$work/out" || fail "violation not named" ;;
  import_c101)
    expect 0 "$TEAMTASK" import --format toptw "$BENCHMARKS/optw_toptw/c_r_rc_100_100/c101.txt" --vehicles 1 --out "$work/c101.json"
    python3 - "$work/c101.json" <<'PY' || fail "c101 import content"
import json, sys
d = json.load(open(sys.argv[1]))
assert len(d["tasks"]) == 100, len(d["tasks"])
assert len(d["agents"]) == 1 and d["agents"][0]["return_by"] == 1236, d["agents"][0]
assert d["distance"] == {"round": "floor", "decimals": 1}, d.get("distance")
PY
    expect 0 "$TEAMTASK" solve "$work/c101.json" --method sga --out "$work/s.json"
    expect 0 "$TEAMTASK" verify "$work/c101.json" "$work/s.json" ;;
  optw_listed_incumbent_beaten)
    # r108's listed value (optw_m1_values.csv) is an unproved incumbent, 294;
    # exact found this route of 308 (docs/exact.md "Benchmarks"), which the
    # checker must accept on the imported instance.
    expect 0 "$TEAMTASK" import --format toptw "$BENCHMARKS/optw_toptw/c_r_rc_100_100/r108.txt" --vehicles 1 --out "$work/r108.json"
    grep -qx 'r108,1,294,incumbent_not_proven,' "$BENCHMARKS/optw_toptw/optw_m1_values.csv" || fail "r108's listed value changed"
    cat >"$work/r108.sol.json" <<'EOF2'
{"format": "teamtask-solution/1", "instance": "r108", "method": "exact", "status": "feasible", "objective": 308,
 "agents": [{"id": 0, "path": [89, 5, 16, 86, 44, 85, 93, 59, 95, 94, 13, 58, 28],
             "times": [9, 31, 52.1, 68.4, 86.4, 105.8, 118.6, 131.6, 145.6, 158.7, 173.1, 189.1, 211.1]}]}
EOF2
    expect 0 "$TEAMTASK" verify "$work/r108.json" "$work/r108.sol.json"
    grep -q "objective 308" "$work/out" || fail "r108's route does not score 308" ;;
  import_top)
    expect 0 "$TEAMTASK" import --format top "$BENCHMARKS/top_chao/Set_21_234/p2.2.a.txt" --vehicles 2 --out "$work/top.json"
    expect 0 "$TEAMTASK" solve "$work/top.json" --method sga --out "$work/s.json"
    expect 0 "$TEAMTASK" verify "$work/top.json" "$work/s.json"
    # Without --vehicles a TOP file gives the number of paths it states (m 2),
    # the same instance as --vehicles 2.
    expect 0 "$TEAMTASK" import --format top "$BENCHMARKS/top_chao/Set_21_234/p2.2.a.txt" --out "$work/top-default.json"
    cmp -s "$work/top.json" "$work/top-default.json" || fail "TOP default is not the file's number of paths"
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert len(d["agents"]) == 2, len(d["agents"])' "$work/top-default.json" || fail "TOP default agents"
    expect 2 "$TEAMTASK" import --format top "$BENCHMARKS/top_chao/Set_21_234/p2.2.a.txt" --vehicles 0 --out "$work/x.json"
    expect 2 "$TEAMTASK" import --format toptw "$work/missing.txt" --out "$work/x.json"
    [ ! -e "$work/x.json" ] || fail "output written for a missing input" ;;
  networks_generate)
    for n in full line ring star tree range:3000; do
      expect 0 "$TEAMTASK" generate --agents 6 --tasks 10 --network "$n" --out "$work/n.json"
    done
    expect 2 "$TEAMTASK" generate --agents 6 --tasks 10 --network range --out "$work/n2.json"
    expect 2 "$TEAMTASK" generate --agents 6 --tasks 10 --network mesh --out "$work/n2.json"
    [ ! -e "$work/n2.json" ] || fail "output written for a bad network" ;;
  count_writes_folder)
    expect 0 "$TEAMTASK" generate --family clustered --agents 3 --tasks 8 --seed 10 --count 4 --out "$work/set"
    [ "$(ls "$work/set" | wc -l)" -eq 4 ] || fail "expected 4 files"
    [ -e "$work/set/clustered-a3-t8-s13.json" ] || fail "seed naming" ;;
  campaign_writes_results)
    expect 0 "$TEAMTASK" campaign "$TEST_DATA/campaign/tiny.json" --out "$work/c" --quiet
    rows=$(($(wc -l <"$work/c/results.csv") - 1))
    [ "$rows" -eq 9 ] || fail "expected 9 result rows, got $rows"
    [ "$(ls "$work/c/solutions" | wc -l)" -eq 9 ] || fail "expected 9 solution files"
    for s in "$work"/c/solutions/*.json; do
      inst="$work/c/instances/$(basename "$s" | sed 's/\.sga\.json$//').json"
      expect 0 "$TEAMTASK" verify "$inst" "$s"
    done
    awk -F, 'NR > 1 && $22 != "yes" { exit 1 }' "$work/c/results.csv" || fail "unverified row"
    # A rerun skips every finished job and rewrites the same rows.
    cut -d, -f18 --complement "$work/c/results.csv" >"$work/first.csv"
    "$TEAMTASK" campaign "$TEST_DATA/campaign/tiny.json" --out "$work/c" >"$work/out" 2>&1 || fail "rerun"
    grep -q "9 already done, 0 to run" "$work/out" || { cat "$work/out"; fail "rerun did not skip"; }
    cut -d, -f18 --complement "$work/c/results.csv" | cmp -s - "$work/first.csv" || fail "rerun changed results" ;;
  external_solve_verifies)
    # --method external runs the user's program; its solution passes verify.
    greedy="python3 $TEAMTASK_SOURCE/examples/external/random_greedy.py {instance} {out} {seed}"
    mkdir "$work/a dir"
    "$TEAMTASK" generate --family return --agents 4 --tasks 15 --seed 5 --fuel-model path --out "$work/a dir/i.json" >/dev/null || fail generate
    expect 0 "$TEAMTASK" solve "$work/a dir/i.json" --method external --command "$greedy" --seed 3 --out "$work/s.json"
    grep -q "method=external  status=converged" "$work/out" || fail "no summary line"
    expect 0 "$TEAMTASK" verify "$work/a dir/i.json" "$work/s.json"
    grep -q "^OK" "$work/out" || fail "verify printed no OK line"
    grep -q '"command": "python3' "$work/s.json" || fail "the command is not recorded"
    # The seed reaches the program: another seed, another random order.
    expect 0 "$TEAMTASK" solve "$work/a dir/i.json" --method external --command "$greedy" --seed 4 --out "$work/t.json"
    expect 0 "$TEAMTASK" verify "$work/a dir/i.json" "$work/t.json"
    ! cmp -s <(grep -v runtime_s "$work/s.json") <(grep -v runtime_s "$work/t.json") || fail "seeds 3 and 4 gave the same plan"
    # A failing program: exit 1 naming the command and the reason; nothing written.
    expect 1 "$TEAMTASK" solve "$work/a dir/i.json" --method external --command "echo no plan >&2; exit 3 # {instance} {out}" --out "$work/x.json"
    grep -q "external command 'echo no plan >&2; exit 3 # {instance} {out}': exited with status 3; its stderr ends: no plan" "$work/out" || fail "reason not given"
    [ ! -e "$work/x.json" ] || fail "output written despite the failure"
    expect 1 "$TEAMTASK" solve "$work/a dir/i.json" --method external --time-limit 0.2 --grace 0.2 --command "sleep 20 # {instance} {out}"
    grep -q "killed after the time limit of 0.2 s + grace 0.2 s" "$work/out" || fail "timeout not named"
    # Bad options are usage errors (exit 2).
    expect 2 "$TEAMTASK" solve "$work/a dir/i.json" --method external
    grep -q -- "--command" "$work/out" || fail "missing --command not named"
    expect 2 "$TEAMTASK" solve "$work/a dir/i.json" --method external --command "prog {instance}"
    grep -q "{out}" "$work/out" || fail "missing {out} not named"
    expect 2 "$TEAMTASK" solve "$work/a dir/i.json" --method external --command "$greedy" --grace -1
    grep -q -- "--grace" "$work/out" || fail "bad --grace not named" ;;
  campaign_external_mixed)
    # Built-in and external methods in one campaign: verified rows for the good
    # ones, an error row with the reason for the crashing and the sleeping
    # program, and the campaign goes on (exit 1: some jobs failed).
    cat >"$work/giveup.py" <<'PY'
import json, sys
inst = json.load(open(sys.argv[1]))
json.dump({"format": "teamtask-solution/1", "instance": inst["name"], "method": "giveup",
           "objective": 0, "status": "infeasible",
           "agents": [{"id": a["id"], "path": [], "times": []} for a in inst["agents"]]},
          open(sys.argv[2], "w"))
PY
    cat >"$work/mixed.json" <<JSON
{"format": "teamtask-campaign/1", "name": "mixed",
 "instances": [{"family": "uniform", "agents": 3, "tasks": 8, "seeds": [1, 2]}],
 "methods": [
   {"method": "sga"},
   {"method": "cbba"},
   {"method": "external", "name": "random-greedy",
    "options": {"command": "python3 $TEAMTASK_SOURCE/examples/external/random_greedy.py {instance} {out} {seed}"}},
   {"method": "external", "name": "crasher",
    "options": {"command": "echo 'segfault, sorry' >&2; exit 7 # {instance} {out}"}},
   {"method": "external", "name": "sleeper",
    "options": {"command": "sleep 30 # {instance} {out}", "time-limit": 0.3, "grace": 0.2}},
   {"method": "external", "name": "giveup", "options": {"command": "python3 $work/giveup.py {instance} {out}"}}
 ]}
JSON
    expect 1 "$TEAMTASK" campaign "$work/mixed.json" --out "$work/c" --jobs 2
    grep -q "4 job(s) failed" "$work/out" || fail "failed jobs not counted"
    grep -q "crasher: failed (status error): external command" "$work/out" || fail "failure not listed"
    python3 - "$work/c/results.csv" <<'PY' || fail "results.csv rows"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 12, len(rows)
by = {}
for r in rows:
    by.setdefault(r["method"], []).append(r)
assert sorted(by) == ["cbba", "crasher", "giveup", "random-greedy", "sga", "sleeper"], sorted(by)
for r in by["giveup"]:  # the program says infeasible: its (empty) plan is still checked
    assert r["status"] == "infeasible" and r["verified"] == "yes" and r["objective"] == "0", r
for m in ("sga", "cbba", "random-greedy"):
    for r in by[m]:
        assert r["verified"] == "yes" and r["status"] == "converged" and r["reason"] == "", r
        assert float(r["objective"]) > 0, r
for r in by["random-greedy"]:
    assert r["options"] == "", r  # a named entry: its options are in the solution and campaign.json
for r in by["crasher"]:
    assert r["status"] == "error" and r["verified"] == "no" and r["objective"] == "" and r["gap"] == "", r
    assert "exited with status 7; its stderr ends: segfault; sorry" in r["reason"], r["reason"]
for r in by["sleeper"]:
    assert r["status"] == "error" and "killed after the time limit of 0.3 s + grace 0.2 s" in r["reason"], r
    assert 0.5 <= float(r["runtime_s"]) < 1.5 + 0.5, r["runtime_s"]
PY
    [ "$(ls "$work"/c/solutions/*.random_greedy.json | wc -l)" -eq 2 ] || fail "random-greedy's solution files"
    for s in "$work"/c/solutions/*.random_greedy.json; do
      inst="$work/c/instances/$(basename "$s" .random_greedy.json).json"
      expect 0 "$TEAMTASK" verify "$inst" "$s"
      grep -q '"method": "random-greedy"' "$s" || fail "the label is not the solution's method"
    done
    [ "$(ls "$work/c/solutions" | wc -l)" -eq 8 ] || fail "expected 8 solution files (none for failed jobs)"
    expect 0 "$TEAMTASK" report "$work/c" --quiet
    # A rerun keeps the finished jobs and runs the failed ones again.
    expect 1 "$TEAMTASK" campaign "$work/mixed.json" --out "$work/c"
    grep -q "8 already done, 4 to run" "$work/out" || fail "rerun did not retry the failed jobs"
    # Method labels: safe characters, one per entry.
    sed 's/"name": "crasher"/"name": "random-greedy"/' "$work/mixed.json" >"$work/dup.json"
    expect 2 "$TEAMTASK" campaign "$work/dup.json" --out "$work/d"
    grep -q "methods\[3\].name: expected a label no other method has" "$work/out" || fail "duplicate label"
    sed 's/"name": "crasher"/"name": "a b"/' "$work/mixed.json" >"$work/bad.json"
    expect 2 "$TEAMTASK" campaign "$work/bad.json" --out "$work/d"
    grep -q "methods\[3\].name: expected a label" "$work/out" || fail "bad label"
    sed 's/"name": "crasher"/"name": "random_greedy"/' "$work/mixed.json" >"$work/clash.json"
    expect 2 "$TEAMTASK" campaign "$work/clash.json" --out "$work/d"
    grep -q "methods\[3\]: its solution files would have the names of methods\[2\]" "$work/out" || fail "file name clash"
    printf '%s\n' '{"format": "teamtask-campaign/1", "instances": [{"family": "uniform", "agents": 2, "tasks": 3, "seeds": 1}], "methods": [{"method": "external"}]}' >"$work/nocmd.json"
    expect 2 "$TEAMTASK" campaign "$work/nocmd.json" --out "$work/d"
    grep -q "methods\[0\].options.command" "$work/out" || fail "missing command not named" ;;
  campaign_survives_kill)
    config="$TEST_DATA/campaign/interrupt.json"
    "$TEAMTASK" campaign "$config" --out "$work/full" --quiet || fail "uninterrupted run"
    "$TEAMTASK" campaign "$config" --out "$work/cut" --quiet &
    pid=$!
    for _ in $(seq 1 500); do
      [ "$(ls "$work/cut/solutions" 2>/dev/null | wc -l)" -ge 4 ] && break
      sleep 0.01
    done
    kill -9 $pid 2>/dev/null; wait $pid 2>/dev/null
    done_before=$(ls "$work/cut/solutions" | grep -vc '\.tmp\.' || true)
    echo "killed with $done_before of 24 solutions on disk"
    # Whatever is on disk is whole: results.csv parses row by row.
    awk -F, 'NR == 1 { n = NF } NR > 1 && NF != n { exit 1 }' "$work/cut/results.csv" || fail "corrupt row after kill"
    "$TEAMTASK" campaign "$config" --out "$work/cut" --quiet || fail "resumed run"
    cut -d, -f18 --complement "$work/full/results.csv" >"$work/a.csv"
    cut -d, -f18 --complement "$work/cut/results.csv" >"$work/b.csv"
    cmp -s "$work/a.csv" "$work/b.csv" || { diff "$work/a.csv" "$work/b.csv" | head; fail "resumed results differ"; } ;;
  campaign_jobs_equal_single)
    # docs/exact.md "Work limits": the smoke preset's results, exact and
    # lp-bound included, are the same with --jobs 1 and with --jobs 2 under
    # extra load, apart from the runtime column.
    expect 0 "$TEAMTASK" campaign --preset smoke --out "$work/one" --quiet
    ( end=$((SECONDS + 60)); while [ $SECONDS -lt $end ]; do :; done ) &
    hog=$!
    expect 0 "$TEAMTASK" campaign --preset smoke --out "$work/two" --jobs 2 --quiet
    kill $hog 2>/dev/null; wait $hog 2>/dev/null || true
    col=$(head -1 "$work/one/results.csv" | tr ',' '\n' | grep -n '^runtime_s$' | cut -d: -f1)
    [ -n "$col" ] || fail "no runtime_s column"
    cut -d, -f"$col" --complement "$work/one/results.csv" >"$work/a.csv"
    cut -d, -f"$col" --complement "$work/two/results.csv" >"$work/b.csv"
    cmp -s "$work/a.csv" "$work/b.csv" || { diff "$work/a.csv" "$work/b.csv" | head; fail "--jobs 2 results differ"; }
    grep -q ",exact," "$work/a.csv" || fail "no exact rows" ;;
  campaign_mpi_equals_single)
    # The smoke preset (every method) on 2 MPI ranks equals the 1-process run.
    [ -n "${MPIEXEC:-}" ] || { echo "no MPI in this build"; exit 0; }
    expect 0 "$TEAMTASK" campaign --preset smoke --out "$work/one" --quiet
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
      expect 0 "$MPIEXEC" --oversubscribe -np 2 "$TEAMTASK" campaign --preset smoke --out "$work/two" --quiet
    cut -d, -f18 --complement "$work/one/results.csv" >"$work/a.csv"
    cut -d, -f18 --complement "$work/two/results.csv" >"$work/b.csv"
    cmp -s "$work/a.csv" "$work/b.csv" || { diff "$work/a.csv" "$work/b.csv" | head; fail "2-rank results differ"; }
    rows=$(($(wc -l <"$work/a.csv") - 1))
    [ "$rows" -ge 30 ] || fail "smoke campaign has only $rows rows"
    [ "$(ls "$work/two/solutions" | wc -l)" -eq "$rows" ] || fail "2-rank run wrote $(ls "$work/two/solutions" | wc -l) solutions for $rows rows"
    awk -F, 'NR > 1 && $22 != "yes" { exit 1 }' "$work/two/results.csv" || fail "unverified row" ;;
  campaign_unverified_exits_1)
    # A tampered solution is an unverified row: no gap, in no statistic, exit 1 naming it.
    config="$TEST_DATA/campaign/tiny.json"
    expect 0 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet
    victim=$(ls "$work/c/solutions" | head -1)
    sed -i -E 's/"objective": ([-0-9.e+]+)/"objective": 1e9/' "$work/c/solutions/$victim"
    expect 1 "$TEAMTASK" campaign "$config" --out "$work/c"
    grep -q "unverified: ${victim%%.*}: sga" "$work/out" || fail "unverified row not listed"
    grep -q "not verified: objective" "$work/out" || fail "the checker's reason not given"
    grep -Eq "^sga +9 .* 8/9 +1$" "$work/out" || fail "summary does not leave the row out"
    awk -F, -v inst="${victim%%.*}" '$1 == inst && ($17 != "" || $22 != "no") { exit 1 }' \
      "$work/c/results.csv" || fail "the unverified row has a gap or says verified" ;;
  campaign_resume_finished_never_hangs)
    # Resuming a finished campaign starts no worker and returns at once. A
    # worker started with nothing to do once raced the result loop's count
    # of started workers and hung it, about once in 200 runs on a busy
    # machine; two busy loops and 100 resumes give it a chance to show.
    config="$TEST_DATA/campaign/contradiction.json"
    expect 0 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet
    for b in 1 2; do (end=$((SECONDS + 30)); while [ $SECONDS -lt $end ]; do :; done) & done
    busy=$(jobs -p)
    hung=0
    for i in $(seq 1 100); do
      timeout 5 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet >/dev/null 2>&1
      [ $? -eq 124 ] && hung=$((hung + 1))
    done
    kill $busy 2>/dev/null; wait 2>/dev/null
    [ "$hung" -eq 0 ] || fail "$hung of 100 resumes of a finished campaign hung" ;;
  campaign_above_optimum_exits_1)
    # A verified objective above a proved optimum is an error naming both numbers.
    config="$TEST_DATA/campaign/contradiction.json"
    expect 0 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet
    sga="$work/c/solutions/uniform-a3-t8-s1-L3-constant-full.sga.json"
    sed -i 's/"status": "converged"/"status": "optimal"/' "$sga"  # a false optimum
    expect 1 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet
    grep -q "above_optimum: uniform-a3-t8-s1-L3-constant-full: cnp" "$work/out" || fail "not listed"
    grep -q "exceeds the optimum 226.8921609509207 proved by sga" "$work/out" || fail "numbers not named"
    expect 0 "$TEAMTASK" report "$work/c"
    grep -q "above_optimum" "$work/c/report.md" || fail "report does not list the finding" ;;
  campaign_mpi_rank_dies)
    # A rank that dies abruptly (test hook: rank R exits after its K-th job)
    # ends the MPI job; every job any rank finished is on disk and whole, and
    # a rerun finishes the campaign with the results of an uninterrupted run.
    [ -n "${MPIEXEC:-}" ] || { echo "no MPI in this build"; exit 0; }
    config="$TEST_DATA/campaign/ranks.json"
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
    expect 0 "$TEAMTASK" campaign "$config" --out "$work/full" --quiet
    # Jobs alternate sga, cbba; 2 ranks deal them round-robin, so rank 1 runs
    # every cbba job: it dies after the first three (uniform seeds 1-3).
    for dying in 1 0; do
      out="$work/cut$dying"
      TEAMTASK_TEST_RANK_EXIT=$dying:3 "$MPIEXEC" --oversubscribe -np 2 -x TEAMTASK_TEST_RANK_EXIT \
        "$TEAMTASK" campaign "$config" --out "$out" --quiet >"$work/out" 2>&1 &&
        fail "rank $dying died but the job exited 0"
      if [ "$dying" = 1 ]; then
        for s in 1 2 3; do
          [ -e "$out/solutions/uniform-a3-t8-s$s-L3-constant-full.cbba.json" ] ||
            fail "rank 1 finished cbba on seed $s before dying, but its solution is lost"
        done
        [ ! -e "$out/solutions/uniform-a3-t8-s4-L3-constant-full.cbba.json" ] ||
          fail "rank 1 died after 3 jobs, yet its 4th is on disk"
      else
        [ "$(ls "$out/solutions" | grep -c '\.sga\.json$')" -ge 3 ] || fail "rank 0's 3 jobs lost"
      fi
      kept=$(ls "$out/solutions" | grep -vc '\.tmp\.' || true)
      echo "rank $dying died: $kept of 16 solutions on disk"
      for s in "$out"/solutions/*.json; do
        inst="$out/instances/$(basename "$s" | sed -E 's/\.(sga|cbba)\.json$//').json"
        expect 0 "$TEAMTASK" verify "$inst" "$s"
      done
      # Rerun on 2 ranks after rank 1 died, on 1 process after rank 0 died.
      launcher=("$MPIEXEC" --oversubscribe -np 2); [ "$dying" = 0 ] && launcher=()
      expect 0 "${launcher[@]}" "$TEAMTASK" campaign "$config" --out "$out"
      grep -q "$kept already done, $((16 - kept)) to run" "$work/out" || { cat "$work/out"; fail "rerun did not skip the $kept finished jobs"; }
      cut -d, -f18 --complement "$work/full/results.csv" >"$work/a.csv"
      cut -d, -f18 --complement "$out/results.csv" >"$work/b.csv"
      cmp -s "$work/a.csv" "$work/b.csv" || { diff "$work/a.csv" "$work/b.csv" | head; fail "resumed results differ"; }
    done ;;
  gap_flags_objective_above_reference)
    # An objective above a proved optimum is flagged in the row, never a
    # negative gap; an unverified solution is never the reference.
    "$TEAMTASK" generate --family uniform --agents 3 --tasks 8 --max-bundle 3 --seed 1 --out "$work/i.json" >/dev/null || fail generate
    "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/sga.json" >/dev/null || fail "solve sga"
    "$TEAMTASK" solve "$work/i.json" --method cnp --out "$work/cnp.json" >/dev/null || fail "solve cnp"
    python3 - "$work/sga.json" "$work/cnp.json" <<'PY' || fail "this test needs cnp above sga on this instance"
import json, sys
a, b = (json.load(open(f))["objective"] for f in sys.argv[1:3])
sys.exit(0 if b > a * (1 + 1e-3) else 1)
PY
    sed 's/"status": "converged"/"status": "optimal"/' "$work/sga.json" >"$work/false-opt.json"
    "$TEAMTASK" gap "$work/i.json" "$work/false-opt.json" "$work/cnp.json" --csv >"$work/gap.csv" 2>"$work/err"
    [ $? -eq 1 ] || fail "an objective above the optimum did not exit 1"
    grep -q ",above_optimum,$work/cnp.json$" "$work/gap.csv" || { cat "$work/gap.csv"; fail "row not flagged"; }
    ! cut -d, -f6 "$work/gap.csv" | grep -q -- "^-" || { cat "$work/gap.csv"; fail "a negative gap was printed"; }
    grep -q "exceeds the optimum" "$work/err" || fail "no message naming both numbers"
    sed -E 's/"objective": ([-0-9.e+]+)/"objective": 1e9/' "$work/false-opt.json" >"$work/tampered.json"
    expect 2 "$TEAMTASK" gap "$work/i.json" "$work/tampered.json" "$work/cnp.json"
    grep -q "not verified, so no reference" "$work/out" || fail "an invalid solution was taken as the reference"
    expect 1 "$TEAMTASK" gap "$work/i.json" "$work/cnp.json" --reference "$work/tampered.json"
    grep -q "the reference is not verified" "$work/out" || fail "an invalid --reference was accepted" ;;
  campaign_records_format_and_runs)
    # campaign.json names the format, the build and every run; results.csv has
    # the statistics columns and, on every row, the format and the version;
    # report reads format 4 and the format-1 baselines.
    config="$TEST_DATA/campaign/tiny.json"
    expect 0 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet
    expect 0 "$TEAMTASK" campaign "$config" --out "$work/c" --quiet
    version=$("$TEAMTASK" --version | sed 's/^teamtask //')
    python3 - "$work/c/campaign.json" "$version" <<'PY' || fail "campaign.json content"
import json, re, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "teamtask-results/4", d["format"]
assert d["campaign"] == "tiny" and d["preset"] is None, d
assert d["config"]["format"] == "teamtask-campaign/1", d["config"]
assert len(d["runs"]) == 2, d["runs"]
for run in d["runs"]:
    assert run["version"] == sys.argv[2], run
    assert run["commit"] == "unknown" or re.fullmatch(r"[0-9a-f]{40}", run["commit"]), run
    assert run["host"] and re.fullmatch(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\dZ", run["started"]), run
    assert run["ended"] and run["failed"] == 0 and run["findings"] == 0 and run["jobs"] == 9, run
assert d["runs"][0]["pending"] == 9 and d["runs"][1]["pending"] == 0, d["runs"]
PY
    head -1 "$work/c/results.csv" | grep -q ",verified,score,lp_bound,cg_rounds,labels,repairs,stats,reason,moving_tasks,format,teamtask_version$" || fail "header"
    [ "$(tail -n +2 "$work/c/results.csv" | grep -vc ",0,teamtask-results/4,$version\$")" = 0 ] || fail "a row without the format and version"
    grep -q "assignments=" "$work/c/results.csv" || fail "sga's stats not carried"
    expect 0 "$TEAMTASK" report "$work/c" --quiet
    grep -q "format teamtask-results/4).* Run by teamtask $version" "$work/c/report.md" || fail "report names no format or run"
    # Every committed baseline (format 1, some without the score column) still reads.
    for base in "$TEAMTASK_SOURCE"/reports/*/; do
      [ -e "$base/results.csv" ] || continue
      rm -rf "$work/old"; mkdir "$work/old"; cp "$base/results.csv" "$work/old/"
      expect 0 "$TEAMTASK" report "$work/old" --quiet
      grep -q "format teamtask-results/1" "$work/old/report.md" || fail "$base: not read as format 1"
    done
    # Format 4 requires its columns; an unknown format is refused.
    cp "$work/c/campaign.json" "$work/old/"
    expect 2 "$TEAMTASK" report "$work/old"
    grep -q "expected a column" "$work/out" || fail "a format-1 file passed as format 4"
    sed -i 's#teamtask-results/4#teamtask-results/9#' "$work/old/campaign.json"
    expect 2 "$TEAMTASK" report "$work/old"
    grep -q "campaign.json: format: expected" "$work/out" || fail "unknown format not named"
    mkdir "$work/foreign"; echo '{"runs": 3}' >"$work/foreign/campaign.json"
    expect 2 "$TEAMTASK" campaign "$config" --out "$work/foreign" --quiet
    grep -q "campaign.json: runs: expected a list" "$work/out" || fail "a foreign campaign.json was overwritten"
    [ "$(ls "$work/foreign")" = campaign.json ] || fail "files written next to a foreign campaign.json" ;;
  report_from_campaign)
    expect 0 "$TEAMTASK" campaign --preset smoke --out "$work/c" --quiet
    expect 0 "$TEAMTASK" report "$work/c"
    [ -s "$work/c/report.html" ] && [ -s "$work/c/report.md" ] || fail "report files missing"
    [ "$(grep -c "<svg" "$work/c/report.html")" -ge 3 ] || fail "report.html has too few plots"
    ! grep -Eq '(src|href)="https?:' "$work/c/report.html" || fail "report.html references the network"
    expect 2 "$TEAMTASK" report "$work/nothing-here" ;;
  bench_scaling_quick)
    expect 0 "$TEAMTASK" bench scaling --quick --out "$work/s"
    [ "$(($(wc -l <"$work/s/scaling.csv") - 1))" -ge 10 ] || fail "too few scaling points"
    awk -F, 'NR > 1 && ($8 == "" || $9 <= 0) { exit 1 }' "$work/s/scaling.csv" || fail "missing runtime or memory"
    # The folder holds scaling.csv alone: `report` gives the scaling section and its plots.
    expect 0 "$TEAMTASK" report "$work/s"
    [ "$(grep -c "<svg" "$work/s/report.html")" -ge 2 ] || fail "scaling report has too few plots"
    grep -q "## Scaling" "$work/s/report.md" || fail "scaling section missing"
    # --moving F: every point twice, the twin's rows labelled moving=F (their own series).
    expect 2 "$TEAMTASK" bench scaling --quick --moving 1.5 --out "$work/m"
    grep -q -- "--moving: expected a fraction of moving tasks in \[0, 1\], got 1.5" "$work/out" || { cat "$work/out"; fail "bad --moving not named"; }
    expect 0 "$TEAMTASK" bench scaling --quick --moving 0.5 --out "$work/m"
    [ "$(grep -c "^sga,moving=0.5," "$work/m/scaling.csv")" = "$(grep -c "^sga,," "$work/m/scaling.csv")" ] || { cat "$work/m/scaling.csv"; fail "moving twins missing"; }
    expect 0 "$TEAMTASK" report "$work/m"
    grep -q "sga\[moving=0.5\]" "$work/m/report.md" || fail "moving series not in the report" ;;
  bench_network_quick)
    # Every registered decentralized method at every size and latency model,
    # converged, with a positive simulated time; `report` plots them.
    expect 0 "$TEAMTASK" bench network --quick --out "$work/n"
    for m in cbba cnp $("$TEAMTASK" methods | awk '$1 == "acbba" { print "acbba" }'); do
      [ "$(grep -c "^$m,.*,converged," "$work/n/network.csv")" = 9 ] || { cat "$work/n/network.csv"; fail "$m: expected 9 converged points"; }
    done
    awk -F, 'NR > 1 && !($9 > 0 && $10 > 0 && $11 > 0) { exit 1 }' "$work/n/network.csv" || fail "a point without simulated time, messages or bytes"
    expect 0 "$TEAMTASK" report "$work/n"
    grep -q "## Network" "$work/n/report.md" || fail "network section missing"
    [ "$(grep -c "<svg" "$work/n/report.html")" -ge 3 ] || fail "network report has too few plots" ;;
  bench_network_resume)
    # A rerun keeps the points it has (byte for byte), runs the new ones, and
    # keeps the earlier points outside its grid; bad options exit 2.
    expect 0 "$TEAMTASK" bench network --out "$work/n" --agents 5 --latency 0.01 --methods cbba,cnp
    first=$(cat "$work/n/network.csv")
    expect 0 "$TEAMTASK" bench network --out "$work/n" --agents 5,6 --latency 0.01 --methods cbba
    grep -q "cbba   Na=5 .*kept from the earlier run" "$work/out" || fail "the finished point was run again"
    [ "$(wc -l <"$work/n/network.csv")" = 4 ] || { cat "$work/n/network.csv"; fail "expected 3 rows"; }
    for row in "cbba,5," "cnp,5,"; do
      [ "$(grep "^$row" "$work/n/network.csv")" = "$(echo "$first" | grep "^$row")" ] || fail "row $row changed"
    done
    grep -q "^cbba,6,12,4,0.01,1,converged," "$work/n/network.csv" || fail "the new point is missing"
    expect 2 "$TEAMTASK" bench network --out "$work/m" --agents 1
    expect 2 "$TEAMTASK" bench network --out "$work/m" --latency 0.01,fast
    grep -q -- "--latency: expected a latency" "$work/out" || fail "latency error not named"
    expect 2 "$TEAMTASK" bench network --out "$work/m" --methods sga
    echo "a,b" >"$work/n/network.csv"
    expect 2 "$TEAMTASK" bench network --out "$work/n" --agents 5 --methods cbba
    grep -q "network.csv: expected a network.csv with header" "$work/out" || fail "foreign csv not refused"
    [ "$(cat "$work/n/network.csv")" = "a,b" ] || fail "the foreign file was overwritten" ;;
  scenario_generate_and_check)
    # docs/scenario.md: every family byte-reproducible and accepted by
    # `scenario check`; a broken scenario is one message naming the file and
    # the JSON path (exit 2); bad generator options write nothing.
    for f in search-rescue moving-track pop-up attrition partitioned tethered; do
      expect 0 "$TEAMTASK" scenario generate --family "$f" --seed 3 --out "$work/a.json"
      expect 0 "$TEAMTASK" scenario generate --family "$f" --seed 3 --out "$work/b.json"
      cmp -s "$work/a.json" "$work/b.json" || fail "$f: two runs differ"
      expect 0 "$TEAMTASK" scenario check "$work/a.json"
      grep -q "^$work/a.json: $f-a" "$work/out" || fail "$f: no summary"
    done
    python3 - "$work/a.json" "$work/bad.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["events"] = [{"kind": "agent_fails", "time": 10, "agent": d["agents"][0]["id"]},
               {"kind": "agent_fails", "time": 20, "agent": d["agents"][0]["id"]}]
json.dump(d, open(sys.argv[2], "w"))
PY
    expect 2 "$TEAMTASK" scenario check "$work/bad.json"
    grep -q "bad.json: events\[1\].agent: expected one agent_fails per agent" "$work/out" || { cat "$work/out"; fail "path not named"; }
    [ "$(wc -l <"$work/out")" -eq 1 ] || fail "expected one message line"
    expect 2 "$TEAMTASK" scenario generate --family tethered --agents 7 --tasks 8 --out "$work/c.json"
    grep -q "tethered family deploys one UAV per location" "$work/out" || fail "reason not given"
    expect 2 "$TEAMTASK" scenario generate --family lunar --out "$work/c.json"
    expect 2 "$TEAMTASK" scenario generate --comm-range far --out "$work/c.json"
    [ ! -e "$work/c.json" ] || fail "output written for bad options" ;;
  simulate_static_mission)
    # docs/scenario.md "Simulation": a scenario without events, hidden
    # targets or failures flown by the static planner earns exactly the sga
    # plan's objective; the three outputs are written; bad input exits 2
    # and writes nothing.
    expect 0 "$TEAMTASK" generate --family uniform --agents 5 --tasks 20 --seed 7 --moving 0.3 --fuel-model path --out "$work/i.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/sga.json"
    python3 - "$work/i.json" "$work/plain.json" <<'PY'
import json, sys
inst = json.load(open(sys.argv[1]))
inst.pop("network", None)
scenario = {"format": "teamtask-scenario/1", "name": "plain", "horizon": 20000,
            "area": {"min": {"x": -1e6, "y": -1e6, "z": -1e4}, "max": {"x": 1e6, "y": 1e6, "z": 1e4}},
            "agents": [{"id": a["id"], "sensing_range": 100, "comm_range": None} for a in inst["agents"]],
            "instance": inst}
json.dump(scenario, open(sys.argv[2], "w"))
PY
    expect 0 "$TEAMTASK" simulate "$work/plain.json" --planner static --out "$work/sim"
    for f in metrics.json trace.jsonl replay.html; do [ -s "$work/sim/$f" ] || fail "$f missing"; done
    python3 - "$work/sga.json" "$work/sim/metrics.json" "$work/sim/trace.jsonl" <<'PY' || fail "the mission does not reproduce the static objective"
import json, sys
sga, metrics = (json.load(open(f)) for f in sys.argv[1:3])
assert metrics["reward"] == sga["objective"], (metrics["reward"], sga["objective"])
lines = [json.loads(l) for l in open(sys.argv[3])]
assert lines[0]["format"] == "teamtask-trace/1"
times = [l["t"] for l in lines[1:]]
assert times == sorted(times), "trace not in time order"
served = sum(1 for l in lines[1:] if l["kind"] == "service" and l["outcome"] == "served")
# exact refuses moving targets under path fuel (the reason is given); the
# task-wise bound still holds.
assert metrics["bound_status"].startswith("refused: "), metrics["bound_status"]
assert metrics["bound_source"] == "task-wise" and metrics["bound"] >= metrics["reward"], metrics
assert metrics["gap"] == metrics["bound"] - metrics["reward"]
assert served == metrics["served"] == sum(len(a["path"]) for a in sga["agents"]), served
PY
    expect 2 "$TEAMTASK" simulate "$work/plain.json" --planner oracle --out "$work/bad"
    sed 's/"horizon": 20000/"horizon": -1/' "$work/plain.json" >"$work/broken.json"
    expect 2 "$TEAMTASK" simulate "$work/broken.json" --out "$work/bad"
    grep -q "broken.json: horizon: expected" "$work/out" || { cat "$work/out"; fail "path not named"; }
    [ ! -e "$work/bad" ] || fail "output written for bad input" ;;
  simulate_replanning)
    # docs/scenario.md "Replanning": a replanning planner reports its
    # replans in metrics.json and the trace, the static baseline beside its
    # reward, and its progress on stderr; the planner list is in --help.
    expect 0 "$TEAMTASK" scenario generate --family pop-up --agents 6 --tasks 20 --seed 3 --out "$work/s.json"
    expect 0 "$TEAMTASK" simulate "$work/s.json" --planner cbba --bound-time-limit 5 --out "$work/sim"
    grep -q "^simulate: t = [0-9.e+]* of [0-9.e+]* s, [0-9]* epochs, [0-9]* replans" "$work/out" ||
      { cat "$work/out"; fail "no progress line"; }
    python3 - "$work/sim/metrics.json" "$work/sim/trace.jsonl" <<'PY' || fail "replanning not reported"
import json, sys
m = json.load(open(sys.argv[1]))
lines = [json.loads(l) for l in open(sys.argv[2])][1:]
replans = [l for l in lines if l["kind"] == "replan"]
assert m["planner"] == "cbba" and m["replans"] == len(replans) > 1, (m["replans"], len(replans))
assert replans[0]["trigger"] == "start" and any("task_appears" in r["trigger"] for r in replans), replans[:3]
assert all(r["agreement_s"] is not None and r["agreement_s"] >= 0 for r in replans)
assert m["static_reward"] is not None and m["epochs"] >= m["replans"]
assert m["agreement_mean_s"] > 0 and m["agreement_max_s"] >= m["agreement_mean_s"], m
assert m["bound"] is None or m["bound"] >= m["reward"], m
PY
    expect 0 "$TEAMTASK" simulate --help
    grep -q "static, cbba, acbba, cnp, central" "$work/out" || fail "--help does not list the planners" ;;
  simulate_replay_in_chromium)
    # replay.html as a user sees it: Debian's chromium, headless, runs the
    # page's script; it must finish without an error and draw every UAV
    # present and every target known or hidden at time 0.
    command -v chromium >/dev/null || fail "chromium is not installed (scripts/install-deps.sh installs it)"
    expect 0 "$TEAMTASK" scenario generate --family attrition --agents 10 --tasks 16 --joins 2 --out "$work/s.json"
    expect 0 "$TEAMTASK" simulate "$work/s.json" --out "$work/sim"
    timeout 60 chromium --headless --no-sandbox --disable-gpu --dump-dom "file://$work/sim/replay.html" 2>/dev/null >"$work/dom.html" ||
      fail "chromium could not load the page"
    grep -q 'data-replay="ready"' "$work/dom.html" || fail "the page's script did not finish"
    ! grep -q 'data-error=' "$work/dom.html" || fail "script error: $(grep -o 'data-error="[^"]*"' "$work/dom.html")"
    uavs=$(grep -o 'class="uav[ "]' "$work/dom.html" | wc -l)
    [ "$uavs" -eq 8 ] || fail "expected 8 UAVs at time 0 (10, two of which join later), drew $uavs"
    targets=$(grep -o 'class="target ' "$work/dom.html" | wc -l)
    [ "$targets" -eq 16 ] || fail "expected 16 targets, drew $targets"
    grep -q 'id="reward"' "$work/dom.html" || fail "no reward chart" ;;
  verify_trace)
    # docs/verify.md "Missions": every family's mission passes the replay
    # checker; a tampered reward fails it (exit 1, naming the numbers); a
    # broken trace file is bad input (exit 2).
    for f in search-rescue moving-track pop-up attrition partitioned tethered; do
      expect 0 "$TEAMTASK" scenario generate --family "$f" --agents 7 --tasks 7 --seed 2 --out "$work/$f.json"
      for p in cbba acbba cnp central; do
        expect 0 "$TEAMTASK" simulate "$work/$f.json" --planner "$p" --bound-time-limit 0 --out "$work/$f-$p"
        expect 0 "$TEAMTASK" verify --trace "$work/$f.json" "$work/$f-$p"
        grep -q "^OK " "$work/out" || fail "$f $p: no OK line"
      done
      expect 0 "$TEAMTASK" simulate "$work/$f.json" --out "$work/$f"
      expect 0 "$TEAMTASK" verify --trace "$work/$f.json" "$work/$f"
      grep -q "^OK " "$work/out" || fail "$f: no OK line"
      python3 -c "import json, sys; m = json.load(open(sys.argv[1])); assert m['bound_status'] == 'optimal' and m['bound'] >= m['reward'], m" \
        "$work/$f/metrics.json" || fail "$f: no clairvoyant bound above the reward"
    done
    python3 - "$work/attrition/trace.jsonl" <<'PY'
import json, sys
lines = open(sys.argv[1]).read().splitlines()
for k, line in enumerate(lines[1:], 1):
    d = json.loads(line)
    if d.get("kind") == "service" and d["outcome"] == "served":
        d["reward"] += 1.0
        lines[k] = json.dumps(d)
        break
open(sys.argv[1], "w").write("\n".join(lines) + "\n")
PY
    expect 1 "$TEAMTASK" verify --trace "$work/attrition.json" "$work/attrition"
    grep -q "^FAIL .*credited, c_j(t) = " "$work/out" || { cat "$work/out"; fail "the tampered reward is not named"; }
    echo '{"format": "teamtask-trace/1", "scenario": 3}' >"$work/attrition/trace.jsonl"
    expect 2 "$TEAMTASK" verify --trace "$work/attrition.json" "$work/attrition"
    grep -q "trace.jsonl: line 1: scenario: expected a string" "$work/out" || { cat "$work/out"; fail "bad trace not named"; } ;;
  cbba_round_costing)
    # --latency costs the synchronous rounds without changing the result:
    # fixed latency L on a full network, no bandwidth: simulated_time_s = L * rounds.
    expect 0 "$TEAMTASK" generate --family uniform --agents 6 --tasks 18 --seed 4 --out "$work/i.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cbba --out "$work/plain.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cbba --latency 0.25 --out "$work/costed.json"
    python3 - "$work/plain.json" "$work/costed.json" <<'PY' || fail "round costing changed the result or the time"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["agents"] == b["agents"] and a["objective"] == b["objective"], "plans differ"
rounds, t = b["stats"]["rounds"], b["stats"]["simulated_time_s"]
assert abs(t - 0.25 * rounds) <= 1e-12 * rounds, (t, rounds)
assert b["stats"]["simulated_rounds_time_s"] == 0.25 * b["stats"]["rounds_executed"]
assert "simulated_time_s" not in a["stats"]
PY
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cbba --latency 0.1:x --out "$work/bad.json"
    [ ! -e "$work/bad.json" ] || fail "a refused option wrote a solution"
    grep -q -- "--latency" "$work/out" || { cat "$work/out"; fail "bad --latency not named"; } ;;
  compatibility_unused_types)
    # A table may list task types no task has: accepted; only a likely
    # misspelling draws a warning on stderr (one line, naming file and path).
    expect 0 "$TEAMTASK" solve "$TEST_DATA/good/compat_unused_task_type.json" --method sga --out "$work/u.json"
    ! grep -q "warning" "$work/out" || { cat "$work/out"; fail "warning for an unused, unlike type"; }
    expect 0 "$TEAMTASK" verify "$TEST_DATA/good/compat_unused_task_type.json" "$work/u.json"
    "$TEAMTASK" solve "$TEST_DATA/good/compat_misspelled_task_type.json" --method sga --out "$work/m.json" \
      >"$work/stdout" 2>"$work/stderr" || fail "misspelled type refused"
    [ "$(grep -c warning "$work/stderr")" -eq 1 ] || { cat "$work/stderr"; fail "expected one warning"; }
    grep -q 'compat_misspelled_task_type.json: warning: compatibility.car\[1\]: task type "rescu" is used by no task; did you mean "rescue"?' "$work/stderr" \
      || { cat "$work/stderr"; fail "warning text"; }
    ! grep -q warning "$work/stdout" || fail "warning on stdout" ;;
  campaign_bad_config_exits_2)
    expect 2 "$TEAMTASK" campaign "$TEST_DATA/campaign/bad_method.json" --out "$work/x"
    grep -q "methods\[1\].method" "$work/out" || { cat "$work/out"; fail "path not named"; }
    expect 2 "$TEAMTASK" campaign "$TEST_DATA/campaign/bad_option.json" --out "$work/x"
    grep -q "frobnicate" "$work/out" || { cat "$work/out"; fail "option not named"; }
    expect 2 "$TEAMTASK" campaign "$TEST_DATA/bad/malformed_json.json" --out "$work/x"
    expect 2 "$TEAMTASK" campaign --preset nonsense --out "$work/x"
    # A campaign file goes through the instance reader's parser: depth limit,
    # duplicate keys, line and column.
    python3 -c 'print("{\"format\": \"teamtask-campaign/1\", \"x\": " + "[" * 100000 + "]" * 100000 + "}")' >"$work/deep.json"
    expect 2 "$TEAMTASK" campaign "$work/deep.json" --out "$work/x"
    grep -q "expected at most 64 nested" "$work/out" || { cat "$work/out"; fail "depth not refused"; }
    printf '{"format": "teamtask-campaign/1", "name": "a", "name": "b"}\n' >"$work/dup.json"
    expect 2 "$TEAMTASK" campaign "$work/dup.json" --out "$work/x"
    grep -q "duplicate" "$work/out" || { cat "$work/out"; fail "duplicate key not refused"; }
    [ ! -e "$work/x" ] || fail "output written for a bad campaign file" ;;
  generate_rounded_distances)
    expect 0 "$TEAMTASK" generate --agents 4 --tasks 12 --seed 2 --distance-round floor --distance-decimals 1 --out "$work/r.json"
    python3 - "$work/r.json" <<'PY' || fail "rounded instance content"
import json, sys
d = json.load(open(sys.argv[1]))
assert d["distance"] == {"round": "floor", "decimals": 1}, d.get("distance")
assert d["name"] == "uniform-a4-t12-s2-floor1", d["name"]
assert d["x-generator"]["distance"] == {"round": "floor", "decimals": 1}, d["x-generator"]
PY
    expect 0 "$TEAMTASK" generate --agents 4 --tasks 12 --seed 2 --out "$work/u.json"
    python3 - "$work/r.json" "$work/u.json" <<'PY' || fail "rounding changed drawn values"
import json, sys
a, b = (json.load(open(f)) for f in sys.argv[1:3])
assert a["tasks"] == b["tasks"] and a["agents"] == b["agents"]
PY
    for m in sga cbba; do
      expect 0 "$TEAMTASK" solve "$work/r.json" --method $m --out "$work/$m.json"
      expect 0 "$TEAMTASK" verify "$work/r.json" "$work/$m.json"
    done
    expect 2 "$TEAMTASK" generate --agents 4 --tasks 12 --distance-round ceil --out "$work/x.json"
    grep -q -- "--distance-round" "$work/out" || fail "bad --distance-round not named"
    expect 2 "$TEAMTASK" generate --agents 4 --tasks 12 --distance-decimals 2 --out "$work/x.json"
    expect 2 "$TEAMTASK" generate --agents 4 --tasks 12 --distance-round nearest --distance-decimals 10 --out "$work/x.json"
    [ ! -e "$work/x.json" ] || fail "output written despite the error" ;;
  cbba_no_stale_release)
    "$TEAMTASK" generate --family tight-windows --agents 12 --tasks 40 --seed 5 --out "$work/i.json" >/dev/null || fail generate
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cbba --no-stale-release --out "$work/lit.json"
    expect 0 "$TEAMTASK" verify "$work/i.json" "$work/lit.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cbba --out "$work/def.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/sga.json"
    python3 - "$work/lit.json" "$work/def.json" "$work/sga.json" <<'PY' || fail "--no-stale-release"
import json, sys
lit, dflt, sga = (json.load(open(f)) for f in sys.argv[1:4])
assert lit["options"]["release_stale"] == "false" and dflt["options"]["release_stale"] == "true"
assert lit["stats"]["stale_releases"] == 0 and dflt["stats"]["stale_releases"] > 0
assert dflt["agents"] == sga["agents"], "default CBBA differs from SGA"
assert lit["agents"] != sga["agents"], "the seed's rules alone should settle elsewhere here"
assert lit["stats"]["repairs"] == 0 and dflt["stats"]["repairs"] == 0
PY
    ;;
  non_finite_objective_is_an_error)
    # Rewards whose sum overflows a double: no "objective": null, exit 2, nothing written.
    python3 - "$work/i.json" <<'PY'
import json, sys
d = {"format": "teamtask-instance/1", "name": "overflow", "max_bundle": 2, "fuel_model": "constant",
     "agents": [{"id": 0, "type": "u", "avail": 0, "x": 0, "y": 0, "z": 0, "velocity": 1, "fuel": 0}],
     "tasks": [{"id": k, "type": "t", "value": 1.5e308, "start": 0, "end": 100, "duration": 0,
                "x": k + 1, "y": 0, "z": 0, "discount": 0} for k in range(2)]}
json.dump(d, open(sys.argv[1], "w"))
PY
    expect 2 "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/s.json"
    [ "$(wc -l <"$work/out")" -eq 1 ] || { cat "$work/out"; fail "expected one message line"; }
    [ ! -e "$work/s.json" ] || fail "a solution was written for a non-finite objective"
    expect 2 "$TEAMTASK" solve "$work/i.json" --method sga
    ! grep -q '"objective": null' "$work/out" || fail "null objective printed" ;;
  deep_json_refused)
    # 70,000 nested arrays crashed solve and verify (stack overflow).
    # (an instance whose x- extension nests them; writing it back recursed).
    "$TEAMTASK" generate --agents 2 --tasks 3 --out "$work/i.json" >/dev/null || fail generate
    "$TEAMTASK" solve "$work/i.json" --method sga --out "$work/s.json" >/dev/null || fail solve
    python3 - "$work" <<'PY'
import sys
w = sys.argv[1]
text = open(w + "/i.json").read().rstrip().rstrip("}")
open(w + "/deep.json", "w").write(text + ', "x-deep": ' + "[" * 70000 + "]" * 70000 + "}")
open(w + "/deeps.json", "w").write("[" * 70000 + "]" * 70000)
PY
    expect 2 "$TEAMTASK" solve "$work/deep.json" --method sga --out "$work/t.json"
    grep -q "deep.json: invalid JSON at byte [0-9]*: expected at most 64 nested arrays and objects (line [0-9]*, column [0-9]*)" "$work/out" || { cat "$work/out"; fail "depth not named"; }
    [ ! -e "$work/t.json" ] || fail "output written for bad input"
    expect 2 "$TEAMTASK" verify "$work/deep.json" "$work/s.json"
    grep -q "deep.json: invalid JSON at byte" "$work/out" || { cat "$work/out"; fail "depth not named"; }
    expect 2 "$TEAMTASK" verify "$work/i.json" "$work/deeps.json"
    grep -q "deeps.json: invalid JSON at byte 65: expected at most 64 nested" "$work/out" || { cat "$work/out"; fail "depth not named"; }
    python3 -c 'print("{\"format\": 1e999}")' >"$work/big.json"
    expect 2 "$TEAMTASK" solve "$work/big.json" --method sga
    grep -q "big.json: invalid JSON at byte 16: number overflow parsing '1e999' (line 1, column 16)" "$work/out" || { cat "$work/out"; fail "overflow position"; } ;;
  magnitude_limits)
    # 1e25 tripped a Clp assertion (SIGABRT) in lp-bound and exact.
    python3 - "$work" <<'PY'
import json, sys
def inst(value, x):
    return {"format": "teamtask-instance/1", "name": "m", "max_bundle": 2, "fuel_model": "path",
            "agents": [{"id": 0, "type": "a", "avail": -1e9, "x": -x, "y": 0, "z": 0, "velocity": 1e9, "fuel": 1e-6},
                       {"id": 1, "type": "a", "avail": 0, "x": x, "y": x, "z": x, "velocity": 1e9, "fuel": 0, "return_by": 1e9}],
            "tasks": [{"id": 0, "type": "t", "value": value, "start": -1e9, "end": 1e9, "duration": 1e9, "x": x, "y": -x, "z": 0, "discount": 1e-9},
                      {"id": 1, "type": "t", "value": value, "start": -1e9, "end": 1e9, "duration": 0, "x": -x, "y": x, "z": x, "discount": 0},
                      {"id": 2, "type": "t", "value": 1, "start": 0, "end": 0, "duration": 0, "x": 0, "y": 0, "z": 0, "discount": 1e3}]}
json.dump(inst(1e9, 1e9), open(sys.argv[1] + "/max.json", "w"))
json.dump(inst(1e25, 1e9), open(sys.argv[1] + "/value.json", "w"))
json.dump(inst(1e9, 1e25), open(sys.argv[1] + "/coord.json", "w"))
PY
    for m in lp-bound exact; do
      expect 2 "$TEAMTASK" solve "$work/value.json" --method $m --out "$work/s.json"
      grep -q "value.json: tasks\[0\].value: expected a value between 0 and 1e9, got 1e25" "$work/out" || { cat "$work/out"; fail "value limit"; }
      expect 2 "$TEAMTASK" solve "$work/coord.json" --method $m --out "$work/s.json"
      grep -q "coord.json: agents\[0\].x: expected a coordinate between -1e9 and 1e9, got -1e25" "$work/out" || { cat "$work/out"; fail "coordinate limit"; }
    done
    [ ! -e "$work/s.json" ] || fail "output written for bad input"
    for m in exact lp-bound sga cbba cnp; do
      expect 0 "$TEAMTASK" solve "$work/max.json" --method $m --out "$work/$m.json"
      expect 0 "$TEAMTASK" verify "$work/max.json" "$work/$m.json"
      python3 - "$work/$m.json" <<'PY' || fail "$m: objective not finite"
import json, math, sys
s = json.load(open(sys.argv[1]))
assert isinstance(s["objective"], float) or isinstance(s["objective"], int), s["objective"]
assert math.isfinite(s["objective"]) and s["objective"] >= 1e9, s["objective"]
PY
    done ;;
  integer_options_strict)
    "$TEAMTASK" generate --agents 3 --tasks 6 --out "$work/i.json" >/dev/null || fail generate
    # 2^32 wrapped around to agent 0; -1 and 2^64+1 were accepted as seeds.
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --fail 4294967296
    grep -q -- "--fail: expected ID or ID@T" "$work/out" || { cat "$work/out"; fail "--fail not named"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --fail 0@9999999999999999
    for seed in -1 18446744073709551616 18446744073709551617 1.5 0x10 " 3" +3; do
      expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --seed "$seed"
      grep -q -- "--seed: expected an integer between 0 and 18446744073709551615" "$work/out" || { cat "$work/out"; fail "--seed '$seed' not refused"; }
      expect 2 "$TEAMTASK" generate --agents 3 --tasks 6 --seed "$seed" --out "$work/x.json"
    done
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --seed 18446744073709551615
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --seed 010 --out "$work/s.json"
    grep -q '"seed": "10"' "$work/s.json" || fail "010 not read as decimal 10"
    # A limit of 1e308 s overflowed the deadline: "feasible" at once.
    for limit in 1e308 inf nan 0 -1; do
      expect 2 "$TEAMTASK" solve "$work/i.json" --method exact --time-limit $limit
    done
    grep -q -- "--time-limit: expected a number > 0 and <= 1e+09" "$work/out" || { cat "$work/out"; fail "--time-limit not refused"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cbba --threads 0x2
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cbba --threads 100000
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cbba --max-rounds 2147483648
    expect 2 "$TEAMTASK" generate --agents 4294967297 --tasks 6 --out "$work/x.json"
    expect 2 "$TEAMTASK" generate --agents 3 --tasks -1 --out "$work/x.json"
    expect 2 "$TEAMTASK" generate --agents 3 --tasks 6 --max-bundle 0 --out "$work/x.json"
    expect 2 "$TEAMTASK" generate --agents 3 --tasks 6 --count 0 --out "$work/x.json"
    expect 2 "$TEAMTASK" import --format top "$BENCHMARKS/top_chao/Set_21_234/p2.2.a.txt" --vehicles 4294967297 --out "$work/x.json"
    [ ! -e "$work/x.json" ] || fail "output written for a bad option" ;;
  cnp_network_options)
    # docs/network.md "Options" on cnp; --message-loss is the older name of --loss.
    "$TEAMTASK" generate --agents 4 --tasks 8 --network ring --out "$work/i.json" >/dev/null || fail generate
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --out "$work/unit.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --latency 0.01 --out "$work/fast.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --loss 0.2 --seed 3 --out "$work/loss.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --message-loss 0.2 --seed 3 --out "$work/old.json"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --latency exp:0.1:0.9 --link-flaps 50:5 --bandwidth 1000 --out "$work/rand.json"
    expect 0 "$TEAMTASK" verify "$work/i.json" "$work/rand.json"
    python3 - "$work" <<'PY' || fail "network options of cnp"
import json, sys
w = sys.argv[1]
load = lambda n: json.load(open(f"{w}/{n}.json"))
unit, fast, loss, old, rand = (load(n) for n in ("unit", "fast", "loss", "old", "rand"))
for s in (unit, fast, loss, old):
    s["stats"].pop("runtime_s")
assert fast["options"].pop("latency") == "0.01", fast["options"]
t_unit, t_fast = unit["stats"].pop("simulated_time_s"), fast["stats"].pop("simulated_time_s")
assert t_unit > 0 and abs(t_fast - 0.01 * t_unit) < 1e-9, (t_unit, t_fast)
assert unit == fast, "a scaled latency changed the run"
assert loss == old, "--message-loss is not --loss"
assert rand["options"]["latency"] == "exp:0.1:0.9" and "link_flaps" in rand["options"], rand["options"]
PY
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --loss 0.1 --message-loss 0.1 --out "$work/s.json"
    grep -q -- "--loss and --message-loss: give one of them" "$work/out" || { cat "$work/out"; fail "both loss options not refused"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --latency 2:1 --out "$work/s.json"
    grep -q -- "--latency: expected a uniform latency LO:HI with LO <= HI, got '2:1'" "$work/out" || { cat "$work/out"; fail "bad latency not named"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --link-flaps 10 --out "$work/s.json"
    grep -q -- "--link-flaps: expected link flaps UP:DOWN" "$work/out" || { cat "$work/out"; fail "bad flaps not named"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cnp --bandwidth -1 --out "$work/s.json"
    [ ! -e "$work/s.json" ] || fail "output written for a refused option" ;;
  method_flags_from_registry)
    # docs/methods.md: flags, `teamtask methods` and campaign options come from the registry.
    "$TEAMTASK" generate --agents 3 --tasks 6 --out "$work/i.json" >/dev/null || fail generate
    expect 2 "$TEAMTASK" solve "$work/i.json" --method sga --bid-warping --out "$work/s.json"
    grep -q -- "--bid-warping: method 'sga' does not take this option (its options: --timing, --record-insertions, --retime)" "$work/out" || { cat "$work/out"; fail "not-taken flag not refused"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method exact --fail 1 --out "$work/s.json"
    grep -q -- "--fail: method 'exact' does not take this option" "$work/out" || { cat "$work/out"; fail "--fail for exact not refused"; }
    expect 2 "$TEAMTASK" solve "$work/i.json" --method cbba --threads 0 --out "$work/s.json"
    grep -q -- "method 'cbba': --threads: expected an integer between 1 and 256" "$work/out" || { cat "$work/out"; fail "bad --threads not named"; }
    [ ! -e "$work/s.json" ] || fail "output written for a refused option"
    expect 0 "$TEAMTASK" solve "$work/i.json" --method cnp --fail 1 --fail 2@3 --seed 5 --out "$work/s.json"
    grep -q '"fail": "1,2@3"' "$work/s.json" || { cat "$work/s.json"; fail "--fail items lost"; }
    expect 0 "$TEAMTASK" methods --options
    cp "$work/out" "$work/methods.txt"
    for m in exact lp-bound assignment sga ils cbba acbba cnp external; do
      grep -q "^$m " "$work/methods.txt" || fail "methods does not list $m"
    done
    grep -q -- "--command  *text  *required " "$work/methods.txt" || { cat "$work/methods.txt"; fail "--command not marked required"; }
    expect 0 "$TEAMTASK" solve --help
    grep -o '^  --[a-z-]*' "$work/methods.txt" | sort -u | while read -r flag; do
      grep -q -- "$flag" "$work/out" || fail "solve --help lacks $flag"
    done
    expect 0 "$TEAMTASK" methods cnp
    grep -q -- "--announce-order .*nearest" "$work/out" || { cat "$work/out"; fail "methods cnp lacks its options"; }
    ! grep -q "^sga " "$work/out" || fail "methods cnp lists other methods"
    expect 2 "$TEAMTASK" methods nonsense
    printf '{"format": "teamtask-campaign/1", "instances": [{"family": "uniform", "agents": 3, "tasks": 6, "seeds": [1]}],\n "methods": [{"method": "cnp"}, {"method": "sga", "options": {"bid-warping": true}}]}\n' >"$work/c.json"
    expect 2 "$TEAMTASK" campaign "$work/c.json" --out "$work/x"
    grep -q "c.json: methods\[1\].options.bid-warping: --bid-warping: method 'sga' does not take this option" "$work/out" || { cat "$work/out"; fail "campaign option not refused"; }
    printf '{"format": "teamtask-campaign/1", "instances": [{"family": "uniform", "agents": 3, "tasks": 6, "seeds": [1]}],\n "methods": [{"method": "cnp", "options": {"message-loss": 1.5}}]}\n' >"$work/c.json"
    expect 2 "$TEAMTASK" campaign "$work/c.json" --out "$work/x"
    grep -q "c.json: methods\[0\].options.message-loss: method 'cnp': --message-loss: expected a number >= 0 and < 1" "$work/out" || { cat "$work/out"; fail "campaign bad value not refused"; }
    [ ! -e "$work/x" ] || fail "campaign output written for a bad config"
    printf '{"format": "teamtask-campaign/1", "instances": [{"family": "uniform", "agents": 3, "tasks": 6, "seeds": [1]}],\n "methods": [{"method": "cnp", "options": {"fail": ["1", "2@3"]}}]}\n' >"$work/c.json"
    expect 0 "$TEAMTASK" campaign "$work/c.json" --out "$work/y" --quiet
    grep -q ",cnp,fail=1 2@3," "$work/y/results.csv" || { cat "$work/y/results.csv"; fail "campaign list option lost"; }
    # "1,2@3" as one string: the same, and no ',' inside a results.csv cell.
    sed -i 's/\["1", "2@3"\]/"1,2@3"/' "$work/c.json"
    grep -q '"fail": "1,2@3"' "$work/c.json" || fail "sed"
    expect 0 "$TEAMTASK" campaign "$work/c.json" --out "$work/z" --quiet
    grep -q ",cnp,fail=1 2@3," "$work/z/results.csv" || { cat "$work/z/results.csv"; fail "campaign list text not normalised"; } ;;
  solver_refusals_name_path)
    python3 - "$work" <<'PY'
import json, sys
agent = lambda i, x: {"id": i, "type": "a", "avail": 0, "x": x, "y": 0, "z": 0, "velocity": 10, "fuel": 0}
task = lambda i, x, **kw: dict({"id": i, "type": "t", "value": 10, "start": 0, "end": 1000, "duration": 1,
                                 "x": x, "y": 0, "z": 0, "discount": 0}, **kw)
base = {"format": "teamtask-instance/1", "name": "r", "max_bundle": 2, "fuel_model": "constant",
        "agents": [agent(1, 0), agent(0, 50)], "tasks": [task(5, 10), task(2, 20)]}
def save(name, **changes):
    json.dump(dict(base, **changes), open(sys.argv[1] + "/" + name, "w"))
save("split.json", network={"kind": "edges", "edges": []})
save("bundle.json")
gauss = {"kind": "revisit", "peaks": [{"time": 500, "width": 100}]}
save("score.json", tasks=[task(5, 10), task(2, 20, score=gauss)])
save("moving.json", tasks=[task(5, 10), task(2, 20, vx=1, vy=0, vz=0)])
save("moving-path.json", fuel_model="path", tasks=[task(5, 10), task(2, 20, vx=1, vy=0, vz=0)])
PY
    for m in cbba cnp; do
      expect 2 "$TEAMTASK" solve "$work/split.json" --method $m --out "$work/s.json"
      grep -q "split.json: network: " "$work/out" || { cat "$work/out"; fail "$m: network not named"; }
    done
    expect 2 "$TEAMTASK" solve "$work/bundle.json" --method assignment --out "$work/s.json"
    grep -q "bundle.json: max_bundle: method 'assignment' solves only max_bundle = 1" "$work/out" || { cat "$work/out"; fail "max_bundle not named"; }
    expect 2 "$TEAMTASK" solve "$work/score.json" --method exact --out "$work/s.json"
    grep -q "score.json: tasks\[1\].score: method 'exact' does not support task 2" "$work/out" || { cat "$work/out"; fail "score not named"; }
    for m in exact lp-bound; do  # path fuel with moving targets (docs/moving.md, "Fuel")
      expect 2 "$TEAMTASK" solve "$work/moving-path.json" --method $m --out "$work/s.json"
      grep -q "moving-path.json: fuel_model: method '$m' does not support the path fuel model with moving targets (task 2 moves)" "$work/out" || { cat "$work/out"; fail "$m: path fuel with a moving task not named"; }
    done
    for m in sga cbba cnp exact lp-bound; do  # these accept moving targets (docs/spec.md §4)
      expect 0 "$TEAMTASK" solve "$work/moving.json" --method $m --out "$work/m.json"
      expect 0 "$TEAMTASK" verify "$work/moving.json" "$work/m.json"
    done
    printf '{"format": "teamtask-solution/1", "instance": "r", "method": "x", "objective": 0, "status": "converged", "bound": null, "stats": {}, "agents": [{"id": 0, "path": [], "times": []}, {"id": 1, "path": [], "times": []}]}\n' >"$work/empty.sol"
    expect 0 "$TEAMTASK" verify "$work/moving.json" "$work/empty.sol"
    [ ! -e "$work/s.json" ] || fail "output written for a refused instance" ;;
  input_size_limit)
    # solve /dev/zero read without limit.
    TEAMTASK_MAX_INPUT_BYTES=100000 expect 2 "$TEAMTASK" solve /dev/zero --method sga
    grep -q "/dev/zero: cannot read: expected at most 100000 bytes (TEAMTASK_MAX_INPUT_BYTES), got more" "$work/out" || { cat "$work/out"; fail "/dev/zero not refused"; }
    "$TEAMTASK" generate --agents 3 --tasks 6 --out "$work/i.json" >/dev/null || fail generate
    TEAMTASK_MAX_INPUT_BYTES=100 expect 2 "$TEAMTASK" solve "$work/i.json" --method sga
    grep -q "i.json: cannot read: expected at most 100 bytes" "$work/out" || { cat "$work/out"; fail "large file not refused"; }
    TEAMTASK_MAX_INPUT_BYTES=100 expect 2 "$TEAMTASK" import --format top "$BENCHMARKS/top_chao/Set_21_234/p2.2.a.txt" --out "$work/x.json"
    TEAMTASK_MAX_INPUT_BYTES=lots expect 2 "$TEAMTASK" solve "$work/i.json" --method sga
    grep -q "TEAMTASK_MAX_INPUT_BYTES: expected a byte count >= 1" "$work/out" || { cat "$work/out"; fail "bad limit not refused"; }
    TEAMTASK_MAX_INPUT_BYTES=1000000 expect 0 "$TEAMTASK" solve "$work/i.json" --method sga ;;
  memory_linear_in_agents)
    # Peak memory was quadratic in the agents (450 MB for 10,000).
    command -v /usr/bin/time >/dev/null || { echo "no /usr/bin/time"; exit 0; }
    /usr/bin/time -f "%M" -o "$work/rss" "$TEAMTASK" generate --agents 10000 --tasks 100 --out "$work/g.json" >/dev/null || fail generate
    [ "$(cat "$work/rss")" -lt 200000 ] || fail "generate --agents 10000 peaked at $(cat "$work/rss") kB"
    /usr/bin/time -f "%M" -o "$work/rss" "$TEAMTASK" import --format toptw "$BENCHMARKS/optw_toptw/c_r_rc_100_100/c101.txt" --vehicles 10000 --out "$work/c.json" >/dev/null || fail import
    [ "$(cat "$work/rss")" -lt 200000 ] || fail "import --vehicles 10000 peaked at $(cat "$work/rss") kB"
    expect 0 "$TEAMTASK" solve "$work/c.json" --method sga --out "$work/s.json" ;;
  generate_moving_targets)
    # --moving F --target-speed LO:HI (docs/instances.md "Moving targets"): own stream, so
    # the static part is the --moving 0 instance; reproducible; bad values are one message, exit 2.
    for f in uniform clustered tight-windows heterogeneous return tethered; do
      tasks=12; [ "$f" = tethered ] && tasks=4
      "$TEAMTASK" generate --family "$f" --agents 4 --tasks $tasks --seed 5 --out "$work/s.json" >/dev/null || fail "generate $f"
      "$TEAMTASK" generate --family "$f" --agents 4 --tasks $tasks --seed 5 --moving 0 --out "$work/z.json" >/dev/null || fail "generate $f --moving 0"
      cmp -s "$work/s.json" "$work/z.json" || fail "$f: --moving 0 changed the file"
      "$TEAMTASK" generate --family "$f" --agents 4 --tasks $tasks --seed 5 --moving 0.5 --out "$work/m.json" >/dev/null || fail "generate $f --moving"
      "$TEAMTASK" generate --family "$f" --agents 4 --tasks $tasks --seed 5 --moving 0.5 --out "$work/m2.json" >/dev/null || fail "generate $f --moving"
      cmp -s "$work/m.json" "$work/m2.json" || fail "$f: two --moving runs differ"
      python3 - "$work/s.json" "$work/m.json" "$f-a4-t$tasks-s5-mv0.5" <<'PY' || fail "$f: moving instance content"
import json, sys
s, m = (json.load(open(f)) for f in sys.argv[1:3])
assert m["name"] == sys.argv[3], m["name"]
moving = [t for t in m["tasks"] if "vx" in t]
assert len(moving) == len(m["tasks"]) // 2, len(moving)
assert all(t["vz"] == 0 for t in moving)
assert m["x-generator"]["moving"] == 0.5
for t in m["tasks"]:
    for k in ("vx", "vy", "vz"):
        t.pop(k, None)
for d in (s, m):
    d.pop("name"); d.pop("x-generator")
assert s == m, "the static part differs"
PY
    done
    "$TEAMTASK" generate --agents 3 --tasks 10 --moving 1 --target-speed 2.5:3 --out "$work/r.json" >/dev/null || fail "--target-speed"
    python3 - "$work/r.json" <<'PY' || fail "speeds out of range"
import json, math, sys
d = json.load(open(sys.argv[1]))
assert d["name"] == "uniform-a3-t10-s1-mv1-ts2.5-3", d["name"]
for t in d["tasks"]:
    s = math.hypot(t["vx"], t["vy"])
    assert 2.5 - 1e-3 <= s <= 3 + 1e-3, s
PY
    for bad in "--moving 1.5" "--moving=-0.1" "--moving abc" "--moving nan" "--moving inf" \
               "--moving 0.5 --target-speed 5:2" "--moving 0.5 --target-speed 2" "--moving 0.5 --target-speed a:b" \
               "--moving 0.5 --target-speed=-1:2" "--target-speed 1:2" "--moving 0.5 --distance-round floor"; do
      # shellcheck disable=SC2086
      expect 2 "$TEAMTASK" generate --agents 3 --tasks 6 $bad --out "$work/x.json"
      [ "$(wc -l <"$work/out")" -eq 1 ] || { cat "$work/out"; fail "$bad: expected one message line"; }
      grep -q -- "--moving\|--target-speed" "$work/out" || { cat "$work/out"; fail "$bad: flag not named"; }
      [ ! -e "$work/x.json" ] || fail "$bad: output written despite the error"
    done
    grep -q "distance-round floor" "$work/out" || { cat "$work/out"; fail "rounding conflict not explained"; } ;;
  campaign_moving_block)
    # A config's `moving` block: instances with moving targets, results.csv moving_tasks
    # (teamtask-results/4); bad blocks exit 2 naming file and JSON path, writing nothing.
    # The methods' acceptance of moving targets is not assumed (exit 0 or 1).
    cat >"$work/m.json" <<'EOF2'
{"format": "teamtask-campaign/1", "name": "m",
 "instances": [{"family": "uniform", "agents": 2, "tasks": 4, "max_bundle": 2, "seeds": [1],
                "moving": {"fraction": [0, 0.5], "target_speed": [1, 3]}}],
 "methods": [{"method": "sga"}]}
EOF2
    "$TEAMTASK" campaign "$work/m.json" --out "$work/c" --quiet >"$work/out" 2>&1
    status=$?
    [ "$status" -le 1 ] || { cat "$work/out"; fail "campaign exited $status"; }
    python3 - "$work/c" <<'PY' || fail "results.csv moving_tasks"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/results.csv")))
assert json.load(open(sys.argv[1] + "/campaign.json"))["format"] == "teamtask-results/4"
by_name = {r["instance"]: r for r in rows}
assert set(by_name) == {"uniform-a2-t4-s1-L2-constant-full", "uniform-a2-t4-s1-mv0.5-ts1-3-L2-constant-full"}, set(by_name)
assert by_name["uniform-a2-t4-s1-L2-constant-full"]["moving_tasks"] == "0"
assert by_name["uniform-a2-t4-s1-mv0.5-ts1-3-L2-constant-full"]["moving_tasks"] == "2"
assert all(r["format"] == "teamtask-results/4" for r in rows)
PY
    sed 's/\[0, 0.5\]/[0, 1.5]/' "$work/m.json" >"$work/bad.json"
    expect 2 "$TEAMTASK" campaign "$work/bad.json" --out "$work/x"
    grep -q "bad.json: instances\[0\].moving.fraction\[1\]: expected a fraction of moving tasks in \[0, 1\], got 1.5" "$work/out" || { cat "$work/out"; fail "bad fraction not named"; }
    sed 's/\[1, 3\]/[3, 1]/' "$work/m.json" >"$work/bad.json"
    expect 2 "$TEAMTASK" campaign "$work/bad.json" --out "$work/x"
    grep -q "bad.json: instances\[0\].moving.target_speed: expected \[LO, HI\]" "$work/out" || { cat "$work/out"; fail "bad speed range not named"; }
    [ ! -e "$work/x" ] || fail "output written for a bad campaign file" ;;
  campaign_missions_report)
    # docs/campaign.md "Missions": a reduced missions campaign (every planner
    # of this build), rows never above their clairvoyant bound, a rerun runs
    # nothing, the report's Missions section loads in headless chromium with
    # one plot per family plus the gap plot; bad blocks exit 2.
    missions_config "$work/m.json"
    expect 0 "$TEAMTASK" campaign "$work/m.json" --out "$work/c" --jobs 2
    grep -q "^missions: " "$work/out" || { cat "$work/out"; fail "no missions summary"; }
    # This build's planners, from simulate's message for an unknown one (one line).
    expect 2 "$TEAMTASK" simulate "$work/none.json" --planner none --out "$work/none"
    planners=$(sed -n "s/.*--planner: expected one of \(.*\), got 'none'.*/\1/p" "$work/out" | tr -d ' ' | tr ',' '\n' | grep -c .)
    [ "$planners" -ge 1 ] || { cat "$work/out"; fail "no planner listed by simulate"; }
    python3 - "$work/c" "$planners" <<'PY' || fail "missions.csv"
import csv, json, os, sys
d, planners = sys.argv[1], int(sys.argv[2])
rows = list(csv.DictReader(open(d + "/missions.csv")))
assert len(rows) == 5 * planners, (len(rows), planners)
assert not os.path.exists(d + "/results.csv"), "instance rows in a missions-only campaign"
for r in rows:
    assert r["status"] == "ok" and r["format"] == "teamtask-missions/1", r
    assert r["bound"] != "" and r["bound_status"] in ("optimal", "feasible"), r
    b, z = float(r["bound"]), float(r["reward"])
    assert z <= b + 1e-6 * max(1, abs(b)), r
    assert abs(float(r["gap"]) - (b - z)) <= 1e-9 * max(1, b), r
    run = json.load(open(d + "/" + r["run_file"]))
    curve = run["reward_over_time"]
    assert curve["t"] == sorted(curve["t"]) and len(curve["t"]) == len(curve["reward"]), r
    assert abs((curve["reward"][-1] if curve["reward"] else 0) - float(r["service_reward"])) <= 1e-9 * max(1, b), r
PY
    cp "$work/c/missions.csv" "$work/before.csv"
    expect 0 "$TEAMTASK" campaign "$work/m.json" --out "$work/c"
    grep -q "0 to run" "$work/out" || { cat "$work/out"; fail "a finished campaign ran jobs again"; }
    cmp -s "$work/before.csv" "$work/c/missions.csv" || fail "a rerun changed missions.csv"
    expect 0 "$TEAMTASK" report "$work/c"
    grep -q "^## Missions" "$work/c/report.md" || fail "no Missions section"
    [ "$(grep -c "<svg" "$work/c/report.html")" -eq 4 ] || fail "expected 4 plots (3 families + gaps)"
    command -v chromium >/dev/null || fail "chromium is not installed (scripts/install-deps.sh installs it)"
    timeout 60 chromium --headless --no-sandbox --disable-gpu --dump-dom "file://$work/c/report.html" 2>/dev/null >"$work/dom.html" ||
      fail "chromium could not load report.html"
    [ "$(grep -o "<svg" "$work/dom.html" | wc -l)" -eq 4 ] || fail "chromium shows $(grep -o "<svg" "$work/dom.html" | wc -l) plots, expected 4"
    grep -q "Missions per family and planner" "$work/dom.html" || fail "no missions table in the page"
    # The preset is a valid config of its own.
    expect 0 "$TEAMTASK" campaign --print-preset missions
    cp "$work/out" "$work/preset.json"
    python3 -c 'import json,sys; d=json.load(open(sys.argv[1])); assert d["missions"] and "instances" not in d' "$work/preset.json" || fail "preset text"
    sed 's/"tethered", "agents": 4/"tethered", "agents": 4, "planners": ["psychic"]/' "$work/m.json" >"$work/bad.json"
    expect 2 "$TEAMTASK" campaign "$work/bad.json" --out "$work/x"
    grep -q "bad.json: missions\[1\].planners\[0\]: expected one of .*, got 'psychic'" "$work/out" || { cat "$work/out"; fail "bad planner not named"; }
    sed 's/"pop-up", "partitioned"/"pop-up", "nowhere"/' "$work/m.json" >"$work/bad.json"
    expect 2 "$TEAMTASK" campaign "$work/bad.json" --out "$work/x"
    grep -q "bad.json: missions\[0\].family: expected a scenario family" "$work/out" || { cat "$work/out"; fail "bad family not named"; }
    [ ! -e "$work/x" ] || fail "output written for a bad campaign file" ;;
  campaign_missions_mpi)
    # docs/campaign.md "Missions" on 2 MPI ranks: the same rows as one
    # process (runtime columns aside) and every job's file. Named *mpi* so
    # that the sanitizer run treats it like the other MPI tests.
    [ -n "${MPIEXEC:-}" ] || fail "no MPI launcher (MPIEXEC) in this build"
    missions_config "$work/m.json"
    expect 0 "$TEAMTASK" campaign "$work/m.json" --out "$work/c" --jobs 2
    OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 \
      expect 0 "$MPIEXEC" --oversubscribe -np 2 "$TEAMTASK" campaign "$work/m.json" --out "$work/mpi" --quiet
    # The runtime columns, found by name in the header.
    runtimes=$(head -1 "$work/c/missions.csv" | tr ',' '\n' | grep -nxE 'runtime_s|bound_runtime_s' | cut -d: -f1 | paste -sd,)
    cut -d, -f"$runtimes" --complement "$work/c/missions.csv" >"$work/a.csv"
    cut -d, -f"$runtimes" --complement "$work/mpi/missions.csv" >"$work/b.csv"
    cmp -s "$work/a.csv" "$work/b.csv" || { diff "$work/a.csv" "$work/b.csv" | head; fail "2-rank missions.csv differs"; }
    [ "$(ls "$work/mpi/missions" | wc -l)" -eq "$(ls "$work/c/missions" | wc -l)" ] || fail "2-rank run lost job files" ;;
  bad_fixture)
    fixture=$1; json_path=$2
    expect 2 "$TEAMTASK" solve "$TEST_DATA/bad/$fixture" --method sga --out "$work/s.json"
    grep -qF "$fixture" "$work/out" || { cat "$work/out"; fail "message does not name the file"; }
    grep -qF "$json_path" "$work/out" || { cat "$work/out"; fail "message does not name $json_path"; }
    [ "$(wc -l <"$work/out")" -eq 1 ] || { cat "$work/out"; fail "expected one message line"; }
    [ ! -e "$work/s.json" ] || fail "output written for bad input"
    [ -z "$(ls -A "$work" | grep -v '^out$')" ] || fail "temporary files left behind" ;;
  exact_moving_targets)
    # docs/exact.md "Moving targets": constant fuel solved and verified;
    # path fuel, and a rising reward for an agent that may serve a moving
    # target, refused with the reason (exit 2, nothing written).
    python3 - "$work" <<'PY'
import json, sys
agent = lambda i, x: {"id": i, "type": "a", "avail": 0, "x": x, "y": 0, "z": 0, "velocity": 10, "fuel": 0.01}
task = lambda i, x, **kw: dict({"id": i, "type": "t", "value": 10, "start": 0, "end": 1000, "duration": 1,
                                 "x": x, "y": 0, "z": 0, "discount": 0.001}, **kw)
base = {"format": "teamtask-instance/1", "name": "m", "max_bundle": 1, "fuel_model": "constant",
        "agents": [agent(1, 0), agent(0, 50)], "tasks": [task(5, 10, vx=-2, vy=1, vz=0), task(2, 20, vx=3, vy=0, vz=0)]}
def save(name, **changes):
    json.dump(dict(base, **changes), open(sys.argv[1] + "/" + name, "w"))
save("moving.json")
save("path.json", fuel_model="path")
save("rising.json", max_bundle=2, tasks=[task(5, 10, vx=-2, vy=1, vz=0), task(2, 20, score={"kind": "linear", "slope": -0.01})])
PY
    for m in exact lp-bound assignment; do
      expect 0 "$TEAMTASK" solve "$work/moving.json" --method $m --out "$work/$m.sol"
      expect 0 "$TEAMTASK" verify "$work/moving.json" "$work/$m.sol"
      expect 2 "$TEAMTASK" solve "$work/path.json" --method $m --out "$work/s.json"
      grep -q "path.json: fuel_model: method '$m' does not support the path fuel model with moving targets (task 2 moves)" "$work/out" || { cat "$work/out"; fail "$m: path fuel not refused"; }
    done
    for m in exact lp-bound; do
      expect 2 "$TEAMTASK" solve "$work/rising.json" --method $m --out "$work/s.json"
      grep -q "rising.json: tasks\[1\].score: method '$m' does not support task 2's linear (slope -0.01) score for agent 0, who may serve moving task 5" "$work/out" || { cat "$work/out"; fail "$m: rising reward not refused"; }
    done
    [ ! -e "$work/s.json" ] || fail "output written for a refused instance" ;;
  *) fail "unknown scenario $scenario" ;;
esac
echo "PASS: $scenario"
