#!/usr/bin/env bash
# The main job: the default campaign (every family and method; exact optima
# at small sizes, LP bounds at larger ones), every solution verified by the
# independent checker, then the report. Resumable: rerun to finish an
# interrupted run. Usage: scripts/main-job.sh [OUT_DIR] (default out/main)
set -euo pipefail
cd "$(dirname "$0")/.."
TEAMTASK=${TEAMTASK:-build/cli/teamtask}
OUT=${1:-out/main}
"$TEAMTASK" campaign --preset default --out "$OUT" --jobs "$(nproc)"
"$TEAMTASK" report --quiet "$OUT"  # the campaign already printed the summary
