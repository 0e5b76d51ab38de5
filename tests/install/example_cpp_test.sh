#!/usr/bin/env bash
# install.example_cpp: BUILD SOURCE CXX [PYTHON PYTHON_SITE]
# Installs BUILD into a temporary prefix and builds examples/cpp against it,
# once through the CMake package and once through pkg-config, runs both (on a
# generated instance and on an instance file), and imports the Python module
# from the prefix when it is built.
set -euo pipefail
build=$1 source=$2 cxx=$3 python=${4:-} site=${5:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" >"$work/install.log" || { cat "$work/install.log"; fail "cmake --install"; }
for f in bin/teamtask include/teamtask/teamtask.hpp include/teamtask/version.hpp \
         include/teamtask/model/problem.hpp include/teamtask/solvers/registry.hpp \
         lib/cmake/teamtask/teamtaskConfig.cmake lib/pkgconfig/teamtask.pc; do
  [ -e "$prefix/$f" ] || fail "not installed: $f"
done
"$prefix/bin/teamtask" --version | grep -q '^teamtask [0-9]' || fail "installed teamtask --version"

# The CMake package: find_package(teamtask CONFIG REQUIRED) -> teamtask::teamtask.
cmake -S "$source/examples/cpp" -B "$work/example" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix" >"$work/configure.log" 2>&1 ||
  { cat "$work/configure.log"; fail "configuring examples/cpp against the prefix"; }
cmake --build "$work/example" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "building examples/cpp"; }
# It must use the installed headers, not the source tree's.
if grep -rq -- "-I$source" "$work/example/build.ninja"; then fail "examples/cpp compiled with the source tree's headers"; fi

check_output() {  # check_output FILE: both methods verified, an objective each
  for m in sga cbba; do
    grep -Eq "^$m: status [a-z_]+, objective [0-9.e+-]+, verified yes$" "$1" ||
      { cat "$1"; fail "$m not solved and verified"; }
  done
}
"$work/example/solve_example" >"$work/generated.out" || { cat "$work/generated.out"; fail "solve_example exit $?"; }
check_output "$work/generated.out"
"$prefix/bin/teamtask" generate --family clustered --agents 3 --tasks 9 --seed 4 --out "$work/inst.json" >/dev/null
"$work/example/solve_example" "$work/inst.json" >"$work/file.out" || { cat "$work/file.out"; fail "solve_example inst.json"; }
check_output "$work/file.out"
grep -q "clustered-a3-t9-s4" "$work/file.out" || fail "solve_example did not read the instance file"
# The same objective as the installed CLI's.
cli=$("$prefix/bin/teamtask" solve "$work/inst.json" --method cbba | "${python:-python3}" -c \
  'import json,sys; print(json.load(sys.stdin)["objective"])')
lib=$(sed -n 's/^cbba: status [a-z_]*, objective \([^,]*\),.*/\1/p' "$work/file.out")
"${python:-python3}" -c "import sys; a, b = float('$cli'), float('$lib'); sys.exit(0 if abs(a - b) <= 1e-4 * max(1, abs(a)) else 1)" ||
  fail "cbba objective $lib (library) differs from $cli (CLI)"
# A bad instance: the CLI's message, exit 2.
echo '{"format": "teamtask-instance/1"}' >"$work/bad.json"
set +e
"$work/example/solve_example" "$work/bad.json" 2>"$work/bad.err"; status=$?
set -e
[ "$status" -eq 2 ] || fail "bad instance: exit $status, expected 2"
grep -q "bad.json" "$work/bad.err" || { cat "$work/bad.err"; fail "bad instance: message names no file"; }

# pkg-config.
export PKG_CONFIG_PATH="$prefix/lib/pkgconfig"
# shellcheck disable=SC2046
"$cxx" -O1 -o "$work/solve_pc" "$source/examples/cpp/solve_example.cpp" $(pkg-config --cflags --libs teamtask) ||
  fail "building examples/cpp with pkg-config --cflags --libs teamtask"
"$work/solve_pc" >"$work/pc.out" || { cat "$work/pc.out"; fail "pkg-config build exit $?"; }
check_output "$work/pc.out"

# The Python module from the prefix.
if [ -n "$site" ]; then
  out=$(cd "$work" && PYTHONPATH="$prefix/$site" "$python" -c \
    'import teamtask, sys; p = teamtask.generate(agents=3, tasks=6); s = teamtask.solve(p, "sga"); print(teamtask.__file__, teamtask.verify(p, s).ok)')
  case "$out" in
    "$prefix/$site/teamtask/__init__.py True") ;;
    *) fail "python import from the prefix: $out" ;;
  esac
fi
echo "install.example_cpp: ok"
