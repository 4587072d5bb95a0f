#!/usr/bin/env bash
# Lens distortion end to end through the CLI (issue 13): an OpenCV calibration with OpenCV's
# 8-coefficient rational model and the real sample calibration (tests/data) -> rig-import (every
# coefficient kept) -> render through the distorted rig -> model -> fitness, estimate, and a run
# on a simulated dataset seen through it. Before the fix each of fitness, estimate and run exited 1
# on OpenCV's "dst.data != src.data" assertion.
set -u
bin="$1"
source_dir="$2"
source "$(dirname "$0")/cli_lib.sh"

# The extrinsics of both rigs: parallel cameras 120 mm apart (OpenCV's R, T).
extrinsics() {
  cat <<'YML'
R: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 1., 0., 0., 0., 1., 0., 0., 0., 1. ]
T: !!opencv-matrix
   rows: 3
   cols: 1
   dt: d
   data: [ -120., 0., 0. ]
YML
}

cat > "$work/rational.yml" <<'YML'
%YAML:1.0
M1: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 750., 0., 319.5, 0., 750., 239.5, 0., 0., 1. ]
D1: !!opencv-matrix
   rows: 1
   cols: 8
   dt: d
   data: [ 0.9, -0.3, 0.001, -0.0008, 0.05, 0.8, -0.2, 0.06 ]
M2: !!opencv-matrix
   rows: 3
   cols: 3
   dt: d
   data: [ 750., 0., 319.5, 0., 750., 239.5, 0., 0., 1. ]
D2: !!opencv-matrix
   rows: 1
   cols: 8
   dt: d
   data: [ 0.85, -0.25, -0.0005, 0.0011, 0.04, 0.75, -0.18, 0.05 ]
YML
extrinsics >> "$work/rational.yml"
expect_exit 0 "wrote" "rig-import of an 8-coefficient calibration" \
  "$bin" rig-import "$work/rational.yml" --out "$work/rational_rig.json"
python3 - "$work/rational_rig.json" <<'PY' && pass "rig keeps all 8 coefficients" || fail "rig keeps all 8 coefficients"
import json, sys
rig = json.load(open(sys.argv[1]))
assert rig["left"]["camera"]["distortion"] == [0.9, -0.3, 0.001, -0.0008, 0.05, 0.8, -0.2, 0.06], rig["left"]
assert len(rig["right"]["camera"]["distortion"]) == 8
PY
sed 's/cols: 8/cols: 7/; s/0.8, -0.2, 0.06 ]/0.8, -0.2 ]/; s/0.75, -0.18, 0.05 ]/0.75, -0.18 ]/' "$work/rational.yml" > "$work/seven.yml"
expect_exit 2 "7 distortion coefficients" "rig-import refuses 7 coefficients" \
  "$bin" rig-import "$work/seven.yml" --out "$work/seven_rig.json"

# The real sample calibration (k1 = +0.30, k2 = -1.04): the hand frame is the left camera.
{ echo "%YAML:1.0"; extrinsics; } > "$work/extrinsics.yml"
expect_exit 0 "wrote" "rig-import of the real sample calibration" \
  "$bin" rig-import "$source_dir/tests/data/opencv-stereo-calib/intrinsics.yml" "$work/extrinsics.yml" \
  --out "$work/real_rig.json"

pose=60,10,690,0,0,0.2
for rig in rational real; do
  expect_exit 0 "wrote" "render through the $rig rig" \
    "$bin" render --rig "$work/${rig}_rig.json" --pose $pose --out-dir "$work/$rig"
  expect_exit 0 "S_in points" "model ($rig)" "$bin" model --background "$work/$rig/model_background.png" \
    --cloth "$work/$rig/model_cloth.png" --model-camera "$work/$rig/model_camera.json" \
    --out "$work/$rig/model.json"
  inputs=(--model "$work/$rig/model.json" --rig "$work/${rig}_rig.json" --left "$work/$rig/left.png"
          --right "$work/$rig/right.png")
  expect_exit 0 '"f_left"' "fitness ($rig)" "$bin" fitness "${inputs[@]}" --pose $pose
  "$bin" fitness "${inputs[@]}" --pose $pose > "$work/$rig/fitness.json" 2>&1
  python3 - "$work/$rig/fitness.json" <<'PY' && pass "F at the truth is high ($rig)" || fail "F at the truth is high ($rig)"
import json, sys
text = open(sys.argv[1]).read()
doc = json.loads(text)
results = doc["results"] if isinstance(doc, dict) and "results" in doc else doc
f = results[0]["f"] if isinstance(results, list) else results["f"]
assert f > 1.0, f"F at the truth {f}"
PY
  expect_exit 0 "F at truth" "estimate ($rig)" "$bin" estimate "${inputs[@]}" --seed 3 --truth $pose
done

# A run on a simulated dataset seen through the distorted rig.
cat > "$work/spec.json" <<JSON
{
  "name": "distorted",
  "dataset": {"simulate": {"cloths": ["No.2"], "lux": [1000], "rig": "$work/real_rig.json"}},
  "conditions": {"cloths": "all", "light_sources": ["fluorescent"], "lux": "all"},
  "model": {"reference": {"light_source": "fluorescent", "lux": 1000}},
  "optimizer": {"kind": "ga", "population": 30, "max_generations": 20},
  "trials": 2,
  "seed": 7
}
JSON
expect_exit 0 "" "run on a dataset seen through the real rig" \
  "$bin" run "$work/spec.json" --out "$work/run" --quiet
[ "$(wc -l < "$work/run/trials.jsonl" 2>/dev/null)" = "2" ] && pass "run recorded 2 trials" || fail "run recorded 2 trials"

if [ "$failures" -ne 0 ]; then echo "$failures distortion CLI check(s) failed"; exit 1; fi
echo "all distortion CLI checks passed"
