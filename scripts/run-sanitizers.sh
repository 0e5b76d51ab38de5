#!/usr/bin/env bash
# The suite under sanitizers (docs/testing.md), in Debug builds so that the
# assert()s the docs promise are compiled in:
#   asan: AddressSanitizer + UndefinedBehaviorSanitizer, the whole suite;
#   tsan: ThreadSanitizer, the tests that run CBBA with threads.
# Usage: scripts/run-sanitizers.sh [asan] [tsan]   (default: both)
# Build folders: build-asan, build-tsan (BUILD_ROOT overrides the parent).
# Any sanitizer report fails the run (halt_on_error, no recovery).
# -g1: line tables only, enough for the file:line of every frame in a report.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
BUILD_ROOT=${BUILD_ROOT:-.}
JOBS=$(nproc)
kinds=("$@")
[ ${#kinds[@]} -eq 0 ] && kinds=(asan tsan)

configure() {  # configure DIR SANITIZERS
  cmake -S . -B "$1" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG="-g1 -O1" \
    -DTEAMTASK_SANITIZE="$2" -DTEAMTASK_BUILD_BENCH=OFF -DTEAMTASK_WERROR=ON \
    ${CMAKE_EXTRA:-} >/dev/null
}

for kind in "${kinds[@]}"; do
  case "$kind" in
    asan)
      dir="$BUILD_ROOT/build-asan"
      configure "$dir" address,undefined
      began=$SECONDS
      cmake --build "$dir" --parallel "$JOBS"
      echo "== asan build took $((SECONDS - began)) s"
      # Leaks inside MPI, hwloc and MUMPS' run-time are theirs: scripts/lsan.supp.
      export ASAN_OPTIONS="abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1"
      export LSAN_OPTIONS="suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0"
      export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
      # Fewer micro-instances in the randomised cross-checks: same code paths.
      export TEAMTASK_MICRO_COUNT=${TEAMTASK_MICRO_COUNT:-200}
      (cd "$dir" && ctest --output-on-failure --parallel "$JOBS" --timeout 900 -E 'mpi')
      # MPI's run-time leaks from plugins it loads and unloads (dlopen), which
      # leave no module name to suppress: the MPI tests run without LeakSanitizer.
      (cd "$dir" && ASAN_OPTIONS="$ASAN_OPTIONS:detect_leaks=0" \
        ctest --output-on-failure --timeout 900 -R 'mpi')
      ;;
    tsan)
      dir="$BUILD_ROOT/build-tsan"
      configure "$dir" thread
      cmake --build "$dir" --parallel "$JOBS" --target test_cbba
      export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1"
      (cd "$dir" && ctest --output-on-failure --timeout 900 -R 'CbbaThreads')
      ;;
    *) echo "run-sanitizers: unknown kind '$kind' (expected asan or tsan)" >&2; exit 2 ;;
  esac
done
