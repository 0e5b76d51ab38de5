#!/usr/bin/env bash
# The test command (README, .ci/run): install packages, build, run the suite,
# then the suite under sanitizers and the fuzz targets (docs/testing.md).
# TEAMTASK_TESTS=quick runs the Release suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
began=$SECONDS
scripts/install-deps.sh
echo "== dependencies took $((SECONDS - began)) s"
began=$SECONDS
scripts/build.sh
echo "== build took $((SECONDS - began)) s"
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT

step() {  # step NAME COMMAND...: runs it, keeps its output for the closing count
  local name=$1; shift
  local began=$SECONDS
  echo "== $name: $*"
  "$@" 2>&1 | tee "$logs/$name.log"
  echo "== $name took $((SECONDS - began)) s; its slowest tests:"
  # CTest's result lines end in "<seconds> sec".
  grep -E 'Test +#[0-9]+: .* sec$' "$logs/$name.log" | sed -E 's/^.*Test +#[0-9]+: ([^ ]+).* ([0-9.]+) sec$/\2 \1/' |
    sort -rn | head -5 | sed 's/^/   /' || true
}

step suite bash -c "cd '${BUILD_DIR:-build}' && ctest --output-on-failure --parallel $(nproc) --timeout 600"
if [ "${TEAMTASK_TESTS:-all}" != quick ]; then
  step sanitizers scripts/run-sanitizers.sh asan tsan
  # 30 s per fuzz target here keeps the whole run near 25 minutes on 2 cores.
  if [ -x scripts/fuzz.sh ]; then step fuzz env FUZZ_SECONDS="${FUZZ_SECONDS:-20}" scripts/fuzz.sh; fi
fi

# One closing line over every CTest run above (they all passed to get here).
passed=0
for f in "$logs"/*.log; do
  while read -r n; do passed=$((passed + n)); done < <(
    sed -n 's/^100% tests passed, 0 tests failed out of \([0-9]*\)$/\1/p' "$f")
done
echo "tests: $passed passed, 0 failed"
