#!/usr/bin/env bash
# End-to-end checks of the photomodel CLI: render -> model -> fitness -> estimate -> scan, --help on
# every command, and exit code 2 with a clear message on bad input.
set -u
bin="$1"
source "$(dirname "$0")/cli_lib.sh"

# Every command has --help, and its usage line names its positional arguments (issue 13).
while read -r cmd usage; do
  expect_exit 0 "usage: photomodel $cmd [OPTIONS]${usage:+ $usage}" "$cmd --help" "$bin" "$cmd" --help
  # ... and `photomodel --help` lists it.
  "$bin" --help | grep -qE "^  $cmd " && pass "--help lists $cmd" || fail "--help lists $cmd"
done <<'USAGE'
model
fitness
estimate
track
scan
render
rig-import CALIBRATION...
simulate SPEC
dataset ACTION DIR
report RUN_DIR [RUN_B]
export-bop RUN_DIR
calibrate
capture-test
arm ACTION
capture SESSION
run SPEC
merge OUT SHARD_DIR...
slurm SPEC
USAGE
expect_exit 0 "commands:" "top-level --help" "$bin" --help
expect_exit 2 "unknown command" "unknown command" "$bin" frobnicate
expect_exit 2 "missing argument SPEC" "run without its SPEC" "$bin" run

expect_exit 0 "wrote" "render" "$bin" render --pose 10,-5,690,0,0,0.2 --out-dir "$work/scene"
expect_exit 0 "S_in points" "model" "$bin" model --background "$work/scene/model_background.png" \
  --cloth "$work/scene/model_cloth.png" --model-camera "$work/scene/model_camera.json" \
  --out "$work/model.json" --overlay "$work/overlay.png"
[ -s "$work/overlay.png" ] && pass "overlay written" || fail "overlay written"
common=(--model "$work/model.json" --rig "$work/scene/rig.json" --left "$work/scene/left.png" --right "$work/scene/right.png")
expect_exit 0 '"f_left"' "fitness" "$bin" fitness "${common[@]}" --pose 10,-5,690,0,0,0.2 --pose 0,0,685,0,0,0
expect_exit 0 '"best_pose"' "estimate --json" "$bin" estimate "${common[@]}" --json --seed 2 --truth 10,-5,690,0,0,0.2
expect_exit 0 "x_mm,y_mm,fitness" "scan xy" "$bin" scan "${common[@]}" --base 10,-5,690,0,0,0.2 --x 0:20:10 --y -10:0:10
expect_exit 0 "" "scan angle json" "$bin" scan "${common[@]}" --base 10,-5,690,0,0,0.2 --angle -10:10:5 --out "$work/angle.json"
grep -q '"angle_deg"' "$work/angle.json" && pass "angle scan json" || fail "angle scan json"
expect_exit 0 "error" "estimate --demo" "$bin" estimate --demo --seed 1
expect_exit 0 '"kind": "accurate"' "estimate --method accurate" "$bin" estimate "${common[@]}" --method accurate --json --seed 2
# With the model camera's images, kind accurate makes its own models and feature seed from them
# (and the photo-model too, without --model): 0.49 mm and 0.58 deg on this scene.
model_images=(--model-background "$work/scene/model_background.png" --model-cloth "$work/scene/model_cloth.png"
  --model-camera "$work/scene/model_camera.json")
"$bin" estimate --rig "$work/scene/rig.json" --left "$work/scene/left.png" --right "$work/scene/right.png" \
  "${model_images[@]}" --method accurate --json --seed 2 --truth 10,-5,690,0,0,0.2 > "$work/accurate_images.json" 2>&1
python3 -c 'import json, sys; d = json.load(open(sys.argv[1])); sys.exit(0 if d["translation_error_mm"] < 2 and d["rotation_error_deg"] < 1.5 else 1)' \
  "$work/accurate_images.json" && pass "estimate --method accurate from model images" || fail "estimate --method accurate from model images"
printf '{"form": "continuous"}\n' > "$work/continuous.json"
expect_exit 0 '"continuous"' "fitness, continuous form" "$bin" fitness "${common[@]}" --fitness-options "$work/continuous.json" --pose 10,-5,690,0,0,0.2

# Tracking: the simulator's moving cloth; the accurate method's per-frame refinement tracks No.10
# within a degree (0.44 deg measured over frames 4-11), the GA alone does not (10 deg).
expect_exit 0 "mean error after the first 4 frames" "track --method accurate" "$bin" track --simulate No.10 \
  --light led --lux 100 --frames 12 --warmup 4 --method accurate --out "$work/track.jsonl" --quiet
[ "$(wc -l < "$work/track.jsonl")" = 12 ] && pass "track: a line per frame" || fail "track: a line per frame"
python3 - "$work/track.jsonl" <<'PY' && pass "track: accurate within 1 deg" || fail "track: accurate within 1 deg"
import json, sys
rows = [json.loads(line) for line in open(sys.argv[1])]
errors = [r["rotation_error_deg"] for r in rows[4:]]
sys.exit(0 if sum(errors) / len(errors) < 1.0 else 1)
PY
expect_exit 2 "expected --simulate CLOTH, --dataset DIR or --live LEFT,RIGHT" "track without frames" "$bin" track
# Live sources: rendered pairs served as image sequences; the sequence's end ends the tracking, in
# the project's words only (OpenCV's own warning about the missing next file is not shown).
mkdir -p "$work/seq"
for i in 0 1 2; do
  "$bin" render --pose $((i * 3)),0,685,0,0,0.1 --out-dir "$work/seq/r$i" >/dev/null
  cp "$work/seq/r$i/left.png" "$work/seq/left_0$i.png"
  cp "$work/seq/r$i/right.png" "$work/seq/right_0$i.png"
done
live_out=$("$bin" track --live "images:$work/seq/left_%02d.png,images:$work/seq/right_%02d.png" \
  --rig "$work/seq/r0/rig.json" --model-background "$work/seq/r0/model_background.png" \
  --model-cloth "$work/seq/r0/model_cloth.png" --model-camera "$work/seq/r0/model_camera.json" --quiet 2>&1)
grep -q "the live source ended after 3 frames" <<<"$live_out" && grep -q "^3 frames" <<<"$live_out" \
  && ! grep -q "WARN" <<<"$live_out" && pass "track --live over an image sequence" \
  || fail "track --live over an image sequence: $live_out"
expect_exit 2 "--live requires --model-background" "track --live without the model images" "$bin" track \
  --live "images:$work/seq/left_%02d.png,images:$work/seq/right_%02d.png" --rig "$work/seq/r0/rig.json"
expect_exit 2 "--cloth requires --dataset" "track --cloth alone" "$bin" track --cloth No.1
expect_exit 2 'unknown cloth "No.13"' "track: unknown cloth" "$bin" track --simulate No.13
expect_exit 2 "cannot write file" "track: unwritable --out, before tracking" "$bin" track --simulate No.10 \
  --out "$work/no/such/dir/t.jsonl"

# Bad input.
expect_exit 2 "image file not found" "missing image" "$bin" fitness --model "$work/model.json" \
  --rig "$work/scene/rig.json" --left "$work/nope.png" --right "$work/scene/right.png" --pose 0,0,685,0,0,0
printf 'garbage' > "$work/bad.png"
expect_exit 2 "bad.png" "unreadable image" "$bin" fitness --model "$work/model.json" \
  --rig "$work/scene/rig.json" --left "$work/bad.png" --right "$work/scene/right.png" --pose 0,0,685,0,0,0
oiiotool "$work/scene/left.png" --resize 320x240 -o "$work/half.png"
expect_exit 2 "expected the same size" "left/right size mismatch" "$bin" fitness --model "$work/model.json" \
  --rig "$work/scene/rig.json" --left "$work/scene/left.png" --right "$work/half.png" --pose 0,0,685,0,0,0
python3 - "$work" <<'PY'
import json, sys
w = sys.argv[1]
m = json.load(open(f"{w}/model.json")); m["points"] = []
json.dump(m, open(f"{w}/empty_model.json", "w"))
r = json.load(open(f"{w}/scene/rig.json")); r["left"]["camera"]["fx"] = -1
json.dump(r, open(f"{w}/bad_rig.json", "w"))
r = json.load(open(f"{w}/scene/rig.json")); r["left"]["camera_from_hand"]["rotation"][0] = [1, 1, 0]
json.dump(r, open(f"{w}/skew_rig.json", "w"))
PY
expect_exit 2 "photo-model is empty" "empty model" "$bin" fitness --model "$work/empty_model.json" \
  --rig "$work/scene/rig.json" --left "$work/scene/left.png" --right "$work/scene/right.png" --pose 0,0,685,0,0,0
expect_exit 2 "left.camera.fx" "invalid rig (focal length)" "$bin" fitness --model "$work/model.json" \
  --rig "$work/bad_rig.json" --left "$work/scene/left.png" --right "$work/scene/right.png" --pose 0,0,685,0,0,0
expect_exit 2 "not orthonormal" "invalid rig (rotation)" "$bin" fitness --model "$work/model.json" \
  --rig "$work/skew_rig.json" --left "$work/scene/left.png" --right "$work/scene/right.png" --pose 0,0,685,0,0,0
expect_exit 2 "exceeds 1" "|e| > 1 pose" "$bin" fitness "${common[@]}" --pose 0,0,685,0.8,0.8,0.2
expect_exit 2 "expected 6 comma-separated" "short pose" "$bin" fitness "${common[@]}" --pose 0,0,685
expect_exit 2 "did you mean --model" "unknown option" "$bin" fitness --modle x
expect_exit 2 "missing required option --out" "missing option" "$bin" model \
  --background "$work/scene/model_background.png" --cloth "$work/scene/model_cloth.png" \
  --model-camera "$work/scene/model_camera.json"
expect_exit 2 "--out-dir given more than once" "an option given twice" "$bin" render --out-dir a --out-dir b

# Numbers are decimal only (issue 14): CLI11 and strtol would read 0x10 as 16 and 010 as 8.
expect_exit 2 '"0x10" is not a decimal number' "--pose 0x10 refused" "$bin" fitness "${common[@]}" --pose 0x10,0,685,0,0,0
expect_exit 2 '--x: "0x1:20:10": expected START:STOP:STEP' "scan axis in hex refused" \
  "$bin" scan "${common[@]}" --base 0,0,685,0,0,0 --x 0x1:20:10 --y 0:10:10
expect_exit 2 '--seed: expected a non-negative integer, got "-1"' "estimate --seed -1 refused" \
  "$bin" estimate --demo --seed -1
expect_exit 2 '--seed: expected a non-negative integer, got "1e3"' "estimate --seed 1e3 refused" "$bin" estimate --demo --seed 1e3
expect_exit 2 '--sampling-step: expected an integer 1 ... 100, got "0x4"' "model --sampling-step 0x4 refused" \
  "$bin" model --background "$work/scene/model_background.png" --cloth "$work/scene/model_cloth.png" \
  --model-camera "$work/scene/model_camera.json" --out "$work/m.json" --sampling-step 0x4
# --jobs is worded one way wherever a thread count is given.
expect_exit 2 '--jobs: expected an integer 1 ... 4096, got "0"' "run --jobs 0" "$bin" run "$2/experiments/smoke.json" --jobs 0
expect_exit 2 '--jobs: expected an integer 1 ... 4096, got "x"' "run --jobs x" "$bin" run "$2/experiments/smoke.json" --jobs x
expect_exit 2 '--cpus-per-task: expected an integer 1 ... 4096, got "5000"' "slurm --cpus-per-task 5000" \
  "$bin" slurm "$2/experiments/smoke.json" --array 2 --cpus-per-task 5000
# Files named on the command line pass the input gate when parsed, with its messages.
expect_exit 2 "--rig: $work: is a directory, expected a regular file (rig or camera)" "a directory as --rig" \
  "$bin" fitness --model "$work/model.json" --rig "$work" --left "$work/scene/left.png" \
  --right "$work/scene/right.png" --pose 0,0,685,0,0,0
expect_exit 2 "--left: $work/none.png: image file not found" "a missing image named with its option" \
  "$bin" estimate --model "$work/model.json" --rig "$work/scene/rig.json" --left "$work/none.png" \
  --right "$work/scene/right.png"

# Slurm: no value can end an #SBATCH line and start a command (issue 14: a newline in --partition
# or --time ran the rest as a shell command); valid values are written as given.
spec="$2/experiments/smoke.json"
cd "$work"
for option in partition time mem; do
  expect_exit 2 "--$option: \"" "slurm --$option with a newline" \
    "$bin" slurm "$spec" --array 2 --out "$work/slurm_bad" "--$option" $'p\ntouch INJECTED'
done
[ ! -e "$work/slurm_bad.slurm" ] && [ ! -e INJECTED ] && pass "slurm: nothing written on refusal" \
  || fail "slurm: wrote scripts for a refused value"
expect_exit 0 "wrote" "slurm with valid values" "$bin" slurm "$spec" --array 2 --out "$work/slurm ok" \
  --scripts "$work/slurm_scripts" --partition gpu,cpu --time 1-02:00:00 --mem 4G
grep -qx "#SBATCH --partition=gpu,cpu" "$work/slurm_scripts/array.sbatch" \
  && grep -qx "#SBATCH --time=1-02:00:00" "$work/slurm_scripts/array.sbatch" \
  && grep -qx "#SBATCH --mem=4G" "$work/slurm_scripts/merge.sbatch" \
  && pass "slurm: values written" || fail "slurm: values written"
# --out with a space is shell-quoted in the commands; on an #SBATCH line (--output, from the
# default --scripts next to it) a space is refused: sbatch would split there.
grep -qF "'$work/slurm ok.shards'/shard_" "$work/slurm_scripts/array.sbatch" \
  && pass "slurm: paths shell-quoted" || fail "slurm: paths shell-quoted"
expect_exit 2 "must not contain control characters, spaces or quotes" "slurm: space on an #SBATCH line" \
  "$bin" slurm "$spec" --array 2 --out "$work/slurm ok"

# run: an existing --out (without --resume) or a locked run directory is refused before the
# dataset header is printed, and a run refused after creating its --out leaves nothing behind.
mkdir -p "$work/existing_run" && : > "$work/existing_run/run.lock" && : > "$work/existing_run/trials.jsonl"
out=$("$bin" run "$spec" --out "$work/existing_run" 2>&1); code=$?
if [ "$code" = 2 ] && grep -qF "exists and is not empty (use --resume" <<<"$out" && ! grep -q "^run smoke: dataset" <<<"$out"; then
  pass "run: existing --out refused before the header"
else fail "run: existing --out: exit $code: $out"; fi
if command -v flock >/dev/null; then  # util-linux flock(1) takes the same flock(2) lock
  mkdir -p "$work/held_run"
  flock "$work/held_run/run.lock" sleep 30 &
  holder=$!
  for _ in $(seq 1 50); do [ -e "$work/held_run/run.lock" ] && break; sleep 0.1; done
  out=$("$bin" run "$spec" --out "$work/held_run" --resume 2>&1); code=$?
  kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null
  if [ "$code" = 2 ] && grep -qF "in use by another session" <<<"$out" && ! grep -q "^run smoke: dataset" <<<"$out"; then
    pass "run: a locked run directory refused before the header"
  else fail "run: locked directory: exit $code: $out"; fi
fi
python3 - "$spec" "$work/big.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
s["name"] = "big"
s["optimizer"] = {"kind": "ga", "population": 100000, "max_generations": 100000}
s.pop("distributions")
json.dump(s, open(sys.argv[2], "w"))
PY
# The plan: 8 frames x 3 trials x 100000 x 100001 evaluations, about 173 CPU hours at 2.6 us.
expect_exit 0 "above the budget of 24 CPU hours" "run --check shows a plan above the budget" "$bin" run "$work/big.json" --check
expect_exit 0 "24 trials, at most 2.4e+11 fitness evaluations" "run --check prints trials x evaluations" "$bin" run "$work/big.json" --check
# timeout: a binary that ignored the budget would start a 173-hour run here.
out=$(timeout 20 "$bin" run "$work/big.json" --out "$work/big_run" 2>&1); code=$?
if [ "$code" = 2 ] && grep -qF "run with --yes to start it anyway" <<<"$out" && ! grep -q "^run big: dataset" <<<"$out" \
   && [ ! -e "$work/big_run" ]; then
  pass "run: a plan above the budget is refused without --yes, leaving no run directory"
else fail "run: budget: exit $code: $out"; fi
# With --yes it starts: a first record proves it; the session is stopped then (it would take days).
"$bin" run "$work/big.json" --out "$work/big_yes" --yes --quiet --jobs 1 > "$work/big_yes.log" 2>&1 &
yes_pid=$!
for _ in $(seq 1 100); do [ -s "$work/big_yes/manifest.json" ] && break; sleep 0.1; done
kill "$yes_pid" 2>/dev/null; wait "$yes_pid" 2>/dev/null
[ -s "$work/big_yes/manifest.json" ] && pass "run --yes starts a plan above the budget" \
  || fail "run --yes did not start: $(cat "$work/big_yes.log")"
cd - >/dev/null

if [ "$failures" -ne 0 ]; then echo "$failures CLI check(s) failed"; exit 1; fi
echo "all CLI checks passed"
