#!/usr/bin/env bash
# The repository stands alone: no tracked file may name a path outside it
# (a sibling checkout, the machine's work folders) nor read the benchmarks
# from anywhere but data/benchmarks. Usage: self_contained_test.sh REPO_ROOT
set -euo pipefail
root=${1:?usage: self_contained_test.sh REPO_ROOT}
cd "$root"

if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files --cached --others --exclude-standard)
else  # an exported tree: every regular file but build folders
  mapfile -t files < <(find . -type f -not -path './build*' -not -path './.git/*' | sed 's#^\./##')
fi
[ ${#files[@]} -gt 0 ] || { echo "FAIL: no files found under $root"; exit 1; }

# Paths that climb out of the repository root or name the work machine's
# folders. The benchmark data itself (data/benchmarks) is text from elsewhere
# and is not scanned; this test file names the patterns, so it is skipped too.
pattern='\.\./shared|\.\./\.\./shared|/work/|shared/(SPEC|STYLE|DEPENDENCIES|benchmarks|seed)'
fail=0
scan=()
for f in "${files[@]}"; do
  case "$f" in
    data/benchmarks/*|tests/repo/self_contained_test.sh) continue ;;
  esac
  [ -f "$f" ] && scan+=("$f")
done
if hits=$(printf '%s\0' "${scan[@]}" | xargs -0 grep -nIHE "$pattern" 2>/dev/null); then
  while IFS= read -r line; do echo "outside path: $line"; done <<<"$hits"
  fail=1
fi
[ -d data/benchmarks/optw_toptw ] && [ -d data/benchmarks/top_chao ] ||
  { echo "FAIL: data/benchmarks/{optw_toptw,top_chao} missing"; fail=1; }
if [ $fail -ne 0 ]; then echo "FAIL: the repository refers outside itself"; exit 1; fi
echo "ok: ${#files[@]} files refer only to the repository"
