#!/usr/bin/env bash
# The main job: the paper's illumination experiment (12 cloths x fluorescent/LED x 100-1300 lx, 10
# GA trials per condition) on the built-in simulated dataset, ending in a report. Resumable: run it
# again after an interruption and it continues where it stopped.
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-runs/paper_illumination}
pm=build/release/apps/photomodel/photomodel
if [ -d "$out" ] && [ -n "$(ls -A "$out" 2>/dev/null)" ]; then
  "$pm" run experiments/paper_illumination.json --out "$out" --resume
else
  "$pm" run experiments/paper_illumination.json --out "$out"
fi
echo "main job: open $out/report/index.html (or read $out/report/report.md)"
