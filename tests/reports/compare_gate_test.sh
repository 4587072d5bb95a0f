#!/usr/bin/env bash
# The CI gate (report --compare A B --fail-on-regression, issue 18) on real runs of one small spec,
# without extra flags:
#   same-results: the same spec and seed, B with --jobs 2 while the machine is loaded by a busy
#                 loop: results are bit-identical, only time moves -> exit 0
#   weaker-ga:    B a weaker GA (population 30, 60 generations) on the same dataset, trial ids and
#                 seeds -> exit 3 (a regression of success and fitness, found by paired tests);
#                 then a run of other frames -> exit 2, compared anyway with --allow-different
# Usage: compare_gate_test.sh PHOTOMODEL OUT_DIR same-results|weaker-ga
set -euo pipefail
pm=$1 out=$2 mode=$3
rm -rf "$out"
mkdir -p "$out"

# 2 cloths x 2 lights x 2 lux x 10 trials = 80 trial ids; the paper's GA as the baseline.
spec() {  # spec POPULATION MAX_GENERATIONS [LUX]
  cat <<JSON
{"name": "gate", "dataset": {"simulate": {"cloths": ["No.3", "No.5"], "lux": [${3:-400, 1000}]}},
 "conditions": {"cloths": "all", "light_sources": "all", "lux": "all"},
 "model": {"reference": {"light_source": "fluorescent", "lux": 1000}},
 "optimizer": {"kind": "ga", "population": $1, "max_generations": $2},
 "trials": 10, "seed": 20261215, "recognition_threshold": 0.3,
 "pose_tolerance": {"translation_mm": 20, "rotation_deg": 10},
 "outputs": {"report": false, "history": false}}
JSON
}
spec 60 200 >"$out/baseline.json"
spec 30 60 >"$out/weaker.json"

"$pm" run "$out/baseline.json" --out "$out/a" --jobs 1 >"$out/a.log" 2>&1

case "$mode" in
  same-results)
    # Load the machine while B runs, so its timings differ from A's.
    ( while :; do :; done ) &
    busy=$!
    trap 'kill "$busy" 2>/dev/null || true' EXIT
    "$pm" run "$out/baseline.json" --out "$out/b" --jobs 2 >"$out/b.log" 2>&1
    kill "$busy"
    expected=0 ;;
  weaker-ga)
    "$pm" run "$out/weaker.json" --out "$out/b" --jobs 2 >"$out/b.log" 2>&1
    expected=3 ;;
  *) echo "unknown mode $mode"; exit 2 ;;
esac

set +e
"$pm" report --compare "$out/a" "$out/b" --fail-on-regression >"$out/compare.md" 2>"$out/compare.err"
code=$?
set -e
cat "$out/compare.md"
if [ "$code" != "$expected" ]; then
  echo "FAIL: $mode: exit $code, expected $expected"; cat "$out/compare.err"; exit 1
fi
grep -q "| shared trial ids | 80 | 80 |" "$out/compare.md" ||
  { echo "FAIL: the comparability table does not show 80 shared trial ids"; exit 1; }
if [ "$mode" = same-results ]; then
  grep -q "| jobs | 1 | 2 | differs (listed) |" "$out/compare.md" ||
    { echo "FAIL: the job counts are not listed as differing"; exit 1; }
  grep -q "| fitness | 80 | 0 |" "$out/compare.md" ||
    { echo "FAIL: the fitness of the two runs should be identical in all 80 pairs"; exit 1; }
fi
if [ "$mode" = weaker-ga ]; then
  spec 30 60 700 | sed 's/"trials": 10/"trials": 1/' >"$out/other.json"
  "$pm" run "$out/other.json" --out "$out/c" >"$out/c.log" 2>&1
  set +e
  "$pm" report --compare "$out/a" "$out/c" --fail-on-regression >"$out/other.md" 2>"$out/other.err"
  code=$?
  set -e
  [ "$code" = 2 ] || { echo "FAIL: other frames: exit $code, expected 2"; cat "$out/other.err"; exit 1; }
  grep -q "dataset hashes differ" "$out/other.err" ||
    { echo "FAIL: the refusal does not say why"; cat "$out/other.err"; exit 1; }
  grep -q "NOT COMPARABLE" "$out/other.md" || { echo "FAIL: no NOT COMPARABLE heading"; exit 1; }
  "$pm" report --compare "$out/a" "$out/c" --allow-different >"$out/allowed.md"
  head -5 "$out/allowed.md" | grep -q "Warning" ||
    { echo "FAIL: --allow-different does not warn at the top"; head -5 "$out/allowed.md"; exit 1; }
  echo "ok: other frames exit 2; --allow-different compares them with a warning"
fi
echo "ok: $mode exits $expected"
