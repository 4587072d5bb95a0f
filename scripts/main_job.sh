#!/usr/bin/env bash
# The main job: the paper's illumination experiment (12 cloths x fluorescent/LED x 100-1300 lx, 10
# GA trials per condition) on the built-in simulated dataset, ending in a report. Resumable: run it
# again after an interruption and it continues where it stopped. A run directory left by an older
# version of the spec or the simulator is kept under a dated name and the job starts afresh.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/paper_illumination}
pm=build/release/apps/photomodel/photomodel
spec=experiments/paper_illumination.json
if [ -d "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  log=$(mktemp)
  trap 'rm -f "$log"' EXIT
  status=0
  "$pm" run "$spec" --out "$out" --resume 2> >(tee "$log" >&2) || status=$?
  wait  # for tee
  if [ "$status" -ne 0 ]; then
    if grep -q "differs from the one this run was started with" "$log"; then
      kept="$out.$(date -u +%Y%m%dT%H%M%SZ)"
      mv "$out" "$kept"
      echo "main job: $out was a run of another spec or dataset; kept it as $kept, starting afresh" >&2
      "$pm" run "$spec" --out "$out"
    else
      exit "$status"
    fi
  fi
else
  "$pm" run "$spec" --out "$out"
fi
echo "main job: open $out/report/index.html (or read $out/report/report.md)"
