#!/usr/bin/env bash
# The main job: the default campaign (every family and method; exact optima
# at small sizes, LP bounds at larger ones), every solution verified by the
# independent checker, then the report. Resumable: rerun to finish an
# interrupted run. Usage: scripts/main-job.sh [OUT_DIR] (default out/main)
set -euo pipefail
cd "$(dirname "$0")/.."
TEAMTASK=${TEAMTASK:-build/cli/teamtask}
OUT=${1:-out/main}
# A campaign that finds unverified or contradicted rows exits 1 after writing
# every result: the report is still written (it lists them), then that status.
status=0
"$TEAMTASK" campaign --preset default --out "$OUT" --jobs "$(nproc)" || status=$?
if [ "$status" -le 1 ]; then
  "$TEAMTASK" report --quiet "$OUT"  # the campaign already printed the summary
fi
exit "$status"
