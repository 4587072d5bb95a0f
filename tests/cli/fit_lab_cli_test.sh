#!/usr/bin/env bash
# photomodel fit-lab on bad input: exit 2 with the file and the field named; --check validates the
# shipped parameter set against the paper's tables without fitting anything.
set -u
bin="$1"
src="$2"
source "$(dirname "$0")/cli_lib.sh"

expect_exit 0 "usage: photomodel fit-lab" "fit-lab --help" "$bin" fit-lab --help
expect_exit 0 "valid; 6 parameters, 72 fit cells, 48 held out" "fit-lab --check (shipped set, paper tables)" \
  "$bin" fit-lab --check
expect_exit 2 "missing required option --out (unless --check or --evaluate)" "fit-lab without --out" "$bin" fit-lab
expect_exit 0 "each searched by one GA run (objective ga)" "fit-lab --check --objective ga" \
  "$bin" fit-lab --check --objective ga
expect_exit 2 "--objective: bogus not in {truth,ga}" "unknown objective" "$bin" fit-lab --check --objective bogus
expect_exit 0 "distance cloth-centred" "fit-lab --check --distance cloth-centred" \
  "$bin" fit-lab --check --distance cloth-centred
expect_exit 2 "--distance: centered not in {plain,cloth-centred}" "unknown distance" \
  "$bin" fit-lab --check --distance centered

param() {  # param FILE JSON-OF-ONE-PARAMETER-LIST
  printf '{"parameters": %s}\n' "$2" > "$1"
}
param "$work/unknown.json" '[{"pointer": "/wrinkles/amplitud_mm", "lower": 0, "upper": 5, "source": "t"}]'
expect_exit 2 "unknown.json: parameters[0].pointer" "unknown pointer" \
  "$bin" fit-lab --check --parameters "$work/unknown.json"
expect_exit 2 "amplitude_mm" "unknown pointer: nearest name" \
  "$bin" fit-lab --check --parameters "$work/unknown.json"
param "$work/reversed.json" '[{"pointer": "/light_tilt_deg", "lower": 50, "upper": 10, "source": "t"}]'
expect_exit 2 "reversed.json: parameters[0].upper: expected lower < upper" "bounds reversed" \
  "$bin" fit-lab --check --parameters "$work/reversed.json"
seven=$(printf '{"pointer": "/p%d", "lower": 0, "upper": 1, "source": "t"},' 1 2 3 4 5 6 7)
param "$work/seven.json" "[${seven%,}]"
expect_exit 2 "seven.json: parameters: expected at most 6 parameters" "more than 6 parameters" \
  "$bin" fit-lab --check --parameters "$work/seven.json"
expect_exit 2 "no-such-table.csv" "unreadable table" \
  "$bin" fit-lab --check --table "$work/no-such-table.csv"
printf 'cloth,light_source,lux,fitness\nNo.1,fluorescent,100,1.0\nNo.1,fluorescent,seven,1.0\n' > "$work/bad.csv"
expect_exit 2 "bad.csv:3:3" "bad CSV cell" "$bin" fit-lab --check --table "$work/bad.csv"
printf 'cloth,light_source,lux,fitness\nNo.1,fluorescent,100,1.0\nNo.1,fluorescent,700,0.9\n' > "$work/small.csv"
expect_exit 2 "fit lux level 1300 is not in the table" "split not in the table" \
  "$bin" fit-lab --check --table "$work/small.csv"
expect_exit 0 "valid; 6 parameters, 1 fit cells, 1 held out" "own CSV, own split" \
  "$bin" fit-lab --check --table "$work/small.csv" --fit-lux 100
printf 'cloth,light_source,lux,fitness\nNo.1,halogen,100,1.0\nNo.1,halogen,700,0.9\n' > "$work/halogen.csv"
expect_exit 2 "light source \"halogen\"" "unknown light in the table" \
  "$bin" fit-lab --check --table "$work/halogen.csv" --fit-lux 100
expect_exit 2 "--fit-lux" "bad --fit-lux" "$bin" fit-lab --check --fit-lux 100,abc
expect_exit 2 "--population" "population below pagmo's minimum" "$bin" fit-lab --check --population 3
printf '{"wrinkles": {"amplitude": 1}}\n' > "$work/base.json"
expect_exit 2 "base.json: wrinkles" "bad --base" "$bin" fit-lab --check --base "$work/base.json"

# --evaluate scores a lab without a search (two frames here: the plain lab on the small table).
expect_exit 0 "the other cells:" "--evaluate the plain lab" \
  "$bin" fit-lab --evaluate --table "$work/small.csv" --fit-lux 100 --quiet --jobs 1
printf '{"description": "d", "provenance": {}, "simulate": {"ambient": {"luks": 5}}}\n' > "$work/preset.json"
expect_exit 2 "preset.json: ambient" "--evaluate a bad preset file" \
  "$bin" fit-lab --evaluate --table "$work/small.csv" --fit-lux 100 --base "$work/preset.json"

if [ "$failures" -ne 0 ]; then echo "$failures fit-lab CLI check(s) failed"; exit 1; fi
echo "all fit-lab CLI checks passed"
