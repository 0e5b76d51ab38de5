#!/usr/bin/env bash
# The main job (README): install packages, build, then run the default
# campaign: generate every family, solve with each method, verify every
# solution independently and print a table; results go to out/main/.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
exec scripts/main-job.sh "${1:-out/main}"
