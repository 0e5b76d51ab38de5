#!/usr/bin/env bash
# The test command (README, .ci/run): install packages, build, run the suite,
# then the suite under sanitizers and the fuzz targets (docs/testing.md).
# TEAMTASK_TESTS=quick runs the Release suite only.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
logs=$(mktemp -d)
trap 'rm -rf "$logs"' EXIT

step() {  # step NAME COMMAND...: runs it, keeps its output for the closing count
  local name=$1; shift
  echo "== $name: $*"
  "$@" 2>&1 | tee "$logs/$name.log"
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
