#!/usr/bin/env bash
# End-to-end checks of `photomodel simulate` and `photomodel dataset check|info`: a tiny dataset is
# written twice (byte-identical), checked, damaged and re-checked; bad specs fail with exit code 2.
set -u
bin="$1"
source "$(dirname "$0")/cli_lib.sh"

for cmd in simulate dataset; do
  expect_exit 0 "usage: photomodel $cmd" "$cmd --help" "$bin" "$cmd" --help
done

cat > "$work/spec.json" <<'JSON'
{"seed": 4, "cloths": ["No.3"], "light_sources": ["led"], "lux": [300], "model_conditions": [{"light_source": "led", "lux": 300}]}
JSON
expect_exit 0 "1 stereo frames" "simulate writes a dataset" "$bin" simulate "$work/spec.json" --out "$work/a" --quiet
expect_exit 0 "" "simulate again" "$bin" simulate "$work/spec.json" --out "$work/b" --quiet
if diff -r "$work/a" "$work/b" >/dev/null; then pass "same seed, same bytes"; else fail "same seed, same bytes"; fi
expect_exit 0 ": OK" "dataset check" "$bin" dataset check "$work/a"
expect_exit 0 "led: 300 lx" "dataset info" "$bin" dataset info "$work/a"
expect_exit 0 "1 frames" "track over a dataset" "$bin" track --dataset "$work/a" --cloth No.3 \
  --model-light led --model-lux 300 --quiet
expect_exit 2 "no model images for No.3 under fluorescent 700 lx (available: led 300 lx)" \
  "track names the model images it lacks" "$bin" track --dataset "$work/a" --cloth No.3 --quiet
expect_exit 2 'no frames of "No.5"' "track: a cloth the dataset lacks" "$bin" track --dataset "$work/a" --cloth No.5
rm "$work/a/frames/No.3/led_300lx_r0_right.png"
expect_exit 2 "led_300lx_r0_right.png: image file not found" "check reports a missing image" "$bin" dataset check "$work/a"
echo '{"format": "photomodel-dataset", "version": 2}' > "$work/b/manifest.json"
expect_exit 2 "manifest.json: version" "check reports a damaged manifest" "$bin" dataset check "$work/b"

echo '{"luxx": [100]}' > "$work/bad.json"
expect_exit 2 'did you mean "lux"' "unknown spec key" "$bin" simulate "$work/bad.json" --out "$work/c"
echo '{"camera": {"exposure": {"mode": "manual"}}}' > "$work/bad2.json"
expect_exit 2 "camera.exposure.mode" "bad exposure mode names its field" "$bin" simulate "$work/bad2.json" --out "$work/c"
expect_exit 2 "--out" "missing --out" "$bin" simulate "$work/spec.json"
echo '{"name": "e", "dataset": {"simulate": {}}, "optimizer": {"kind": "ga"}, "trials": 1}' > "$work/experiment.json"
expect_exit 2 "this is an experiment spec" "an experiment spec given to simulate" \
  "$bin" simulate "$work/experiment.json" --out "$work/d"

echo "$failures failure(s)"
[ "$failures" = 0 ]
