#!/usr/bin/env bash
# Side-by-side check that two teamtask binaries give identical CBBA results
# (docs/cbba.md, "Scale": plans, times, rounds, messages, bytes, decisions,
# additions, stale releases, objective; only stats.runtime_s may differ).
#
#   scripts/cbba-compare.sh OLD_TEAMTASK NEW_TEAMTASK [WORKDIR]
#
# OLD is typically main's binary built in a separate directory, NEW the one
# under test. Instances are generated with NEW (the generator is not what is
# compared) over the comparison set of docs/cbba.md: every family x full,
# line, ring, star, tree and range networks x several sizes, 1 and 2
# threads, `path` fuel with bid warping, --no-stale-release,
# --record-insertions, the mit profile, the port model (fuel 0, L_t = N_t),
# long windows, moving targets, floored legs and a run stopped by
# --max-rounds. Prints one line per difference and the number of runs
# compared; exits 1 when any run differs.
set -euo pipefail

old=$1
new=$2
work=${3:-$(mktemp -d)}
mkdir -p "$work"
runs=0
diffs=0

# solve INSTANCE TAG ARGS...: runs both binaries, compares their JSON.
solve() {
  local inst=$1 tag=$2
  shift 2
  "$old" solve "$inst" --method cbba "$@" --out "$work/$tag.old.json" >/dev/null
  "$new" solve "$inst" --method cbba "$@" --out "$work/$tag.new.json" >/dev/null
  runs=$((runs + 1))
  if ! cmp -s <(jq -S 'del(.stats.runtime_s)' "$work/$tag.old.json") \
              <(jq -S 'del(.stats.runtime_s)' "$work/$tag.new.json"); then
    echo "DIFF $tag ($inst $*)"
    diffs=$((diffs + 1))
  fi
}

# gen TAG ARGS...: an instance generated with NEW into $work/TAG.json.
gen() {
  local tag=$1
  shift
  "$new" generate "$@" --out "$work/$tag.json" >/dev/null
}

families="uniform clustered tight-windows heterogeneous return tethered"
networks="full line ring star tree range:400"
sizes="5:20 10:40 25:120"
seeds=${SEEDS:-3}  # e.g. SEEDS="3 4 5" for more runs
for seed in $seeds; do
for f in $families; do
  for net in $networks; do
    # tethered: one task per agent (the family's rule).
    sz=$sizes
    [ "$f" = tethered ] && sz="5:5 10:10 25:25"
    for size in $sz; do
      na=${size%%:*}
      nt=${size##*:}
      tag="$f-${net/:/}-$na-$nt-s$seed"
      # range networks may come out disconnected (cbba refuses them): skip those.
      gen "$tag" --family "$f" --agents "$na" --tasks "$nt" --seed "$seed" --network "$net" || continue
      if ! "$new" solve "$work/$tag.json" --method cbba --out /dev/null >/dev/null 2>&1; then
        continue
      fi
      solve "$work/$tag.json" "$tag-t1"
      solve "$work/$tag.json" "$tag-t2" --threads 2
    done
  done
done
done

# Options and variants on a few shapes.
for net in full ring tree; do
  for seed in 1 2; do
    base="u-$net-$seed"
    gen "$base" --family uniform --agents 12 --tasks 60 --seed "$seed" --network "$net"
    solve "$work/$base.json" "$base-nostale" --no-stale-release
    solve "$work/$base.json" "$base-rec" --record-insertions
    solve "$work/$base.json" "$base-max3" --max-rounds 3
    gen "$base-path" --family uniform --agents 12 --tasks 60 --seed "$seed" --network "$net" --fuel-model path
    solve "$work/$base-path.json" "$base-path-warp" --bid-warping
    solve "$work/$base-path.json" "$base-path-warp-t2" --bid-warping --threads 2
    solve "$work/$base-path.json" "$base-path"
    gen "$base-mit" --family uniform --agents 12 --tasks 60 --seed "$seed" --network "$net" --profile mit
    solve "$work/$base-mit.json" "$base-mit"
    gen "$base-mov" --family uniform --agents 12 --tasks 60 --seed "$seed" --network "$net" --moving 0.5
    solve "$work/$base-mov.json" "$base-mov"
    solve "$work/$base-mov.json" "$base-mov-t2" --threads 2
    gen "$base-floor" --family uniform --agents 12 --tasks 60 --seed "$seed" --network "$net" \
      --distance-round floor --distance-decimals 0
    solve "$work/$base-floor.json" "$base-floor"
    # Long windows: every task window [0, 3600] s.
    jq '(.tasks[]) |= (.start = 0 | .end = 3600)' "$work/$base.json" >"$work/$base-long.json"
    solve "$work/$base-long.json" "$base-long"
    solve "$work/$base-long.json" "$base-long-t2" --threads 2
    # The port model: mit profile, fuel 0, L_t = N_t.
    gen "$base-port" --family uniform --agents 12 --tasks 40 --seed "$seed" --network "$net" \
      --profile mit --max-bundle 40
    jq '(.agents[]) |= (.fuel = 0)' "$work/$base-port.json" >"$work/$base-port0.json"
    solve "$work/$base-port0.json" "$base-port0"
    solve "$work/$base-port0.json" "$base-port0-t2" --threads 2
  done
done

# The scale instances of docs/cbba.md at their own sizes.
gen scale-100x200 --agents 100 --tasks 200 --seed 1 --max-bundle 4
solve "$work/scale-100x200.json" scale-100x200
jq '(.tasks[]) |= (.start = 0 | .end = 3600)' "$work/scale-100x200.json" >"$work/scale-100x200-long.json"
solve "$work/scale-100x200-long.json" scale-100x200-long
solve "$work/scale-100x200-long.json" scale-100x200-long-t2 --threads 2
gen scale-port --agents 40 --tasks 80 --seed 1 --profile mit --max-bundle 80
jq '(.agents[]) |= (.fuel = 0)' "$work/scale-port.json" >"$work/scale-port0.json"
solve "$work/scale-port0.json" scale-port0

echo "compared $runs runs, $diffs differ ($work)"
[ "$diffs" -eq 0 ]
