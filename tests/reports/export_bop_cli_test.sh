#!/usr/bin/env bash
# photomodel export-bop on the command line: exit 0 and the files on a run directory with rig.json
# and models/; exit 2 naming the file or option for a missing run directory, a missing rig.json
# and a dataset name the BOP toolkit would split. (The content is checked by reports_tests.)
# Usage: export_bop_cli_test.sh PHOTOMODEL
set -euo pipefail
pm=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

expect_exit2() {  # expect_exit2 TEXT COMMAND...: exit 2 and TEXT in stderr
  local text=$1 status=0
  shift
  "$@" >"$tmp/out" 2>"$tmp/err" || status=$?
  [ "$status" -eq 2 ] || { echo "FAIL: exit $status, not 2: $*"; cat "$tmp/err"; exit 1; }
  grep -qF -- "$text" "$tmp/err" || { echo "FAIL: no \"$text\" in: $(cat "$tmp/err")"; exit 1; }
}

"$pm" export-bop --help | grep -qF "usage: photomodel export-bop [OPTIONS] RUN_DIR" ||
  { echo "FAIL: --help does not show the usage"; exit 1; }
expect_exit2 "missing argument RUN_DIR" "$pm" export-bop
expect_exit2 "$tmp/none" "$pm" export-bop "$tmp/none"

# A run directory as docs/run_directory.md describes it: two trials of one frame, a model, a rig.
run="$tmp/run"
mkdir -p "$run/models"
cat >"$run/models/No.2.json" <<'JSON'
{"format": "photomodel.model", "version": 1, "background_hue_deg": 120, "mm_per_px": 1,
 "points": [{"x_mm": -50, "y_mm": -30, "hue_deg": 200, "in": true},
            {"x_mm": 50, "y_mm": 30, "hue_deg": 200, "in": true},
            {"x_mm": 70, "y_mm": 0, "hue_deg": 120, "in": false}]}
JSON
echo '{"name": "cli-test", "seed": 1}' >"$run/spec.resolved.json"
for t in 0 1; do
  printf '{"trial_id": "No.2/led/700lx/r0/t%d", "cloth": "No.2", "light_source": "led", "lux": 700, "repeat": 0, "trial": %d, "best_pose": {"x_mm": %d, "y_mm": 0, "z_mm": 690, "e1": 0, "e2": 0, "e3": 0}, "fitness": 0.%d, "ground_truth": {"x_mm": 0, "y_mm": 0, "z_mm": 690, "e1": 0, "e2": 0, "e3": 0}, "wall_seconds": 1.5}\n' \
    "$t" "$t" "$t" "$((t + 5))" >>"$run/trials.jsonl"
done
expect_exit2 "rig.json" "$pm" export-bop "$run"
cat >"$run/rig.json" <<'JSON'
{"format": "photomodel.rig", "version": 1,
 "left": {"camera": {"width": 640, "height": 480, "fx": 1000, "fy": 1000, "cx": 320, "cy": 240},
          "camera_from_hand": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation_mm": [0, 0, 0]}},
 "right": {"camera": {"width": 640, "height": 480, "fx": 1000, "fy": 1000, "cx": 320, "cy": 240},
           "camera_from_hand": {"rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]], "translation_mm": [-60, 0, 0]}}}
JSON
expect_exit2 "--dataset" "$pm" export-bop "$run" --dataset my_data

"$pm" export-bop "$run" --out "$tmp/bop" >"$tmp/out"
for f in clitest/camera.json clitest/test_targets_bop19.json clitest/models/obj_000001.ply \
         clitest/models_eval/models_info.json clitest/test/000001/scene_gt.json \
         results/photomodel-default_clitest-test.csv \
         results/photomodel-default-trial1_clitest-test.csv result_files.csv; do
  [ -s "$tmp/bop/$f" ] || { echo "FAIL: $f not written"; cat "$tmp/out"; exit 1; }
done
# The best trial (1: fitness 0.6, x 1 mm) with both trials' time.
grep -qx "1,0,1,0.6,1 0 0 0 1 0 0 0 1,1 0 690,3" "$tmp/bop/results/photomodel-default_clitest-test.csv" ||
  { echo "FAIL: best-trial row"; cat "$tmp/bop/results/photomodel-default_clitest-test.csv"; exit 1; }
echo "ok: export-bop exits 0 with its files, and 2 naming what is wrong"
