#!/usr/bin/env bash
# The hw commands end to end: exit codes and key lines of output. Usage: hw_cli_test.sh PHOTOMODEL SOURCE_DIR
set -u
bin=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
expect() {  # expect CODE PATTERN -- command...
  local code=$1 pattern=$2
  shift 3
  local out
  out=$("$@" 2>&1)
  local rc=$?
  if [ "$rc" -ne "$code" ] || ! grep -qE "$pattern" <<<"$out"; then
    echo "FAIL (exit $rc, expected $code; pattern '$pattern'): $*"
    echo "$out" | tail -5
    fail=1
  fi
}
data=$src/tests/data/opencv-stereo-calib
expect 0 'stereo RMS +0\.[0-9]+ px' -- "$bin" calibrate --list "$data/stereo_calib.xml" --pattern 9x6 --square-mm 25 --out "$tmp/rig.json"
expect 0 'pairs used +13 of 13' -- "$bin" calibrate --left "$data/left*.jpg" --right "$data/right*.jpg" --out "$tmp/rig2.json"
expect 2 'expected COLUMNSxROWS' -- "$bin" calibrate --list "$data/stereo_calib.xml" --pattern 9by6 --out "$tmp/x.json"
expect 2 'matches no file' -- "$bin" calibrate --left "$tmp/none*.png" --right "$data/right*.jpg" --out "$tmp/x.json"
# Hand-eye: the CLI path on real board images (the joint angles are invented, so the result is
# meaningless and must be flagged by the scatter warning; hand_eye_test checks the accuracy).
python3 - "$data" "$tmp/views.json" <<'PY'
import glob, json, sys
images = sorted(glob.glob(sys.argv[1] + "/left*.jpg"))
views = [{"image": p, "joints_deg": [5 * i, 30, 0, 60, 3 * i, 90, 10 * i]} for i, p in enumerate(images)]
json.dump({"format": "photomodel.hand_eye_views", "version": 1, "views": views}, open(sys.argv[2], "w"))
PY
expect 0 'views used +13' -- "$bin" calibrate --hand-eye "$tmp/views.json" --rig "$tmp/rig.json" --out "$tmp/pa10.json"
expect 0 'scatters by' -- "$bin" calibrate --hand-eye "$tmp/views.json" --rig "$tmp/rig.json" --out "$tmp/pa10.json"
expect 0 'left camera' -- "$bin" arm fk --config "$tmp/pa10.json" --rig "$tmp/rig.json" --joints-deg 0,30,0,60,0,90,0
# A regular file: input files must be (engine/input_file.h), so <(...) would be refused as a FIFO.
echo '{"format": "photomodel.hand_eye_views", "version": 1, "views": [{"image": "a.png"}]}' > "$tmp/views.json"
expect 2 'views\[0\]: expected exactly one of' -- "$bin" calibrate --hand-eye "$tmp/views.json" --rig "$tmp/rig.json" --out "$tmp/x.json"
expect 2 'method "tsia"' -- "$bin" calibrate --hand-eye "$tmp/views.json" --rig "$tmp/rig.json" --method tsia --out "$tmp/x.json"
expect 0 'flange in world +position \(0\.00, 0\.00, 1317\.00\)' -- "$bin" arm fk --joints-deg 0,0,0,0,0,0,0
expect 0 'left camera' -- "$bin" arm fk --joints-deg 0,30,0,60,0,90,0 --rig "$tmp/rig.json"
# The simulated arm runs the driver through the simulated controller: S2 20 deg at half speed is
# a 0.827 s trapezoid, 413 velocity commands plus the braked first and last ones.
expect 0 'reached after 415 cycles, 0\.828 s' -- "$bin" arm move --simulate --joints-deg 0,20,0,0,0,0,0 --speed 0.5
expect 0 'reached after' -- "$bin" arm move --simulate --start-brake-release --joints-deg 5,0,0,0,0,0,0
expect 2 'joint 4 target 150\.000 deg outside \[-137\.0, 137\.0\]' -- "$bin" arm move --simulate --joints-deg 0,0,0,150,0,0,0
expect 2 'speed fraction must be in \(0, 1\]' -- "$bin" arm move --simulate --joints-deg 0,10,0,0,0,0,0 --speed 0
expect 0 'arm +0x0004 100 V power output on' -- "$bin" arm status --simulate
expect 0 '0x0FF0  communication timeout' -- "$bin" arm status --table
expect 0 'servo off, brakes on' -- "$bin" arm clear-alarm --simulate
expect 2 'exactly one of --simulate and --arcnet' -- "$bin" arm status
# A hand pose (z axis down, 500 mm out, 400 mm up): inverse kinematics, then the move.
echo '{"rotation": [[1,0,0],[0,-1,0],[0,0,-1]], "translation_mm": [500, 0, 400]}' > "$tmp/hand.json"
expect 0 'hand in world +position \(500\.0[0-9], -?0\.0[0-9], (399\.9[0-9]|400\.0[0-9])\) mm, z axis \(-?0\.0000, -?0\.0000, -1\.0000\)' -- "$bin" arm move --simulate --hand-pose "$tmp/hand.json" --speed 0.5
echo '{"rotation": [[1,0,0],[0,-1,0],[0,0,-1]], "translation_mm": [3000, 0, 400]}' > "$tmp/far.json"
expect 2 'no joint angles within the limits reach the hand pose' -- "$bin" arm move --simulate --hand-pose "$tmp/far.json"
expect 2 'expected 7 comma-separated' -- "$bin" arm fk --joints-deg 1,2
expect 2 'cannot open' -- "$bin" capture-test --live "images:$tmp/l_%02d.png,images:$tmp/r_%02d.png"
exit $fail
